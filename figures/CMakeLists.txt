# Figures drawn by gnuplot (time series of runs, metrics of sweeps). gnuplot runs as a separate
# program, so this library links no OSMesa, libav or FreeType: the scenario library can use it.
file(GLOB SLUNGSIM_FIGURES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(slungsim_figures STATIC ${SLUNGSIM_FIGURES_SOURCES})
target_include_directories(slungsim_figures PUBLIC ${PROJECT_SOURCE_DIR})
# slungsim_engine: telemetry is read through its one checked reader (engine/TelemetryReader.hpp).
target_link_libraries(slungsim_figures PUBLIC slungsim_text slungsim_engine)
