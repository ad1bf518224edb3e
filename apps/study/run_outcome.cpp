#include "apps/study/run_outcome.hpp"

#include <charconv>
#include <fstream>
#include <nlohmann/json.hpp>

#include "apps/study/factor_distribution.hpp"
#include "common/regular_input_file.hpp"

namespace stylet {
namespace {

std::optional<std::string> valueAt(const nlohmann::json& root, const std::string& path) {
  const nlohmann::json* node = &root;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t dot = path.find('.', start);
    const std::string part = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (node->is_array()) {  // a list's element by its index: final_position_mm.2
      if (part.empty() || part.size() > 9 || part.find_first_not_of("0123456789") != std::string::npos)
        return std::nullopt;
      const std::size_t index = std::stoul(part);
      if (index >= node->size()) return std::nullopt;
      node = &(*node)[index];
    } else {
      if (!node->is_object() || !node->contains(part)) return std::nullopt;
      node = &(*node)[part];
    }
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  if (node->is_null()) return std::nullopt;
  if (node->is_number()) return roundTripText(node->get<double>());
  if (node->is_boolean()) return node->get<bool>() ? "true" : "false";
  if (node->is_string()) return node->get<std::string>();
  return node->dump();  // a list or an object: its JSON text
}

std::optional<double> numberOf(const std::string& text) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

}  // namespace

std::optional<SummaryFields> readSummaryFields(const std::filesystem::path& run_dir,
                                               const std::vector<std::string>& paths) {
  std::ifstream in = openRegularInputFile(run_dir / "summary.json");
  if (!in) return std::nullopt;
  nlohmann::json summary;
  try {
    summary = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;  // cut short by a crash
  }
  if (!summary.is_object()) return std::nullopt;
  SummaryFields fields;
  fields.state = valueAt(summary, "state").value_or("");
  fields.stop_reason = valueAt(summary, "stop_reason").value_or("");
  for (const std::string& path : paths) fields.values.push_back(valueAt(summary, path));
  return fields;
}

bool meetsCriteria(const std::vector<SuccessCriterion>& criteria, const std::string& state,
                   const std::vector<std::optional<std::string>>& values) {
  if (criteria.empty()) return state == "finished";
  for (std::size_t i = 0; i < criteria.size(); ++i) {
    const SuccessCriterion& c = criteria[i];
    const std::optional<std::string>& value = i < values.size() ? values[i] : std::nullopt;
    if (!value) return false;
    if (c.equals) {
      if (*value != *c.equals) return false;
      continue;
    }
    const std::optional<double> number = numberOf(*value);
    if (!number) return false;
    if (c.at_most && !(*number <= *c.at_most)) return false;
    if (c.at_least && !(*number >= *c.at_least)) return false;
  }
  return true;
}

}  // namespace stylet
