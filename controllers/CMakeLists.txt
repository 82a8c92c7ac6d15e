# Control laws: depend on Eigen only (never Bullet).
file(GLOB SLUNGSIM_CONTROLLER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(slungsim_controllers STATIC ${SLUNGSIM_CONTROLLER_SOURCES})
target_include_directories(slungsim_controllers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slungsim_controllers PUBLIC Eigen3::Eigen)
