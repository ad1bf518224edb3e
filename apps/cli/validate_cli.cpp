#include "apps/cli/commands.hpp"
#include "apps/scenario/validate_command.hpp"

namespace stylet {

void addValidateCommand(CommandLine& cli) {
  struct Options {
    std::vector<std::string> files, overrides;
  };
  auto o = std::make_shared<Options>();
  Subcommand validate = cli.add("validate", "Check scenarios and their plugins without running");
  validate.option("scenarios", o->files, "Scenario YAML files").required().existingFile();
  addOverridesOption(validate, o->overrides);
  validate.runs([o] { return runValidateCommand(o->files, o->overrides); });
}

}  // namespace stylet
