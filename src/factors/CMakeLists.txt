# Dense and sparse factors of the keyframe map (DESIGN.md section 5, paper section III): photometric,
# sparse geometric, reprojection, code and pose priors. OpenMP splits the per-pixel loops of the
# dense factors over worker threads, as in src/track.
find_package(OpenMP REQUIRED COMPONENTS CXX)
file(GLOB factors_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
dfslam_module(factors
  SOURCES ${factors_sources}
  PUBLIC_DEPS df::graph df::core
  PRIVATE_DEPS OpenMP::OpenMP_CXX)
# The factors thread over pixels themselves; Eigen's own OpenMP GEMM threads (on by -fopenmp) would
# only add fork-join latency to the small products here (measured: geometric linearisation 0.4 → 1.4 ms).
target_compile_definitions(df_factors PRIVATE EIGEN_DONT_PARALLELIZE)
