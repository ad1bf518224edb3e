#include "apps/cli/commands.hpp"
#include "apps/summarize/summarize_command.hpp"

namespace stylet {

void addSummarizeCommand(CommandLine& cli) {
  auto o = std::make_shared<SummarizeOptions>();
  Subcommand summarize = cli.add("summarize", "A Markdown table of finished runs, from their summary.json");
  summarize.option("runs", o->run_folders, "Run folders").required().existingDirectory();
  summarize.option("--title", o->title, "A line above the table");
  summarize.runs([o] { return runSummarizeCommand(*o); });
}

}  // namespace stylet
