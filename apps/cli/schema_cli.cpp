#include <iostream>

#include "apps/cli/commands.hpp"
#include "apps/exit_codes.hpp"
#include "apps/scenario/plugin_keys.hpp"
#include "apps/scenario/scenario_schema.hpp"

namespace stylet {

void addSchemaCommand(CommandLine& cli) {
  cli.add("schema", "Print every scenario key with type, unit and default (Markdown)").runs([] {
    std::cout << schemaMarkdown(documentedScenarioKeys());
    return kExitOk;
  });
}

}  // namespace stylet
