#include "apps/cli/commands.hpp"
#include "apps/plugins/plugins_command.hpp"

namespace stylet {

void addPluginsCommand(CommandLine& cli) {
  cli.add("plugins", "List the plugins found, and why any were refused").runs([] {
    return runPluginsCommand();
  });
}

}  // namespace stylet
