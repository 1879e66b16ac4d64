#pragma once
// three.js for the page, read from the npm package that scripts/setup.sh installs into the build
// tree with `npm ci` (web/package.json pins the version). Nothing is fetched at build, report or
// view time; without the package the report is still written, with a notice instead of a 3-D view.
#include <filesystem>
#include <string>

namespace df {

struct ThreeSources {
  std::string three_js;            ///< build/three.min.js (defines the global THREE)
  std::string orbit_controls_js;   ///< examples/js/controls/OrbitControls.js (THREE.OrbitControls)
  std::string missing;             ///< why the 3-D view is unavailable; empty when both were read
  bool available() const { return missing.empty(); }
};

/// The package folder compiled in: <build>/web/node_modules/three.
std::filesystem::path default_three_dir();

/// Reads both files from `three_dir`; never throws for missing files (see ThreeSources::missing).
ThreeSources read_three_sources(const std::filesystem::path& three_dir = default_three_dir());

}  // namespace df
