#include "apps/cli/commands.hpp"
#include "apps/cli/common_options.hpp"
#include "apps/plugins/plugins_command.hpp"

namespace stylet {

void addPluginsCommand(CLI::App& app, int& exit_code) {
  app.add_subcommand("plugins", "List the plugins found, and why any were refused")->callback([&exit_code] {
    exit_code = runPluginsCommand();
  });
}

}  // namespace stylet
