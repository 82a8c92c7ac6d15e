file(GLOB SLUNGSIM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(slungsim ${SLUNGSIM_CLI_SOURCES})
target_link_libraries(slungsim PRIVATE slungsim_studies slungsim_worlds slungsim_engine slungsim_controllers
                      slungsim_render slungsim_figures CLI11::CLI11)
set_target_properties(slungsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
