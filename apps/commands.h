#pragma once
// The dfslam program's subcommands. Each registers itself on the root CLI11 app; its callback
// reads the shared context (the loaded configuration) and throws df::InputError / df::UsageError,
// which main() turns into one message and exit code 1 / 2.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>

#include "apps/config.h"

namespace df::app {

struct Context {
  Config config;  ///< defaults, overridden by --config FILE before any subcommand runs
};

void register_config_command(CLI::App& root, Context& ctx);  // cmd_config.cpp
void register_info_command(CLI::App& root, Context& ctx);    // cmd_info.cpp
void register_eval_command(CLI::App& root, Context& ctx);    // cmd_eval.cpp
void register_demo_command(CLI::App& root, Context& ctx);    // cmd_demo.cpp
void register_track_command(CLI::App& root, Context& ctx);   // cmd_track.cpp
void register_synth_command(CLI::App& root, Context& ctx);   // cmd_synth.cpp
void register_net_commands(CLI::App& root, Context& ctx);    // cmd_net.cpp: train, net predict, net eval
void register_sfm_command(CLI::App& root, Context& ctx);     // cmd_sfm.cpp
void register_run_command(CLI::App& root, Context& ctx);     // cmd_run.cpp
void register_place_commands(CLI::App& root, Context& ctx);  // cmd_place.cpp: vocab, place-eval
void register_bench_command(CLI::App& root, Context& ctx);   // cmd_bench.cpp: bench, bench compare
void register_report_command(CLI::App& root, Context& ctx);  // cmd_report.cpp
void register_view_command(CLI::App& root, Context& ctx);    // cmd_view.cpp
void register_map_commands(CLI::App& root, Context& ctx);    // cmd_map.cpp: map info, map export

}  // namespace df::app
