# Google Benchmark programs. Each links only the libraries it includes (the engine's Bullet stays
# a private dependency of slungsim_engine; the render stack only where frames are drawn).
find_package(benchmark REQUIRED)
set(SLUNGSIM_BENCH_LIBS_aero_bench slungsim_worlds)
set(SLUNGSIM_BENCH_LIBS_chain_bench slungsim_worlds slungsim_engine)
set(SLUNGSIM_BENCH_LIBS_loop_bench slungsim_worlds slungsim_engine slungsim_controllers)
set(SLUNGSIM_BENCH_LIBS_render_bench slungsim_render)
set(SLUNGSIM_BENCH_LIBS_replay_bench slungsim_render_scenario slungsim_render slungsim_worlds)
set(SLUNGSIM_BENCH_LIBS_sweep_bench slungsim_studies slungsim_worlds)
set(SLUNGSIM_BENCH_LIBS_team_bench slungsim_worlds slungsim_engine slungsim_controllers)
file(GLOB SLUNGSIM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
# MuJoCo 2.2.2 (Debian's libmujoco-dev, installed by `scripts/setup.sh --all`) is a peer for the
# benchmark only: nothing else links it. Without it that one benchmark is not built.
# Found by header and library: Debian's mujocoConfig.cmake names an include folder of
# libqhull-dev, which the package does not depend on.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(MUJOCO_LIBRARY mujoco)
if(MUJOCO_INCLUDE_DIR AND MUJOCO_LIBRARY)
  set(mujoco_FOUND TRUE)
  set(SLUNGSIM_BENCH_LIBS_mujoco_peer_bench slungsim_worlds slungsim_engine ${MUJOCO_LIBRARY})
else()
  message(STATUS "libmujoco-dev not found: bench/mujoco_peer_bench is not built")
  list(FILTER SLUNGSIM_BENCH_SOURCES EXCLUDE REGEX "mujoco_peer_bench")
endif()
foreach(src ${SLUNGSIM_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  if(NOT DEFINED SLUNGSIM_BENCH_LIBS_${name})
    message(FATAL_ERROR "bench/${name}.cpp: list the libraries it uses in bench/CMakeLists.txt")
  endif()
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE ${SLUNGSIM_BENCH_LIBS_${name}} benchmark::benchmark)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endforeach()
if(mujoco_FOUND)  # it times the CLI too
  target_compile_definitions(mujoco_peer_bench PRIVATE SLUNGSIM_BINARY_DIR="${PROJECT_BINARY_DIR}")
  add_dependencies(mujoco_peer_bench slungsim)
endif()
