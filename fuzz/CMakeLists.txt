# libFuzzer target for the scenario loader, the --set parser and the experiment loader;
# configured only with -DSLUNGSIM_FUZZ=ON and clang (scripts/fuzz.sh). The top-level
# CMakeLists.txt instruments every library of this build directory (fuzzer-no-link + ASan +
# UBSan) when the option is on.
#
# It links the libraries themselves: slungsim_worlds (the loader) and slungsim_studies (the
# experiment loader). Neither pulls in the render stack (OSMesa, libav, FreeType): the
# reproduction and the drag study live in studies/ and draw their figures through gnuplot.
add_executable(scenario_fuzzer ScenarioFuzzer.cpp)
target_link_libraries(scenario_fuzzer PRIVATE slungsim_studies slungsim_worlds)
target_compile_options(scenario_fuzzer PRIVATE -fsanitize=fuzzer)
target_link_options(scenario_fuzzer PRIVATE -fsanitize=fuzzer)
set_target_properties(scenario_fuzzer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
