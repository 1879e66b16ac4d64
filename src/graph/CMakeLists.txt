# Factor-graph back end (DESIGN.md section 5). SuiteSparse ships no CMake package on Debian, so its
# headers and libraries are found here; they stay private (no public graph header includes them).
find_path(SUITESPARSE_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(AMD_LIBRARY amd REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)

# OpenMP runs the factors' linearisations side by side (core/parallel_over.h).
find_package(OpenMP REQUIRED COMPONENTS CXX)
file(GLOB graph_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
dfslam_module(graph
  SOURCES ${graph_sources}
  PUBLIC_DEPS df::core Eigen3::Eigen
  PRIVATE_DEPS OpenMP::OpenMP_CXX ${CHOLMOD_LIBRARY} ${AMD_LIBRARY} ${SUITESPARSECONFIG_LIBRARY})
target_include_directories(df_graph PRIVATE ${SUITESPARSE_INCLUDE_DIR})
# Only the loop over factors is threaded; Eigen's own OpenMP GEMM (on by -fopenmp) stays off, as in
# src/factors, so the Cholesky's block products keep their single-threaded speed and results.
target_compile_definitions(df_graph PRIVATE EIGEN_DONT_PARALLELIZE)
