file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
dfslam_test(place SOURCES ${test_sources} DEPS df::place df::features df::synth df::io df::core)
