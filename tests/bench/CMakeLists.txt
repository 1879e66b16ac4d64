file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
dfslam_test(bench SOURCES ${test_sources} DEPS dfslam_bench)
# The end-to-end test runs the program itself (a SLAM run per process, as a user runs it).
target_compile_definitions(test_bench PRIVATE DFSLAM_EXE="$<TARGET_FILE:dfslam>"
                           BENCH_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden" DFSLAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_bench dfslam)
