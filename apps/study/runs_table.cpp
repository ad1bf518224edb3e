#include "apps/study/runs_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "common/regular_input_file.hpp"

namespace stylet {

std::optional<double> cellNumber(const std::string& text) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
    return std::nullopt;
  return value;
}

std::vector<std::vector<std::string>> parseCsv(const std::string& text) {
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record;
  std::string field;
  bool quoted = false, any = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
      continue;
    }
    if (c == '"') {
      quoted = any = true;
    } else if (c == ',') {
      record.push_back(std::move(field));
      field.clear();
      any = true;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      if (any || !field.empty()) {
        record.push_back(std::move(field));
        records.push_back(std::move(record));
      }
      record.clear();
      field.clear();
      any = false;
    } else {
      field += c;
      any = true;
    }
  }
  if (any || !field.empty()) {
    record.push_back(std::move(field));
    records.push_back(std::move(record));
  }
  return records;
}

std::optional<std::size_t> RunsTable::column(const std::string& name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) return std::nullopt;
  return static_cast<std::size_t>(it - header.begin());
}

RunsTable readRunsTable(const std::filesystem::path& study_dir) {
  const std::filesystem::path file = study_dir / "runs.csv";
  std::ifstream in = openRegularInputFile(file);
  if (!in) throw RunsTableError(file.string() + ": cannot be read (is this a study folder?)");
  std::ostringstream text;
  text << in.rdbuf();
  std::vector<std::vector<std::string>> records = parseCsv(text.str());
  if (records.empty()) throw RunsTableError(file.string() + ": empty");
  RunsTable table;
  table.header = std::move(records.front());
  const auto position = [&](const std::string& name) {
    const auto c = table.column(name);
    if (!c) throw RunsTableError(file.string() + ":1: no column '" + name + "': not a study's runs table");
    return *c;
  };
  const std::size_t seed = position("seed"), state = position("state"), success = position("success"),
                    reason = position("reason");
  if (!(seed < state && state + 1 == success && success < reason && reason + 1 == table.header.size()))
    throw RunsTableError(file.string() + ":1: columns out of order: not a study's runs table");
  for (std::size_t c = seed + 1; c < state; ++c) table.factor_columns.push_back(c);
  for (std::size_t c = success + 1; c < reason; ++c) table.metric_columns.push_back(c);
  table.state_column = state;
  table.success_column = success;
  for (std::size_t r = 1; r < records.size(); ++r) {
    if (records[r].size() != table.header.size())
      throw RunsTableError(file.string() + ": record " + std::to_string(r + 1) + " has " +
                           std::to_string(records[r].size()) + " fields, the header " +
                           std::to_string(table.header.size()));
    table.rows.push_back(std::move(records[r]));
  }
  return table;
}

}  // namespace stylet
