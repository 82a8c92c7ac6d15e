# libFuzzer target for the scenario loader, the --set parser and the experiment loader;
# configured only with -DSLUNGSIM_FUZZ=ON and clang (scripts/fuzz.sh). The top-level
# CMakeLists.txt instruments every library of this build directory (fuzzer-no-link + ASan +
# UBSan) when the option is on.
#
# It links the loader part of worlds/ only: slungsim_worlds also holds the reproduction and the
# drag study, which pull in slungsim_render (OSMesa, libav, FreeType) that a loader fuzzer must
# not need. Every worlds/*.cpp except those is compiled again here.
file(GLOB SLUNGSIM_FUZZ_WORLDS_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/worlds/*.cpp)
list(FILTER SLUNGSIM_FUZZ_WORLDS_SOURCES EXCLUDE REGEX "/(Reproduction[A-Za-z]*|DragStudy|DecayFit)\\.cpp$")
# The experiment loader reads its files through the same YAML entry point (worlds/YamlText.hpp).
list(APPEND SLUNGSIM_FUZZ_WORLDS_SOURCES ${PROJECT_SOURCE_DIR}/studies/Experiment.cpp)
add_library(slungsim_fuzz_scenario STATIC ${SLUNGSIM_FUZZ_WORLDS_SOURCES})
target_include_directories(slungsim_fuzz_scenario PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slungsim_fuzz_scenario
  PUBLIC slungsim_engine slungsim_controllers slungsim_text nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp PkgConfig::LIBFYAML PkgConfig::NETTLE)
target_compile_definitions(slungsim_fuzz_scenario PUBLIC
                           SLUNGSIM_WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")

add_executable(scenario_fuzzer ScenarioFuzzer.cpp)
target_link_libraries(scenario_fuzzer PRIVATE slungsim_fuzz_scenario)
target_compile_options(scenario_fuzzer PRIVATE -fsanitize=fuzzer)
target_link_options(scenario_fuzzer PRIVATE -fsanitize=fuzzer)
set_target_properties(scenario_fuzzer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
