#include "apps/study/study_report.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "apps/exit_codes.hpp"
#include "apps/run/gnuplot.hpp"
#include "apps/study/convergence_report.hpp"
#include "apps/study/factor_distribution.hpp"
#include "apps/study/paired_report.hpp"
#include "common/checked_output.hpp"
#include "common/csv_field.hpp"

namespace stylet {
namespace {

// A factor with at most this many distinct values is reported per value; one with more, per quintile.
constexpr std::size_t kMaxLevels = 12;
constexpr int kBins = 5;

std::string shortNumber(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.4g", value);
  return buffer;
}

void finish(const RunsTable& table, ReportGroup& g) {
  for (std::size_t r : g.rows)
    if (table.rows[r][table.success_column] == "true") ++g.successes;
  if (!g.rows.empty()) g.success = wilsonInterval(g.successes, g.rows.size());
  for (std::size_t c : table.metric_columns) {
    std::vector<double> values;
    for (std::size_t r : g.rows)
      if (const auto v = cellNumber(table.rows[r][c])) values.push_back(*v);
    g.metrics.push_back(metricStatistics(std::move(values)));
  }
}

// A file name from a key: letters, digits and underscores.
std::string fileStem(const std::string& key) {
  std::string stem;
  for (char c : key) stem += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return stem;
}

void writeSummaryCsv(const std::filesystem::path& file, const RunsTable& table,
                     const std::vector<ReportGroup>& groups) {
  CheckedFile csv(file);
  csv.stream().precision(10);
  csv << "factor,level,runs,succeeded,success_rate,success_low_95,success_high_95,metric,count,mean,std,min,"
         "p05,"
         "median,p95,max\n";
  for (const ReportGroup& g : groups) {
    for (std::size_t m = 0; m < g.metrics.size(); ++m) {
      const MetricStatistics& s = g.metrics[m];
      csv << csvField(g.factor) << ',' << csvField(g.level) << ',' << g.rows.size() << ',' << g.successes
          << ',' << g.success.rate << ',' << g.success.low << ',' << g.success.high << ','
          << csvField(table.header[table.metric_columns[m]]) << ',' << s.count;
      if (s.count > 0) {
        csv << ',' << s.mean << ',' << s.standard_deviation << ',' << s.minimum << ',' << s.p05 << ','
            << s.median << ',' << s.p95 << ',' << s.maximum << '\n';
      } else {
        csv << ",,,,,,,\n";
      }
    }
  }
  csv.close();
}

void writeSummaryJson(const std::filesystem::path& file, const RunsTable& table,
                      const std::vector<ReportGroup>& groups) {
  nlohmann::json out = nlohmann::json::array();
  for (const ReportGroup& g : groups) {
    nlohmann::json metrics = nlohmann::json::object();
    for (std::size_t m = 0; m < g.metrics.size(); ++m) {
      const MetricStatistics& s = g.metrics[m];
      nlohmann::json entry = {{"count", s.count}};
      if (s.count > 0) {
        entry.update({{"mean", s.mean},
                      {"std", s.standard_deviation},
                      {"min", s.minimum},
                      {"p05", s.p05},
                      {"median", s.median},
                      {"p95", s.p95},
                      {"max", s.maximum}});
      }
      metrics[table.header[table.metric_columns[m]]] = entry;
    }
    out.push_back(
        {{"factor", g.factor},
         {"level", g.level},
         {"runs", g.rows.size()},
         {"succeeded", g.successes},
         {"success_rate", {{"rate", g.success.rate}, {"low_95", g.success.low}, {"high_95", g.success.high}}},
         {"metrics", metrics}});
  }
  CheckedFile json(file);
  json << out.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  json.close();
}

// Plot data and the gnuplot script: each metric against each numeric factor (successful runs and the others
// apart), the success rate per level of each factor with its interval, each metric's distribution.
std::string writePlots(const std::filesystem::path& dir, const RunsTable& table,
                       const std::vector<ReportGroup>& groups) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return dir.string() + ": " + ec.message();
  {
    CheckedFile points(dir / "runs_numeric.csv");
    points.stream().precision(10);
    for (const auto& row : table.rows) {
      points << (row[table.success_column] == "true" ? 1 : 0);
      for (std::size_t c : table.factor_columns) points << ',' << (cellNumber(row[c]) ? row[c] : "NaN");
      for (std::size_t c : table.metric_columns) points << ',' << (cellNumber(row[c]) ? row[c] : "NaN");
      points << '\n';
    }
    points.close();
    CheckedFile levels(dir / "levels.csv");
    for (const ReportGroup& g : groups) {
      if (g.factor == "all") continue;
      levels << csvField(g.factor) << ',' << csvField(g.level) << ',' << g.success.rate << ','
             << g.success.low << ',' << g.success.high << '\n';
    }
    levels.close();
  }
  CheckedFile script(dir / "report.gp");
  std::ostream& gp = script.stream();
  gp << "set datafile separator ','\nset terminal pngcairo size 1200,420 font 'Sans,10' noenhanced\nset "
        "grid\n";
  const std::size_t factors = table.factor_columns.size();
  for (std::size_t m = 0; m < table.metric_columns.size(); ++m) {
    const std::string metric = table.header[table.metric_columns[m]];
    const std::size_t column = 2 + factors + m;
    gp << "set output '" << fileStem(metric) << "_by_factor.png'\nset multiplot layout 1,"
       << std::max<std::size_t>(1, factors) << " title '" << gnuplotText(metric) << "'\n";
    for (std::size_t f = 0; f < factors; ++f) {
      gp << "set xlabel '" << gnuplotText(table.header[table.factor_columns[f]]) << "'\nset ylabel '"
         << gnuplotText(metric) << "'\nplot 'runs_numeric.csv' u ($1==1?$" << 2 + f << ":NaN):" << column
         << " w p pt 7 ps 0.4 t 'succeeded', '' u ($1==0?$" << 2 + f << ":NaN):" << column
         << " w p pt 7 ps 0.4 t 'not'\n";
    }
    gp << "unset multiplot\n";
    gp << "set output '" << fileStem(metric) << "_distribution.png'\nset xlabel '" << gnuplotText(metric)
       << "'\nset ylabel 'runs'\nstats 'runs_numeric.csv' u " << column << " nooutput\n"
       << "if (STATS_records > 0 && STATS_max > STATS_min) { width = (STATS_max - STATS_min) / 40.0; "
          "plot 'runs_numeric.csv' u (width*floor($"
       << column << "/width)+width/2):(1) smooth freq w boxes t '' }\n";
  }
  gp << "set output 'success_rate.png'\nset multiplot layout 1," << std::max<std::size_t>(1, factors)
     << " title 'success rate (95 % Wilson interval)'\nset yrange [0:1.05]\nset ylabel 'success rate'\nset "
        "xtics rotate by 30 right\n";
  std::size_t line = 0;
  for (std::size_t f = 0; f < factors; ++f) {
    std::size_t count = 0;
    for (const ReportGroup& g : groups)
      if (g.factor == table.header[table.factor_columns[f]]) ++count;
    gp << "set xlabel '" << gnuplotText(table.header[table.factor_columns[f]])
       << "'\nplot 'levels.csv' every ::" << line << "::" << line + count - 1
       << " u 0:3:4:5:xtic(2) w yerrorbars pt 7 t ''\n";
    line += count;
  }
  gp << "unset multiplot\n";
  script.close();
  return runGnuplot(dir, "report.gp");
}

}  // namespace

std::vector<ReportGroup> reportGroups(const RunsTable& table) {
  std::vector<ReportGroup> groups(1);
  groups[0].factor = groups[0].level = "all";
  for (std::size_t r = 0; r < table.rows.size(); ++r) groups[0].rows.push_back(r);
  finish(table, groups[0]);
  for (std::size_t c : table.factor_columns) {
    const std::string& key = table.header[c];
    std::map<std::string, std::vector<std::size_t>> by_value;
    for (std::size_t r = 0; r < table.rows.size(); ++r) by_value[table.rows[r][c]].push_back(r);
    bool numeric = true;
    for (const auto& [value, rows] : by_value) numeric = numeric && cellNumber(value).has_value();
    std::vector<ReportGroup> levels;
    if (by_value.size() <= kMaxLevels || !numeric) {
      for (auto& [value, rows] : by_value) levels.push_back({key, value, rows, 0, {}, {}});
      if (numeric) {
        std::sort(levels.begin(), levels.end(), [](const ReportGroup& a, const ReportGroup& b) {
          return *cellNumber(a.level) < *cellNumber(b.level);
        });
      }
    } else {
      // Quintiles of the drawn values: equal counts of runs, labelled by the range they cover.
      std::vector<std::pair<double, std::size_t>> order;
      for (std::size_t r = 0; r < table.rows.size(); ++r) order.push_back({*cellNumber(table.rows[r][c]), r});
      std::sort(order.begin(), order.end());
      for (int b = 0; b < kBins; ++b) {
        const std::size_t first = order.size() * static_cast<std::size_t>(b) / kBins,
                          last = order.size() * static_cast<std::size_t>(b + 1) / kBins;
        if (first == last) continue;
        ReportGroup g{
            key, "[" + shortNumber(order[first].first) + ", " + shortNumber(order[last - 1].first) + "]",
            {},  0,
            {},  {}};
        for (std::size_t i = first; i < last; ++i) g.rows.push_back(order[i].second);
        levels.push_back(std::move(g));
      }
    }
    for (ReportGroup& g : levels) {
      finish(table, g);
      groups.push_back(std::move(g));
    }
  }
  return groups;
}

int runStudyReportCommand(const std::filesystem::path& study_dir, bool plots) {
  RunsTable table;
  try {
    table = readRunsTable(study_dir);
  } catch (const RunsTableError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (table.rows.empty()) {
    std::cerr << "error: " << (study_dir / "runs.csv").string() << ": no runs yet\n";
    return kExitBadInput;
  }
  const std::vector<ReportGroup> groups = reportGroups(table);
  try {
    writeSummaryCsv(study_dir / "study_summary.csv", table, groups);
    writeSummaryJson(study_dir / "study_summary.json", table, groups);
  } catch (const OutputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitRunStopped;
  }
  std::printf("%-40s %-22s %6s %9s %17s", "factor", "level", "runs", "success", "95% interval");
  const std::size_t shown = std::min<std::size_t>(table.metric_columns.size(), 2);
  for (std::size_t m = 0; m < shown; ++m)
    std::printf("  %s median / p95", table.header[table.metric_columns[m]].c_str());
  std::printf("\n");
  for (const ReportGroup& g : groups) {
    std::printf("%-40s %-22s %6zu %8.1f%% %7.1f%% - %5.1f%%", g.factor.c_str(), g.level.c_str(),
                g.rows.size(), 100 * g.success.rate, 100 * g.success.low, 100 * g.success.high);
    for (std::size_t m = 0; m < shown; ++m) {
      const MetricStatistics& s = g.metrics[m];
      if (s.count == 0) {
        std::printf("  %*s", static_cast<int>(table.header[table.metric_columns[m]].size() + 13), "-");
      } else {
        std::printf("  %*s", static_cast<int>(table.header[table.metric_columns[m]].size() + 13),
                    (shortNumber(s.median) + " / " + shortNumber(s.p95)).c_str());
      }
    }
    std::printf("\n");
  }
  std::cerr << "summary in " << (study_dir / "study_summary.csv").string() << " and study_summary.json\n";
  try {
    const StudyRecord record = readStudyRecord(study_dir);
    const std::string convergence = writeConvergenceReport(study_dir / "convergence.csv", table, record);
    if (!convergence.empty()) {
      std::printf("\n%s", convergence.c_str());
      std::cerr << "convergence in " << (study_dir / "convergence.csv").string() << "\n";
    }
    const std::string paired = writePairedReport(study_dir / "paired.csv", table, record);
    if (!paired.empty()) {
      std::printf("\n%s", paired.c_str());
      std::cerr << "pairs in " << (study_dir / "paired.csv").string() << "\n";
    }
  } catch (const StudyFolderError&) {
    // a runs.csv without its study.json: the table alone, no refinements known
  } catch (const OutputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitRunStopped;
  }
  if (plots) {
    try {
      if (const std::string problem = writePlots(study_dir / "plots", table, groups); !problem.empty())
        std::cerr << "warning: no plots: " << problem << "\n";
    } catch (const OutputError& e) {
      std::cerr << "error: " << e.what() << "\n";
      return kExitRunStopped;
    }
  }
  return kExitOk;
}

}  // namespace stylet
