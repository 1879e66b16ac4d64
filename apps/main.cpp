// dfslam: the command-line program. Subcommands live in cmd_*.cpp; this file parses the global
// options, loads the configuration and turns errors into one message and an exit code:
// 0 success, 1 runtime error (bad input file, failed write), 2 usage error.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "apps/commands.h"
#include "apps/openmp_spin.h"
#include "apps/thread_budget.h"
#include "core/error.h"
#include "io/config_file.h"
#include "io/interrupt_cleanup.h"

int main(int argc, char** argv) {
  using namespace df;
  // First of all: bounded OpenMP spinning, so that a busy neighbour process does not slow the
  // network twentyfold (this may re-execute the program once).
  app::bound_openmp_spinning(argv);
  // Before any thread exists: an interrupted run removes its unfinished output folders.
  install_interrupt_cleanup();
  CLI::App app{"dfslam: dense monocular SLAM with a learned depth prior (DeepFactors), on the CPU"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "dfslam 0.1.0");

  // Log to stderr: stdout carries results (tables, --json, YAML).
  spdlog::set_default_logger(spdlog::stderr_color_mt("dfslam"));
  app::Context ctx;
  std::string config_path;
  std::string log_level = "info";
  app.add_option("--config", config_path, "YAML configuration file (see `dfslam config --dump`)");
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}));
  // Runs after the command line is parsed and before the chosen subcommand runs.
  app.parse_complete_callback([&] {
    spdlog::set_level(spdlog::level::from_str(log_level));
    spdlog::debug("OpenMP waiting: {}", app::openmp_waiting_settings());
    if (!config_path.empty()) load_options_file(config_path, ctx.config);
    check_option_ranges(ctx.config);  // the file's values are checked as read; this catches the defaults
    app::apply_thread_budget(ctx.config);
  });

  app::register_config_command(app, ctx);
  app::register_info_command(app, ctx);
  app::register_eval_command(app, ctx);
  app::register_demo_command(app, ctx);
  app::register_track_command(app, ctx);
  app::register_synth_command(app, ctx);
  app::register_net_commands(app, ctx);
  app::register_sfm_command(app, ctx);
  app::register_run_command(app, ctx);
  app::register_place_commands(app, ctx);
  app::register_bench_command(app, ctx);
  app::register_report_command(app, ctx);
  app::register_view_command(app, ctx);
  app::register_map_commands(app, ctx);

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help, --version
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  } catch (const UsageError& e) {
    std::cerr << "dfslam: " << e.what() << "\n";
    return 2;
  } catch (const InputError& e) {
    std::cerr << "dfslam: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "dfslam: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
