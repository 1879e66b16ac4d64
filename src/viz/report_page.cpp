#include "viz/report_page.h"

#include <cctype>
#include <map>
#include <stdexcept>

#include "viz/page_sources.h"

namespace df {

// One pass over the template, so that filled-in text (three.js, data) is never searched again.
std::string fill_page_template(const std::string& page, const std::map<std::string, std::string>& values) {
  std::string out;
  out.reserve(page.size());
  std::size_t at = 0;
  while (true) {
    const std::size_t open = page.find("{{", at);
    if (open == std::string::npos) break;
    const std::size_t close = page.find("}}", open);
    if (close == std::string::npos) break;
    const auto value = values.find(page.substr(open + 2, close - open - 2));
    if (value == values.end()) throw std::logic_error("page.html: unknown placeholder at " + std::to_string(open));
    out.append(page, at, open - at).append(value->second);
    at = close + 2;
  }
  return out.append(page, at, std::string::npos);
}

std::string escape_for_script(const std::string& text) {
  static const std::string kEnd = "</script";
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    bool end_tag = text.size() - i >= kEnd.size();
    for (std::size_t k = 0; end_tag && k < kEnd.size(); ++k)
      end_tag = std::tolower(static_cast<unsigned char>(text[i + k])) == kEnd[k];
    out += text[i];
    if (end_tag) out += '\\';  // "<\/script": the same string in JS and JSON, no end tag in HTML
  }
  return out;
}

std::string escape_html(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string base64(const std::string& bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    for (int s : {18, 12, 6, 0}) out += kAlphabet[(v >> s) & 63];
  }
  if (i < bytes.size()) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string render_report_page(const std::string& title, const nlohmann::json& data, const ThreeSources& three,
                               const std::vector<PagePlot>& plots) {
  std::string figures;
  for (const PagePlot& plot : plots)
    figures += "<figure><img alt=\"" + escape_html(plot.caption) + "\" src=\"data:image/png;base64," + base64(plot.png) +
               "\"><figcaption>" + escape_html(plot.caption) + "</figcaption></figure>\n";
  const std::string notice =
      three.available() ? "" : "The 3-D view is unavailable: " + escape_html(three.missing) + ".";
  return fill_page_template(page_template_html(),
              {{"TITLE", escape_html(title)},
               {"STYLE", viewer_style_css()},
               {"NOTICE", notice},
               {"PLOTS", figures},
               {"DATA_JSON", escape_for_script(data.dump())},
               {"THREE_JS", escape_for_script(three.three_js + "\n" + three.orbit_controls_js)},
               {"VIEWER_JS", escape_for_script(viewer_script_js())}});
}

}  // namespace df
