# `slungsim report`: one self-contained HTML page from a run or sweep folder (report/README.md).
# The page's own script and style are real files in web/; the JavaScript libraries it inlines
# (uPlot, three.js, pinned in web/package-lock.json) are installed by scripts/setup.sh with
# `npm ci` into web/node_modules and read from there when a report is written (ReportAssets.hpp
# says why). SLUNGSIM_REPORT_WEB_DIR overrides the folder at run time.
file(GLOB SLUNGSIM_REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(slungsim_report STATIC ${SLUNGSIM_REPORT_SOURCES})
target_include_directories(slungsim_report PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(slungsim_report PRIVATE
                           SLUNGSIM_REPORT_WEB_DIR_DEFAULT="${CMAKE_CURRENT_SOURCE_DIR}/web")
target_link_libraries(slungsim_report PUBLIC slungsim_studies slungsim_figures slungsim_worlds
                      slungsim_engine nlohmann_json::nlohmann_json)
