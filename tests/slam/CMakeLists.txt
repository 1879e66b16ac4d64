file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
dfslam_test(slam SOURCES ${test_sources} DEPS df::slam df::synth df::io df::core)
target_compile_definitions(test_slam PRIVATE DFSLAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Function names in crash_report.cpp's stack traces.
target_link_options(test_slam PRIVATE -rdynamic)
