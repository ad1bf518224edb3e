#include "apps/run/summary_file.hpp"

#include <fstream>
#include <nlohmann/json.hpp>

#include "apps/io/command_input_error.hpp"

namespace stylet {

nlohmann::json readRunSummary(const std::filesystem::path& run) {
  const std::filesystem::path file = run / "summary.json";
  std::ifstream in(file);
  if (!in) throw CommandInputError(file.string() + ": cannot be read");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw CommandInputError(file.string() + ": " + e.what());
  }
}

}  // namespace stylet
