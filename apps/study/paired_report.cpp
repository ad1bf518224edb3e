#include "apps/study/paired_report.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <set>

#include "common/checked_output.hpp"
#include "common/csv_field.hpp"

namespace stylet {
namespace {

// Other factors with at most this many values give a group per value.
constexpr std::size_t kMaxGroupLevels = 12;

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3f", value);
  return text;
}

struct Pair {
  std::optional<std::size_t> first, second;  ///< rows at the paired factor's first and second level
};

struct PairedStatistics {
  std::size_t pairs = 0, first_larger = 0;
  double sum_first = 0, sum_second = 0, max_first = -INFINITY, max_second = -INFINITY;
};

}  // namespace

std::string writePairedReport(const std::filesystem::path& csv_file, const RunsTable& table,
                              const StudyRecord& record) {
  if (record.paired_column.empty() || record.paired_levels.size() != 2) return "";
  const std::optional<std::size_t> paired = table.column(record.paired_column);
  if (!paired) return "";
  std::map<std::string, Pair> pairs;
  std::vector<std::string> order;
  for (std::size_t row = 0; row < table.rows.size(); ++row) {
    const std::vector<std::string>& values = table.rows[row];
    std::string context = values[1] + '\x1f' + values[2] + '\x1f' + values[3];
    for (std::size_t c : table.factor_columns)
      if (c != *paired) context += '\x1f' + values[c];
    auto [it, inserted] = pairs.try_emplace(context);
    if (inserted) order.push_back(context);
    if (values[*paired] == record.paired_levels[0]) it->second.first = row;
    if (values[*paired] == record.paired_levels[1]) it->second.second = row;
  }
  // Groups: all pairs, then each level of each other factor with few enough levels.
  std::vector<std::pair<std::string, std::vector<const Pair*>>> groups = {{"all", {}}};
  for (const std::string& context : order)
    if (pairs[context].first && pairs[context].second) groups[0].second.push_back(&pairs[context]);
  for (std::size_t c : table.factor_columns) {
    if (c == *paired) continue;
    std::map<std::string, std::vector<const Pair*>> by_level;
    for (const Pair* p : groups[0].second) by_level[table.rows[*p->first][c]].push_back(p);
    if (by_level.size() < 2 || by_level.size() > kMaxGroupLevels) continue;
    for (auto& [level, members] : by_level) groups.push_back({table.header[c] + " = " + level, members});
  }

  CheckedFile csv(csv_file);
  csv << "group,metric,pairs,mean_first,mean_second,max_first,max_second,first_larger\n";
  const std::string& a = record.paired_levels[0];
  const std::string& b = record.paired_levels[1];
  std::string text = "paired by " + record.paired_column + " (" + a + " against " + b +
                     "; runs alike in everything else): mean and max at " + a + " / at " + b +
                     ", and at how " + "many pairs " + a + " is the larger\n";
  for (const auto& [group, members] : groups) {
    text += "  " + group + " (" + std::to_string(members.size()) + " pairs)\n";
    for (std::size_t m : table.metric_columns) {
      PairedStatistics s;
      for (const Pair* p : members) {
        const auto x = cellNumber(table.rows[*p->first][m]), y = cellNumber(table.rows[*p->second][m]);
        if (!x || !y) continue;
        ++s.pairs;
        s.sum_first += *x;
        s.sum_second += *y;
        s.max_first = std::max(s.max_first, *x);
        s.max_second = std::max(s.max_second, *y);
        if (*x > *y) ++s.first_larger;
      }
      if (s.pairs == 0) continue;
      const double n = static_cast<double>(s.pairs);
      char line[400];
      std::snprintf(line, sizeof(line), "    %-28s mean %s / %s  max %s / %s  %s larger at %zu of %zu\n",
                    table.header[m].c_str(), number(s.sum_first / n).c_str(),
                    number(s.sum_second / n).c_str(), number(s.max_first).c_str(),
                    number(s.max_second).c_str(), a.c_str(), s.first_larger, s.pairs);
      text += line;
      csv << csvField(group) << ',' << csvField(table.header[m]) << ',' << s.pairs << ',' << s.sum_first / n
          << ',' << s.sum_second / n << ',' << s.max_first << ',' << s.max_second << ',' << s.first_larger
          << '\n';
    }
  }
  csv.close();
  return text;
}

}  // namespace stylet
