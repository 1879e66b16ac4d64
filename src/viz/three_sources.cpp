#include "viz/three_sources.h"

#include <fstream>
#include <sstream>

namespace df {
namespace {

bool read_file(const std::filesystem::path& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream content;
  content << in.rdbuf();
  text = content.str();
  return !text.empty();
}

}  // namespace

std::filesystem::path default_three_dir() { return DFSLAM_THREE_DIR; }

ThreeSources read_three_sources(const std::filesystem::path& three_dir) {
  ThreeSources sources;
  const std::filesystem::path three = three_dir / "build" / "three.min.js";
  const std::filesystem::path controls = three_dir / "examples" / "js" / "controls" / "OrbitControls.js";
  for (const auto& [path, text] : {std::pair{three, &sources.three_js}, std::pair{controls, &sources.orbit_controls_js}})
    if (!read_file(path, *text)) {
      sources.three_js.clear();
      sources.orbit_controls_js.clear();
      sources.missing = "three.js is not installed (" + path.string() +
                        " not found): run scripts/setup.sh, which installs it with npm (Debian package npm)";
      return sources;
    }
  return sources;
}

}  // namespace df
