# Scenario files, their loader (libfyaml checks, yaml-cpp tree; worlds/YamlText.hpp) and the reference trajectories.
file(GLOB SLUNGSIM_WORLDS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(slungsim_worlds STATIC ${SLUNGSIM_WORLDS_SOURCES})
target_include_directories(slungsim_worlds PUBLIC ${PROJECT_SOURCE_DIR})
# yaml-cpp is PUBLIC: YamlText.hpp, YamlSection.hpp, ScenarioText.hpp and InputText.hpp hand out
# YAML::Node, so whoever includes them compiles and links against it.
target_link_libraries(slungsim_worlds PUBLIC slungsim_engine slungsim_controllers slungsim_text
                      nlohmann_json::nlohmann_json yaml-cpp
                      PRIVATE PkgConfig::LIBFYAML PkgConfig::NETTLE)
target_compile_definitions(slungsim_worlds PUBLIC
                           SLUNGSIM_WORLDS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
