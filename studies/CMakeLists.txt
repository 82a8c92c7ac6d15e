# Experiments on top of single runs: the sweep engine (experiment files, run lists, parallel and
# sharded execution, merged results).
find_package(TBB REQUIRED)
file(GLOB SLUNGSIM_STUDIES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(slungsim_studies STATIC ${SLUNGSIM_STUDIES_SOURCES})
target_include_directories(slungsim_studies PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slungsim_studies PUBLIC slungsim_worlds slungsim_engine
                      PRIVATE slungsim_figures TBB::tbb yaml-cpp nlohmann_json::nlohmann_json)
