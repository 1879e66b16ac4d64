#include "viz/live_page.h"

#include "viz/page_sources.h"
#include "viz/report_page.h"

namespace df {

void put_live_page(ResourceStore& store, const std::string& title, const ThreeSources& three) {
  const std::string notice =
      three.available() ? "" : "The 3-D view is unavailable: " + escape_html(three.missing) + ".";
  const std::string html = fill_page_template(live_page_template_html(), {{"TITLE", escape_html(title)},
                                                                         {"STYLE", viewer_style_css()},
                                                                         {"LIVE_STYLE", live_style_css()},
                                                                         {"NOTICE", notice}});
  store.put("/three.min.js", "text/javascript; charset=utf-8", three.three_js);
  store.put("/OrbitControls.js", "text/javascript; charset=utf-8", three.orbit_controls_js);
  store.put("/live.js", "text/javascript; charset=utf-8", live_script_js());
  store.put("/index.html", "text/html; charset=utf-8", html);
}

}  // namespace df
