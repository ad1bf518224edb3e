#include "apps/cli/commands.hpp"
#include "apps/cli/common_options.hpp"
#include "apps/scenario/validate_command.hpp"

namespace stylet {

void addValidateCommand(CLI::App& app, int& exit_code) {
  struct Options {
    std::vector<std::string> files, overrides;
  };
  auto options = std::make_shared<Options>();
  CLI::App* validate = app.add_subcommand("validate", "Check scenarios and their plugins without running");
  validate->add_option("scenarios", options->files, "Scenario YAML files")
      ->required()
      ->check(CLI::ExistingFile);
  addOverridesOption(*validate, options->overrides);
  validate->callback(
      [options, &exit_code] { exit_code = runValidateCommand(options->files, options->overrides); });
}

}  // namespace stylet
