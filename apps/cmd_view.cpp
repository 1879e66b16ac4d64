// `dfslam view RUN_DIR|MAP [--port 8080] [--bind 127.0.0.1]`: serves the report page of a finished run
// (src/viz), or of a saved map, over HTTP until interrupted. Binds to the loopback address unless told otherwise.
#include <atomic>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <string>
#include <thread>

#include "apps/commands.h"
#include "apps/map_run_folder.h"
#include "io/interrupt_cleanup.h"
#include "viz/run_resources.h"
#include "viz/viewer_server.h"

namespace df::app {

void register_view_command(CLI::App& root, Context& ctx) {
  struct Args {
    std::string run_dir, groundtruth;
    int port = 8080;
    std::string bind = "127.0.0.1";
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = root.add_subcommand("view", "Serve the report page of a run folder over HTTP (localhost by default)");
  cmd->add_option("RUN_DIR", args->run_dir, "folder written by `dfslam run --out`, or a map file (`--save-map`)")
      ->required();
  cmd->add_option("--port", args->port, "TCP port (refused when in use; 0: any free one, printed)")
      ->capture_default_str()
      ->check(CLI::Range(0, 65535));
  cmd->add_option("--bind", args->bind, "address to listen on; anything but loopback exposes the run to the network")
      ->capture_default_str();
  cmd->add_option("--groundtruth", args->groundtruth, "TUM ground truth (default: the source folder's groundtruth.txt)");
  cmd->callback([args, &ctx] {
    ReportOptions options;
    options.groundtruth = args->groundtruth;
    options.viz = ctx.config.viz;
    const BuiltReport report = build_report_of_run_or_map(args->run_dir, ctx.config.slam.output, options);
    if (!report.three_missing.empty())
      std::cerr << "dfslam view: warning: the 3-D view is unavailable: " << report.three_missing << "\n";
    ResourceStore store;
    put_report_resources(report, store);
    const bool loopback = args->bind == "127.0.0.1" || args->bind == "::1" || args->bind == "localhost";
    if (!loopback)
      std::cerr << "\n*** WARNING: dfslam view listens on " << args->bind
                << ", not on localhost: anyone who can reach this machine can read this run. ***\n\n";
    ViewerServer server(store);
    server.start(args->bind, args->port);
    const std::string host = args->bind.find(':') != std::string::npos ? "[" + args->bind + "]" : args->bind;
    std::cout << "dfslam view: serving " << args->run_dir << " at http://" << host << ":" << server.port()
              << "/ (Ctrl-C stops)" << std::endl;
    // Ctrl-C or SIGTERM ends serving with exit status 0 (a second one ends the program at once).
    std::atomic<bool> stop{false};
    const GracefulStop graceful(stop);
    while (!stop.load()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    server.stop();
  });
}

}  // namespace df::app
