#include "apps/run/log_columns.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string_view>

namespace stylet {
namespace {

// The fields of one line (log.csv has no quoted fields: its texts are single words).
void splitFields(std::string_view line, std::vector<std::string_view>& fields) {
  fields.clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(
        line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) return;
    start = comma + 1;
  }
}

bool parseNumber(std::string_view field, double& value) {
  const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
  return error == std::errc() && end == field.data() + field.size();
}

}  // namespace

std::vector<LogColumn> readLogColumns(const std::filesystem::path& log_csv) {
  std::ifstream in(log_csv, std::ios::binary);
  if (!in) throw LogColumnsError(log_csv.string() + ": cannot be read");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  const std::string text = bytes.str();
  std::string_view rest(text);
  std::vector<LogColumn> columns;
  std::vector<std::string_view> fields;
  std::size_t line_number = 0;
  while (!rest.empty()) {
    const std::size_t end = rest.find('\n');
    std::string_view line = rest.substr(0, end);
    rest = end == std::string_view::npos ? std::string_view() : rest.substr(end + 1);
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty()) continue;
    splitFields(line, fields);
    if (columns.empty()) {
      for (std::string_view name : fields) columns.push_back({std::string(name), false, {}, {}});
      continue;
    }
    if (fields.size() != columns.size())
      throw LogColumnsError(log_csv.string() + ":" + std::to_string(line_number) + ": " +
                            std::to_string(fields.size()) + " fields, the header has " +
                            std::to_string(columns.size()));
    const bool first_row = columns.front().numbers.empty() && columns.front().texts.empty();
    for (std::size_t c = 0; c < fields.size(); ++c) {
      LogColumn& column = columns[c];
      double value = std::nan("");
      const bool number = parseNumber(fields[c], value);
      if (first_row) column.text = !number && !fields[c].empty();
      if (column.text) {
        column.texts.emplace_back(fields[c]);
      } else {
        column.numbers.push_back(number ? value : std::nan(""));
      }
    }
  }
  if (columns.empty()) throw LogColumnsError(log_csv.string() + ": empty (no header)");
  return columns;
}

}  // namespace stylet
