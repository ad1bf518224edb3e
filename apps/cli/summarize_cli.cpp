#include "apps/cli/commands.hpp"
#include "apps/cli/common_options.hpp"
#include "apps/summarize/summarize_command.hpp"

namespace stylet {

void addSummarizeCommand(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<SummarizeOptions>();
  CLI::App* summarize =
      app.add_subcommand("summarize", "A Markdown table of finished runs, from their summary.json");
  summarize->add_option("runs", o->run_folders, "Run folders")->required()->check(CLI::ExistingDirectory);
  summarize->add_option("--title", o->title, "A line above the table");
  summarize->callback([o, &exit_code] { exit_code = runSummarizeCommand(*o); });
}

}  // namespace stylet
