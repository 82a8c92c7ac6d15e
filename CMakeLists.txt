cmake_minimum_required(VERSION 3.25)
project(slungsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Rebuilds (the sanitizer and fuzz builds, a second build directory, CI on this machine) reuse
# objects through ccache when it is installed; scripts/setup.sh installs it.
find_program(SLUNGSIM_CCACHE ccache)
if(SLUNGSIM_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${SLUNGSIM_CCACHE})
endif()

option(SLUNGSIM_WERROR "Treat warnings as errors" OFF)
option(SLUNGSIM_PYTHON "Build the Python module (python/; pybind11)" ON)
option(SLUNGSIM_BUILD_BENCH "Build the Google Benchmark programs (bench/)" ON)
option(SLUNGSIM_FUZZ "Build the libFuzzer target (fuzz/; needs clang)" OFF)
add_compile_options(-Wall -Wextra)
# The libraries also go into the Python extension module (a shared object), so everything is
# position independent; -fno-semantic-interposition keeps GCC inlining across functions as in a
# plain executable (the paper's worlds give byte-identical results either way).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-fno-semantic-interposition)
if(SLUNGSIM_WERROR)
  add_compile_options(-Werror)
endif()

# The fuzz build instruments every library it compiles for libFuzzer's coverage and for ASan and
# UBSan (float-cast-overflow is clang-only), all findings fatal; fuzz/ links libFuzzer itself.
if(SLUNGSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SLUNGSIM_FUZZ needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14)")
  endif()
  set(SLUNGSIM_FUZZ_SANITIZERS -fsanitize=address,undefined,float-cast-overflow
                               -fno-sanitize-recover=all)
  add_compile_options(-fsanitize=fuzzer-no-link ${SLUNGSIM_FUZZ_SANITIZERS}
                      -fno-omit-frame-pointer -O1 -g)
  add_link_options(${SLUNGSIM_FUZZ_SANITIZERS})
endif()

# ---- dependencies (Debian packages only; see scripts/setup.sh) ----
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
# libfyaml checks every YAML text before yaml-cpp sees it (worlds/YamlText.hpp).
pkg_check_modules(LIBFYAML REQUIRED IMPORTED_TARGET libfyaml>=0.7)
# SHA-256 of a run's scenario.yaml (worlds/Sha256.hpp): Nettle, already among slungsim-render's
# dependencies (libav, GnuTLS), small and without dependencies of its own.
pkg_check_modules(NETTLE REQUIRED IMPORTED_TARGET nettle)

# Bullet in double precision: Debian's libbullet-dev ships BulletConfig-float64.cmake whose
# paths are relative to its root; turn it into an imported target.
find_file(SLUNGSIM_BULLET_F64_CONFIG BulletConfig-float64.cmake
          PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/bullet /usr/lib/cmake/bullet
          REQUIRED)
include(${SLUNGSIM_BULLET_F64_CONFIG})
add_library(bullet_f64 INTERFACE)
target_include_directories(bullet_f64 SYSTEM INTERFACE ${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIR})
target_compile_definitions(bullet_f64 INTERFACE BT_USE_DOUBLE_PRECISION)
foreach(lib BulletDynamics-float64 BulletCollision-float64 LinearMath-float64)
  find_library(SLUNGSIM_LIB_${lib} ${lib} PATHS ${BULLET_ROOT_DIR}/${BULLET_LIBRARY_DIRS} REQUIRED)
  target_link_libraries(bullet_f64 INTERFACE ${SLUNGSIM_LIB_${lib}})
endforeach()

include(CTest)

add_subdirectory(text)
add_subdirectory(controllers)
add_subdirectory(engine)
add_subdirectory(figures)
add_subdirectory(worlds)
add_subdirectory(studies)
add_subdirectory(report)
add_subdirectory(render)
add_subdirectory(bin)
if(SLUNGSIM_PYTHON AND NOT SLUNGSIM_FUZZ)
  add_subdirectory(python)
endif()
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(SLUNGSIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(SLUNGSIM_FUZZ)
  add_subdirectory(fuzz)
endif()
