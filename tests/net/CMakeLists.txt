find_package(Torch REQUIRED)
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
dfslam_test(net SOURCES ${test_sources} DEPS df::net df::io df::eval df::core ${TORCH_LIBRARIES})
