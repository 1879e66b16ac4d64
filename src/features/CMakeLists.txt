# BRISK keypoints and descriptors, Hamming matching, essential-matrix RANSAC (DESIGN.md section 2).
# OpenCV stays private: no public features header includes it.
file(GLOB features_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
dfslam_module(features
  SOURCES ${features_sources}
  PUBLIC_DEPS df::core
  PRIVATE_DEPS opencv_core opencv_imgproc opencv_features2d opencv_calib3d)
