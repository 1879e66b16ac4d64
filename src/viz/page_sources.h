#pragma once
// The report page's own sources (web/src/page.html, viewer.js, viewer.css), compiled into the
// program by CMake so that a report never depends on the source tree at run time.

namespace df {

/// web/src/page.html: the page, with {{NAME}} placeholders that report_page.cpp fills.
const char* page_template_html();
/// web/src/viewer.js: the 3-D view and the tables (plain JS, no framework).
const char* viewer_script_js();
/// web/src/viewer.css
const char* viewer_style_css();
/// web/src/live.html: the live viewer's page (`dfslam run --view`), {{NAME}} placeholders.
const char* live_page_template_html();
/// web/src/live.js: the live viewer's script (polls the server for what changed).
const char* live_script_js();
/// web/src/live.css
const char* live_style_css();

}  // namespace df
