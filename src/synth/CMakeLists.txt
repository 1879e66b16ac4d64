file(GLOB synth_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# Embree (ray casting) and OpenCV (contact sheet text, PNG encoding through df::io) stay private:
# no public synth header includes them.
find_package(embree 3 REQUIRED)
dfslam_module(synth
  SOURCES ${synth_sources}
  PUBLIC_DEPS df::core df::io
  PRIVATE_DEPS embree opencv_core opencv_imgproc Threads::Threads)
# The generator only makes test data: under ThreadSanitizer (make test-tsan) it held the slam
# tests' fixtures for many minutes, so it is left uninstrumented (its threads still start and join
# through the intercepted pthread calls, which order its writes before the tests read them).
if(DFSLAM_TSAN)
  target_compile_options(df_synth PRIVATE -fno-sanitize=thread)
endif()
# Real furniture (furniture_catalog.h): Debian's tinyobjloader (OBJ/MTL) and minizip (.sh3f zip
# catalogues). Optional: without them the catalogue is empty and scenes keep procedural furniture.
find_package(tinyobjloader QUIET)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(MINIZIP QUIET IMPORTED_TARGET minizip)
endif()
if(tinyobjloader_FOUND AND MINIZIP_FOUND)
  target_link_libraries(df_synth PRIVATE tinyobjloader::tinyobjloader PkgConfig::MINIZIP)
  target_compile_definitions(df_synth PRIVATE DFSLAM_HAVE_FURNITURE=1)
  message(STATUS "synth: real furniture support (tinyobjloader, minizip)")
else()
  message(STATUS "synth: no tinyobjloader/minizip: procedural furniture only")
endif()
