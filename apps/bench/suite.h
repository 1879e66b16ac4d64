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
//   bounds:                      # optional: regression bounds, checked after the runs (bounds.h)
//     - metric: ate_rmse_m       # a metric of results.json (metrics.h: metric_names()), in its
//                                # units there (ATE in m, depth_pc110 a fraction: 0.5 is 50 %)
//       max: 0.05                # exactly one of max: (value must be <= it) and min: (>= it)
//       sequence: office_loop    # optional: only this sequence (default: every sequence)
//       configuration: all       # optional: only this configuration (default: every one)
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

/// A regression bound: every matching run's median of `metric` must be <= limit (is_max) or
/// >= limit. `dfslam bench` exits with status 1 when one is violated (bounds.h).
struct SuiteBound {
  std::string metric;
  bool is_max = true;         ///< `max:` (else `min:`)
  double limit = 0;
  std::string sequence;       ///< empty: every sequence
  std::string configuration;  ///< empty: every configuration
  int line = 0;
};

struct Suite {
  std::string file;  ///< source name used in messages
  std::string name;
  std::string data_root;
  std::vector<SuiteSequence> sequences;
  std::vector<SuiteConfiguration> configurations;
  std::vector<SuiteBound> bounds;
  std::string depth_configuration;       ///< Table II (default: the first configuration)
  std::string trajectory_configuration;  ///< Table III and the plots (default: the first)
};

/// Parses suite YAML; `data_root_override` (when not empty) replaces the file's data_root.
/// Throws InputError naming `source_name`, the line and the key.
Suite parse_suite(std::string_view yaml, const std::string& source_name, const std::string& data_root_override = "");
/// As parse_suite, reading `path`; relative data roots are taken relative to the suite file.
Suite read_suite_file(const std::string& path, const std::string& data_root_override = "");

}  // namespace df::bench
