#include "apps/run/summary_file.hpp"

#include <fstream>
#include <nlohmann/json.hpp>

#include "apps/io/command_input_error.hpp"
#include "common/regular_input_file.hpp"

namespace stylet {

nlohmann::json readRunSummary(const std::filesystem::path& run) {
  const std::filesystem::path file = run / "summary.json";
  if (const std::string problem = regularInputFileProblem(file); !problem.empty())
    throw CommandInputError(file.string() + ": " + problem);
  std::ifstream in(file);
  if (!in) throw CommandInputError(file.string() + ": cannot be read");
  nlohmann::json summary;
  try {
    summary = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw CommandInputError(file.string() + ": " + e.what());
  }
  // What every reader takes for given: an object naming its scenario and its state.
  if (!summary.is_object() || !summary.contains("scenario") || !summary["scenario"].is_string() ||
      !summary.contains("state") || !summary["state"].is_string())
    throw CommandInputError(
        file.string() + ": not a run's summary (expected an object with the text fields scenario and state)");
  return summary;
}

}  // namespace stylet
