file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
dfslam_test(factors SOURCES ${test_sources} DEPS df::factors df::synth df::graph df::core)
