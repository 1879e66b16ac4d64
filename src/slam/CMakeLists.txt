# The SLAM system's pieces over the factors (DESIGN.md section 2, 6). So far: the multi-view code
# optimisation experiment (sfm_experiment.h, `dfslam sfm`).
file(GLOB slam_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
dfslam_module(slam
  SOURCES ${slam_sources}
  PUBLIC_DEPS df::factors df::features df::graph df::eval df::core)
