#include "apps/summarize/summarize_command.hpp"

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "apps/exit_codes.hpp"
#include "apps/io/command_input_error.hpp"
#include "apps/run/summary_file.hpp"

namespace stylet {
namespace {

// A number of a summary at `format`, "-" where the run has none (open-loop runs have no error).
std::string figure(const nlohmann::json& value, const char* format) {
  if (!value.is_number()) return "-";
  char text[32];
  std::snprintf(text, sizeof(text), format, value.get<double>());
  return text;
}

nlohmann::json at(const nlohmann::json& object, const char* key) {
  return object.is_object() && object.contains(key) ? object[key] : nlohmann::json();
}

}  // namespace

int runSummarizeCommand(const SummarizeOptions& options) {
  std::vector<nlohmann::json> summaries;
  try {
    for (const auto& run : options.run_folders) summaries.push_back(readRunSummary(run));
  } catch (const CommandInputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (!options.title.empty()) std::cout << options.title << "\n\n";
  std::cout
      << "| run | state | final error mm | paper | max error mm | paper | median solve us | max tension N "
         "| real-time factor |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const nlohmann::json& s : summaries) {
    const nlohmann::json paper = at(s, "paper");
    std::cout << "| " << at(s, "scenario").get<std::string>() << " | " << at(s, "state").get<std::string>()
              << " | " << figure(at(s, "final_error_mm"), "%.4f") << " | "
              << figure(at(paper, "final_error_mm"), "%.4g") << " | " << figure(at(s, "max_error_mm"), "%.4f")
              << " | " << figure(at(paper, "max_error_mm"), "%.4g") << " | "
              << figure(at(at(s, "solve_time_us"), "median"), "%.0f") << " | "
              << figure(at(s, "max_tension_N"), "%.3f") << " | " << figure(at(s, "real_time_factor"), "%.0f")
              << " |\n";
  }
  return kExitOk;
}

}  // namespace stylet
