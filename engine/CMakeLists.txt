# Bullet world, vehicle, payload, force fields, simulation loop, telemetry, metrics.
file(GLOB SLUNGSIM_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(slungsim_engine STATIC ${SLUNGSIM_ENGINE_SOURCES})
target_include_directories(slungsim_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slungsim_engine PUBLIC slungsim_controllers Eigen3::Eigen PRIVATE bullet_f64)
