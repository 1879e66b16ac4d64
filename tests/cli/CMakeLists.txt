# The fault matrix: every command of the built `dfslam` program run on bad input and interrupted,
# asserting exit codes, messages that name the file or key, and that nothing is left half-written
# or overwritten. The tests spawn the program; its path comes in as DFSLAM_PROGRAM.
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(APPEND test_sources ${CMAKE_CURRENT_SOURCE_DIR}/../viz/http_probe.cpp)  # test_live_view.cpp's bare HTTP client
dfslam_test(cli SOURCES ${test_sources} DEPS df::io df::core nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli PRIVATE DFSLAM_PROGRAM="$<TARGET_FILE:dfslam>"
                                            DFSLAM_CLI_FIXTURES="${CMAKE_CURRENT_BINARY_DIR}/fixtures"
                                            DFSLAM_MODEL_DIR="${PROJECT_SOURCE_DIR}/models"
                                            DFSLAM_GOMP_SPINCOUNT="${DFSLAM_GOMP_SPINCOUNT}")
target_include_directories(test_cli PRIVATE ${PROJECT_SOURCE_DIR}/tests)
add_dependencies(test_cli dfslam)
