find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per area; one test file per class inside it.
function(slungsim_add_test_area area)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${area} ${sources})
  target_link_libraries(test_${area} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_include_directories(test_${area} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_${area} PRIVATE
      SLUNGSIM_CLI_PATH="$<TARGET_FILE:slungsim>"
      SLUNGSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(test_${area} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

slungsim_add_test_area(text slungsim_text)
slungsim_add_test_area(controllers slungsim_controllers)
slungsim_add_test_area(engine slungsim_worlds slungsim_engine slungsim_controllers)
slungsim_add_test_area(worlds slungsim_worlds)
slungsim_add_test_area(studies slungsim_studies nlohmann_json::nlohmann_json)
slungsim_add_test_area(render slungsim_render_scenario slungsim_render slungsim_engine)
slungsim_add_test_area(figures slungsim_figures)
slungsim_add_test_area(cli slungsim_worlds slungsim_render nlohmann_json::nlohmann_json)
# slungsim report; its browser tests (label browser) run Debian's chromium (scripts/setup.sh).
slungsim_add_test_area(report slungsim_report slungsim_render nlohmann_json::nlohmann_json)
file(GLOB SLUNGSIM_BROWSER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/report_browser/*.cpp)
add_executable(test_report_browser ${SLUNGSIM_BROWSER_TESTS})
target_link_libraries(test_report_browser PRIVATE slungsim_render slungsim_engine
                      nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_include_directories(test_report_browser PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(test_report_browser PRIVATE SLUNGSIM_CLI_PATH="$<TARGET_FILE:slungsim>"
                           SLUNGSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_report_browser slungsim)
gtest_discover_tests(test_report_browser DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 600 LABELS browser)
# A telemetry column name looked up through telemetryColumnName() is checked at compile time:
# the correct spelling compiles, a misspelt one must not (engine/TelemetrySchema.hpp).
foreach(case IN ITEMS "pitch;SpeltRight;FALSE" "pich;MisspeltNameDoesNotCompile;TRUE")
  list(GET case 0 column)
  list(GET case 1 name)
  list(GET case 2 will_fail)
  add_test(NAME engine.TelemetrySchema${name}
           COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only -I${PROJECT_SOURCE_DIR}
                   "-DSLUNGSIM_COLUMN=\"${column}\""
                   ${CMAKE_CURRENT_SOURCE_DIR}/engine/TelemetrySchemaMisspelt.cxx)
  set_tests_properties(engine.TelemetrySchema${name} PROPERTIES WILL_FAIL ${will_fail})
endforeach()

foreach(area cli studies figures report)
  if(TARGET test_${area})
    add_dependencies(test_${area} slungsim slungsim-render)
  endif()
endforeach()

# scripts/size_report.py (issue 18 item 7: functions over 60 logic lines, files over 400 lines)
# counts by its stated rule; pytest with the system python3, as python/ runs its tests.
find_program(SLUNGSIM_SYSTEM_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(SLUNGSIM_SYSTEM_PYTHON3)
  add_test(NAME scripts.size_report
           COMMAND ${SLUNGSIM_SYSTEM_PYTHON3} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_size_report.py)
  set_tests_properties(scripts.size_report PROPERTIES ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
  # ... and the repository keeps the limits: a function over 60 logic lines or a file over 400
  # lines fails here, named.
  add_test(NAME scripts.size_limits
           COMMAND ${SLUNGSIM_SYSTEM_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/size_report.py --check
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(scripts.size_limits PROPERTIES ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
endif()
