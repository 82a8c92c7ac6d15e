# Two programs from one CLI (bin/RenderDispatch.hpp): `slungsim` without the render stack (no
# OSMesa/LLVM, no libav: headless runs and sweeps start at a few MB instead of 78), which hands
# `render` and `run --video` to `slungsim-render`, the same CLI with rendering.
set(SLUNGSIM_CLI_VARIANT_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/slungsim.cpp
                                 ${CMAKE_CURRENT_SOURCE_DIR}/RunCommands.cpp)
set(SLUNGSIM_CLI_RENDER_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/RenderCommand.cpp
                                ${CMAKE_CURRENT_SOURCE_DIR}/ReplayCommand.cpp
                                ${CMAKE_CURRENT_SOURCE_DIR}/RenderCompare.cpp
                                ${CMAKE_CURRENT_SOURCE_DIR}/VideoOptions.cpp)
file(GLOB SLUNGSIM_CLI_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM SLUNGSIM_CLI_COMMON_SOURCES ${SLUNGSIM_CLI_VARIANT_SOURCES}
     ${SLUNGSIM_CLI_RENDER_SOURCES})

add_library(slungsim_cli_common OBJECT ${SLUNGSIM_CLI_COMMON_SOURCES})
target_link_libraries(slungsim_cli_common PUBLIC slungsim_studies slungsim_worlds slungsim_engine
                      slungsim_controllers slungsim_figures slungsim_report CLI11::CLI11)

add_executable(slungsim ${SLUNGSIM_CLI_VARIANT_SOURCES})
target_compile_definitions(slungsim PRIVATE SLUNGSIM_WITH_RENDER=0)
target_link_libraries(slungsim PRIVATE slungsim_cli_common)

add_executable(slungsim-render ${SLUNGSIM_CLI_VARIANT_SOURCES} ${SLUNGSIM_CLI_RENDER_SOURCES})
target_compile_definitions(slungsim-render PRIVATE SLUNGSIM_WITH_RENDER=1)
target_link_libraries(slungsim-render PRIVATE slungsim_cli_common slungsim_render_scenario
                      slungsim_render)

set_target_properties(slungsim slungsim-render PROPERTIES
                      RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
