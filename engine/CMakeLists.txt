# Bullet world, vehicle, payload, force fields, simulation loop, telemetry, metrics.
file(GLOB SLUNGSIM_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(SLUNGSIM_GIT_REVISION_CPP ${CMAKE_CURRENT_BINARY_DIR}/GitRevision.cpp)
add_custom_target(slungsim_git_revision
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${SLUNGSIM_GIT_REVISION_CPP}
          -P ${PROJECT_SOURCE_DIR}/cmake/BuildInfo.cmake
  BYPRODUCTS ${SLUNGSIM_GIT_REVISION_CPP}
  COMMENT "git revision for provenance")
add_library(slungsim_engine STATIC ${SLUNGSIM_ENGINE_SOURCES} ${SLUNGSIM_GIT_REVISION_CPP})
add_dependencies(slungsim_engine slungsim_git_revision)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/BuildInfo.cpp PROPERTIES COMPILE_DEFINITIONS
  "SLUNGSIM_VERSION=\"${PROJECT_VERSION}\";SLUNGSIM_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\";SLUNGSIM_COMPILER=\"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}\"")
target_include_directories(slungsim_engine PUBLIC ${PROJECT_SOURCE_DIR})
# nlohmann_json: TelemetryReader checks telemetry.csv against the run's summary.json.
target_link_libraries(slungsim_engine PUBLIC slungsim_controllers Eigen3::Eigen
                      PRIVATE bullet_f64 nlohmann_json::nlohmann_json)
