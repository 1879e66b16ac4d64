file(GLOB viz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# Offline report and web viewer (DESIGN.md section 2: viz depends on core, io and eval only).
# cpp-httplib (Debian libcpp-httplib-dev): Debian builds it as a library (libcpp-httplib.so) with a
# pkg-config file and no CMake package.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

# The page's own script and style are compiled in (web/src); three.js is read at report time from
# the npm package that scripts/setup.sh installs into the build tree (web/node_modules).
set(web_source_dir ${PROJECT_SOURCE_DIR}/web/src)
file(READ ${web_source_dir}/viewer.js DFSLAM_VIEWER_JS)
file(READ ${web_source_dir}/viewer.css DFSLAM_VIEWER_CSS)
file(READ ${web_source_dir}/page.html DFSLAM_PAGE_HTML)
file(READ ${web_source_dir}/live.html DFSLAM_LIVE_HTML)
file(READ ${web_source_dir}/live.js DFSLAM_LIVE_JS)
file(READ ${web_source_dir}/live.css DFSLAM_LIVE_CSS)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${web_source_dir}/viewer.js ${web_source_dir}/viewer.css ${web_source_dir}/page.html
  ${web_source_dir}/live.html ${web_source_dir}/live.js ${web_source_dir}/live.css)
configure_file(page_sources.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/page_sources.cpp @ONLY)

dfslam_module(viz
  SOURCES ${viz_sources} ${CMAKE_CURRENT_BINARY_DIR}/page_sources.cpp
  PUBLIC_DEPS df::core df::io df::eval nlohmann_json::nlohmann_json
  PRIVATE_DEPS opencv_core opencv_imgproc opencv_imgcodecs PkgConfig::CPP_HTTPLIB Threads::Threads)
target_compile_definitions(df_viz PRIVATE DFSLAM_THREE_DIR="${PROJECT_BINARY_DIR}/web/node_modules/three")
