#pragma once
// A benchmark suite file (`dfslam bench SUITE.yaml`): which sequences, which configurations.
//
//   name: quick
//   data_root: /data            # datasets' relative paths are taken under it (--data-root wins)
//   tables: {depth: full, trajectory: pho+rep}   # the configurations Tables II and III show
//   sequences:
//     - name: office_loop        # generated into DIR/sequences/office_loop (bench/…/synth)
//       synth: {scene: office, motion: loop, frames: 150, seed: 1, size: 320x240}
//     - name: fr1_xyz
//       dataset: tum/rgbd_dataset_freiburg1_xyz   # a folder io can open
//       kind: tum                # optional: detected otherwise
//       paper: tum/fr1_xyz       # its row in the paper's tables (bench/published.h)
//       hz: 30                   # source frame rate, for the real-time factor (default 30)
//       max_frames: 0            # 0: all
//   configurations:
//     - name: full
//       factors: all             # pho, pho+rep, pho+geo, all
//       connections: 3           # slam.mapping.connections
//       realtime: false
//       options: {slam: {mapping: {coarsest_level: 2}}}   # any other option overrides
//
// Parsing is strict (an unknown key is an error), and every error names the file and the line.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "synth/generator.h"

namespace df::bench {

struct SuiteSequence {
  std::string name;
  bool generated = false;
  synth::SequenceSpec spec;  ///< generated sequences
  std::string path;          ///< datasets: the folder (data_root applied)
  std::string kind;          ///< datasets: tum, icl, … (empty: detected)
  std::string paper;         ///< row id in the published tables (empty: none)
  double hz = 30;            ///< frame rate of the source
  int first = 0, max_frames = 0;
  int line = 0;              ///< where it is defined in the suite file
};

struct SuiteConfiguration {
  std::string name;
  std::string factors;             ///< empty: the configuration's default (slam.mapping.factors)
  std::optional<int> connections;  ///< slam.mapping.connections
  bool realtime = false;
  std::string options_yaml;        ///< further overrides, a YAML mapping (empty: none)
  int line = 0;
  int options_line = 0;            ///< line of `options:`, for error messages of the overrides
};

struct Suite {
  std::string file;  ///< source name used in messages
  std::string name;
  std::string data_root;
  std::vector<SuiteSequence> sequences;
  std::vector<SuiteConfiguration> configurations;
  std::string depth_configuration;       ///< Table II (default: the first configuration)
  std::string trajectory_configuration;  ///< Table III and the plots (default: the first)
};

/// Parses suite YAML; `data_root_override` (when not empty) replaces the file's data_root.
/// Throws InputError naming `source_name`, the line and the key.
Suite parse_suite(std::string_view yaml, const std::string& source_name, const std::string& data_root_override = "");
/// As parse_suite, reading `path`; relative data roots are taken relative to the suite file.
Suite read_suite_file(const std::string& path, const std::string& data_root_override = "");

}  // namespace df::bench
