// `dfslam config [--dump]`: every option with its default (or with the values of --config FILE),
// with its accepted range.
#include <iostream>

#include "apps/commands.h"
#include "io/config_file.h"

namespace df::app {

void register_config_command(CLI::App& root, Context& ctx) {
  auto* cmd = root.add_subcommand("config", "Print the configuration as YAML");
  auto dump = std::make_shared<bool>(false);
  // Printing is the command's only action, so --dump is accepted but not needed.
  cmd->add_flag("--dump", *dump, "print every option with its value (the default action; kept for scripts)");
  cmd->callback([&ctx, dump] {  // `dump` kept alive: CLI11 writes into it
    std::cout << "# dfslam configuration: every option with its value. Load an edited copy with\n"
                 "#   dfslam --config FILE <command>\n"
                 "# Keys left out keep their defaults; unknown keys are an error.\n\n"
              << dump_options_yaml(ctx.config);
  });
}

}  // namespace df::app
