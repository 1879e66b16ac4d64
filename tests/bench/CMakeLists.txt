file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The shipped quick suite is its own program and ctest (below): minutes rather than seconds.
list(FILTER test_sources EXCLUDE REGEX "/test_quick_suite\\.cpp$")
dfslam_test(bench SOURCES ${test_sources} DEPS dfslam_bench)
# The end-to-end test runs the program itself (a SLAM run per process, as a user runs it).
target_compile_definitions(test_bench PRIVATE DFSLAM_EXE="$<TARGET_FILE:dfslam>"
                           BENCH_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden" DFSLAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_bench dfslam)

# CI's regression check: `dfslam bench bench/suites/quick.yaml` with the suite's bounds (about
# 2.5 minutes on 2 cores). Label bench_quick_suite: `ctest -LE bench_quick_suite` leaves it out.
add_executable(test_bench_quick_suite test_quick_suite.cpp)
target_link_libraries(test_bench_quick_suite PRIVATE GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(test_bench_quick_suite PRIVATE DFSLAM_EXE="$<TARGET_FILE:dfslam>"
                           DFSLAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           DFSLAM_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
add_dependencies(test_bench_quick_suite dfslam)
add_test(NAME bench_quick_suite COMMAND test_bench_quick_suite)
set_tests_properties(bench_quick_suite PROPERTIES LABELS "bench;bench_quick_suite" TIMEOUT 900)
