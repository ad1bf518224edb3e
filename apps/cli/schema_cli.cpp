#include <iostream>

#include "apps/cli/commands.hpp"
#include "apps/cli/common_options.hpp"
#include "apps/scenario/plugin_keys.hpp"
#include "apps/scenario/scenario_schema.hpp"

namespace stylet {

void addSchemaCommand(CLI::App& app, int&) {
  app.add_subcommand("schema", "Print every scenario key with type, unit and default (Markdown)")
      ->callback([] { std::cout << schemaMarkdown(documentedScenarioKeys()); });
}

}  // namespace stylet
