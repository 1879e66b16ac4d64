#pragma once
// The self-contained report page: web/src/page.html filled with the style, the run's data (JSON,
// report_data.h), three.js inline (three_sources.h), the page's script and the plots as data: URLs.
// Nothing on the page refers to another file or host.
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "viz/three_sources.h"

namespace df {

struct PagePlot {
  std::string caption;
  std::string png;  ///< PNG bytes, embedded as a data: URL
};

std::string render_report_page(const std::string& title, const nlohmann::json& data, const ThreeSources& three,
                               const std::vector<PagePlot>& plots);

/// `page` with every {{NAME}} replaced by values[NAME] (std::logic_error for a name not in `values`).
std::string fill_page_template(const std::string& page, const std::map<std::string, std::string>& values);
/// `text` safe inside <script>…</script>: every "</script" (any case) becomes "<\/script" (the same
/// string in JS and JSON, and no end tag for HTML).
std::string escape_for_script(const std::string& text);
/// &, <, >, " as HTML entities.
std::string escape_html(const std::string& text);
std::string base64(const std::string& bytes);

}  // namespace df
