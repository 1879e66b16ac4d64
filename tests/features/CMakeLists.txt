file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
dfslam_test(features SOURCES ${test_sources} DEPS df::features df::synth df::io df::core)
