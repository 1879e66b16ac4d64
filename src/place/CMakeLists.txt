# Place recognition (DESIGN.md section 2): binary bag-of-words vocabularies (a k-majority tree and
# vocabulary-free hash words), the keyframe database with inverted and direct index, and the
# ground truth and precision-recall measurement of it. Files are written through io.
file(GLOB place_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
dfslam_module(place
  SOURCES ${place_sources}
  PUBLIC_DEPS df::core df::features
  PRIVATE_DEPS df::io opencv_core opencv_imgproc opencv_imgcodecs)
# The shipped vocabulary is found in the source tree's models/ folder.
target_compile_definitions(df_place PRIVATE DFSLAM_MODEL_DIR="${PROJECT_SOURCE_DIR}/models")
