# The SLAM system (DESIGN.md section 2, 6): the data model (frame.h, map_keyframe.h), the graph
# builder, the mapper, the System that owns the threads, the sequence runner, evaluation and outputs
# of `dfslam run`; and the multi-view code optimisation experiment (sfm_experiment.h, `dfslam sfm`).
# OpenMP: the mapper rebuilds moved keyframes' tracking snapshots side by side (core/parallel_over.h).
find_package(OpenMP REQUIRED COMPONENTS CXX)
file(GLOB slam_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
dfslam_module(slam
  SOURCES ${slam_sources}
  PUBLIC_DEPS df::factors df::features df::place df::graph df::eval df::track df::net df::io df::core nlohmann_json::nlohmann_json
  PRIVATE_DEPS spdlog::spdlog OpenMP::OpenMP_CXX)
