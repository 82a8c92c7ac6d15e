# The Python module `slungsim` (pybind11): the engine, the controllers and the scenario loader
# only, never the renderer (no OSMesa, libav or FreeType in the extension). Built into
# build/python/slungsim/, so `PYTHONPATH=build/python python3 -c "import slungsim"` works after a
# build; `cmake --install` puts the package into site-packages.
#
# Debian's interpreter is the one with python3-numpy/-pytest: prefer /usr/bin/python3 over any
# other python3 on PATH (a pyenv shim, a venv) unless Python3_EXECUTABLE is given.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 REQUIRED CONFIG)

set(SLUNGSIM_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/slungsim)
pybind11_add_module(slungsim_python_core MODULE NO_EXTRAS
  src/Module.cpp src/PythonController.cpp src/PySimulation.cpp src/Conversions.cpp
  src/ScenarioFingerprint.cpp)
set_target_properties(slungsim_python_core PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${SLUNGSIM_PYTHON_PACKAGE_DIR})
target_link_libraries(slungsim_python_core PRIVATE slungsim_worlds slungsim_engine
                      slungsim_controllers nlohmann_json::nlohmann_json)

# The pure-Python part of the package and its type stubs, copied next to the extension.
file(GLOB SLUNGSIM_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/slungsim/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/slungsim/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/slungsim/py.typed)
set(SLUNGSIM_PYTHON_COPIES)
foreach(file ${SLUNGSIM_PYTHON_FILES})
  get_filename_component(name ${file} NAME)
  add_custom_command(OUTPUT ${SLUNGSIM_PYTHON_PACKAGE_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${file}
                             ${SLUNGSIM_PYTHON_PACKAGE_DIR}/${name}
                     DEPENDS ${file})
  list(APPEND SLUNGSIM_PYTHON_COPIES ${SLUNGSIM_PYTHON_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(slungsim_python_files ALL DEPENDS ${SLUNGSIM_PYTHON_COPIES})
add_dependencies(slungsim_python_core slungsim_python_files)
# `slungsim-python`: the module and its files, what scripts/setup.sh builds next to the CLI.
add_custom_target(slungsim-python DEPENDS slungsim_python_core slungsim_python_files)

set(SLUNGSIM_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages/slungsim"
    CACHE STRING "Where cmake --install puts the package, relative to CMAKE_INSTALL_PREFIX")
install(TARGETS slungsim_python_core LIBRARY DESTINATION ${SLUNGSIM_PYTHON_INSTALL_DIR})
install(FILES ${SLUNGSIM_PYTHON_FILES} DESTINATION ${SLUNGSIM_PYTHON_INSTALL_DIR})
# The shipped worlds travel with the package (slungsim/__init__.py points the loader at them).
file(GLOB SLUNGSIM_SHIPPED_WORLDS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/worlds/*.yaml)
install(FILES ${SLUNGSIM_SHIPPED_WORLDS} DESTINATION ${SLUNGSIM_PYTHON_INSTALL_DIR}/worlds)

if(BUILD_TESTING)
  # pytest, run by ctest (and so by .ci/run) against the module in the build tree: one ctest
  # entry per test file, so a failure names its file.
  file(GLOB SLUNGSIM_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test_file ${SLUNGSIM_PYTHON_TESTS})
    get_filename_component(test_name ${test_file} NAME_WE)
    add_test(NAME python.${test_name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file})
    set_tests_properties(python.${test_name} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;SLUNGSIM_CLI=$<TARGET_FILE:slungsim>;SLUNGSIM_BUILD_DIR=${PROJECT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1"
      TIMEOUT 600)
  endforeach()
endif()
