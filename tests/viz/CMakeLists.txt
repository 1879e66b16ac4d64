file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
list(APPEND test_sources ${CMAKE_CURRENT_SOURCE_DIR}/run_fixture.cpp ${CMAKE_CURRENT_SOURCE_DIR}/http_probe.cpp)
dfslam_test(viz SOURCES ${test_sources} DEPS df::viz df::io df::core nlohmann_json::nlohmann_json)
if(TARGET test_viz)
  target_compile_definitions(test_viz PRIVATE DFSLAM_TEST_THREE_DIR="${PROJECT_BINARY_DIR}/web/node_modules/three")
endif()

# The report page in headless Chromium; its screenshot is left in the build tree as an artefact
# (build/tests/viz/browser/report_screenshot.png).
if(TARGET test_viz)
  add_executable(make_fixture_report make_fixture_report.cpp run_fixture.cpp)
  target_link_libraries(make_fixture_report PRIVATE df::viz df::io df::core)
  target_compile_definitions(make_fixture_report PRIVATE DFSLAM_TEST_THREE_DIR="${PROJECT_BINARY_DIR}/web/node_modules/three")
  add_test(NAME viz_report_in_browser
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.sh $<TARGET_FILE:make_fixture_report>
            ${PROJECT_BINARY_DIR}/web/node_modules ${CMAKE_CURRENT_BINARY_DIR}/browser)
  set_tests_properties(viz_report_in_browser PROPERTIES LABELS viz SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()

# The live viewer (`dfslam run --view`) in headless Chromium against a short generated run; its
# screenshot is left in the build tree (build/tests/viz/live_browser/live_screenshot.png).
if(TARGET test_viz AND TARGET dfslam)
  add_test(NAME viz_live_in_browser
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/live_browser_test.sh $<TARGET_FILE:dfslam>
            ${PROJECT_BINARY_DIR}/web/node_modules ${CMAKE_CURRENT_BINARY_DIR}/live_browser)
  set_tests_properties(viz_live_in_browser PROPERTIES LABELS viz SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
