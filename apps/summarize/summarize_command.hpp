#pragma once
/// @file
/// `stylet summarize`: a Markdown table of finished runs, read from their summary.json (errors against the
/// paper's figures where the scenario quotes them, solve time, tension, real-time factor), so that the
/// figures in the documentation are generated from results/, not retyped.

#include <string>
#include <vector>

namespace stylet {

struct SummarizeOptions {
  std::vector<std::string> run_folders;
  std::string title;  ///< a line above the table; empty: none
};

/// Returns the exit code (0, or 2 when a folder has no readable summary.json).
int runSummarizeCommand(const SummarizeOptions& options);

}  // namespace stylet
