#include "apps/study/convergence_report.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>

#include "apps/study/convergence_analysis.hpp"
#include "common/checked_output.hpp"
#include "common/csv_field.hpp"

namespace stylet {
namespace {

std::string fixed(double value, int digits = 4) {
  if (std::abs(value) < 0.5 * std::pow(10.0, -digits)) value = 0.0;  // no "-0.0000"
  char text[48];
  std::snprintf(text, sizeof(text), "%.*f", digits, value);
  return text;
}

std::string vectorText(const Eigen::VectorXd& v) {
  std::string text = "(";
  for (Eigen::Index i = 0; i < v.size(); ++i) text += (i ? ", " : "") + fixed(v[i]);
  return text + ")";
}

struct Sequence {
  std::size_t base = 0;
  bool has_base = false;
  std::vector<std::vector<std::size_t>> refined;  ///< per refinement, its rows in run order
};

}  // namespace

std::string writeConvergenceReport(const std::filesystem::path& csv_file, const RunsTable& table,
                                   const StudyRecord& record) {
  if (record.refinements.empty() || record.convergence_metrics.empty()) return "";
  std::vector<std::vector<std::size_t>> refined_columns;
  std::vector<bool> is_refined(table.header.size(), false);
  for (const RecordedRefinement& r : record.refinements) {
    std::vector<std::size_t> columns;
    for (const std::string& key : r.keys) {
      const auto c = table.column(key);
      if (!c) return "";  // not this study's table
      columns.push_back(*c);
      is_refined[*c] = true;
    }
    refined_columns.push_back(columns);
  }
  std::vector<std::size_t> vector_columns;
  for (const std::string& m : record.convergence_metrics) {
    const auto c = table.column(m);
    if (!c) return "";
    vector_columns.push_back(*c);
  }
  // Contexts: the scenario, sample, replicate and every factor that is not refined.
  std::vector<std::string> context_order;
  std::map<std::string, Sequence> sequences;
  for (std::size_t row = 0; row < table.rows.size(); ++row) {
    const std::vector<std::string>& values = table.rows[row];
    std::string context = "scenario " + values[1];
    if (values[2] != "0" || values[3] != "0") context += ", sample " + values[2] + ", replicate " + values[3];
    for (std::size_t c : table.factor_columns)
      if (!is_refined[c]) context += ", " + table.header[c] + " = " + values[c];
    auto [it, inserted] = sequences.try_emplace(context);
    if (inserted) {
      context_order.push_back(context);
      it->second.refined.resize(record.refinements.size());
    }
    std::optional<std::size_t> moved;
    int moved_count = 0;
    for (std::size_t r = 0; r < record.refinements.size(); ++r) {
      for (std::size_t k = 0; k < refined_columns[r].size(); ++k) {
        if (values[refined_columns[r][k]] != record.refinements[r].first_level[k]) {
          moved = r;
          ++moved_count;
          break;
        }
      }
    }
    if (moved_count == 0) {
      it->second.base = row;
      it->second.has_base = true;
    } else if (moved_count == 1) {
      it->second.refined[*moved].push_back(row);
    }
  }

  CheckedFile csv(csv_file);
  csv << "context,factor,group,ratio,levels,changes,orders,verdict,error_estimate,signed_error\n";
  std::string text = "convergence of (";
  for (std::size_t m = 0; m < record.convergence_metrics.size(); ++m)
    text += (m ? ", " : "") + record.convergence_metrics[m];
  text += ") over the refined factors, each alone from its first level:\n";
  for (const std::string& context : context_order) {
    const Sequence& sequence = sequences.at(context);
    text += "\n" + context + "\n";
    std::map<std::string, std::pair<Eigen::VectorXd, double>> group_sums;  // signed sum, sum of lengths
    std::vector<std::string> group_order;
    for (std::size_t r = 0; r < record.refinements.size(); ++r) {
      const RecordedRefinement& refinement = record.refinements[r];
      std::string name;
      for (std::size_t k = 0; k < refinement.keys.size(); ++k) name += (k ? " + " : "") + refinement.keys[k];
      char ratio[32];
      std::snprintf(ratio, sizeof(ratio), "%g", refinement.ratio);
      text += "  " + name + " (ratio " + ratio + ", " + refinement.group + ")\n";
      std::vector<std::size_t> rows;
      if (sequence.has_base) rows.push_back(sequence.base);
      rows.insert(rows.end(), sequence.refined[r].begin(), sequence.refined[r].end());
      std::vector<Eigen::VectorXd> levels;
      std::string levels_text, failed;
      for (std::size_t i = 0; i < rows.size(); ++i) {
        const std::vector<std::string>& values = table.rows[rows[i]];
        std::string level;
        for (std::size_t c : refined_columns[r]) level += (level.empty() ? "" : " x ") + values[c];
        levels_text += (i ? "; " : "") + level;
        Eigen::VectorXd v(static_cast<Eigen::Index>(vector_columns.size()));
        for (std::size_t m = 0; m < vector_columns.size(); ++m) {
          const auto number = cellNumber(values[vector_columns[m]]);
          if (!number) {
            failed += (failed.empty() ? "" : "; ") + std::string("level ") + std::to_string(i) + " (" +
                      level + "): " + values[table.state_column];
            break;
          }
          v[static_cast<Eigen::Index>(m)] = *number;
        }
        levels.push_back(v);
        if (failed.empty())
          text += "    level " + std::to_string(i) + ": " + level + ": " + vectorText(v) + "\n";
      }
      if (!sequence.has_base || rows.size() < 2 || !failed.empty()) {
        const std::string why = !failed.empty() ? "no value at " + failed : "too few levels ran";
        text += "    " + why + "\n";
        csv << csvField(context) << ',' << csvField(name) << ',' << csvField(refinement.group) << ','
            << refinement.ratio << ',' << csvField(levels_text) << ",,," << csvField(why) << ",,\n";
        continue;
      }
      const ConvergenceEstimate e = estimateConvergence(levels, refinement.ratio);
      std::string changes, orders;
      for (std::size_t i = 0; i < e.changes.size(); ++i) {
        changes += (i ? "; " : "") + fixed(e.changes[i]);
        text += "    change level " + std::to_string(i) + " -> " + std::to_string(i + 1) + ": " +
                fixed(e.changes[i]) + "\n";
      }
      for (std::size_t i = 0; i < e.orders.size(); ++i) {
        orders += (i ? "; " : "") + (e.orders[i] ? fixed(*e.orders[i], 2) : std::string("-"));
        text += "    order from levels " + std::to_string(i) + "-" + std::to_string(i + 2) + ": " +
                (e.orders[i] ? "p = " + fixed(*e.orders[i], 2) : std::string("changes at the tolerance")) +
                "\n";
      }
      std::string verdict;
      if (e.oscillating) {
        verdict = "oscillating, no order: the refined levels stay within " + fixed(e.error_bound) +
                  " of the default";
      } else if (e.asymptotic) {
        verdict = "Richardson error of the default: " + fixed(e.error_bound);
      } else if (levels.size() > 2) {
        verdict = "Richardson error of the default: not in the asymptotic range (change " +
                  fixed(e.changes[0]) + ")";
      } else {
        verdict = "change from the default: " + fixed(e.error_bound) + " (two levels: no order)";
      }
      text += "    " + verdict + "\n";
      std::string signed_text;
      for (Eigen::Index i = 0; i < e.signed_error.size(); ++i)
        signed_text += (i ? " " : "") + std::to_string(e.signed_error[i]);
      csv << csvField(context) << ',' << csvField(name) << ',' << csvField(refinement.group) << ','
          << refinement.ratio << ',' << csvField(levels_text) << ',' << csvField(changes) << ','
          << csvField(orders) << ',' << csvField(verdict) << ',' << e.error_bound << ','
          << csvField(signed_text) << '\n';
      auto [sum, inserted] =
          group_sums.try_emplace(refinement.group, Eigen::VectorXd::Zero(e.signed_error.size()), 0.0);
      if (inserted) group_order.push_back(refinement.group);
      sum->second.first += e.signed_error;
      sum->second.second += e.error_bound;
    }
    for (const std::string& group : group_order) {
      const auto& [sum, lengths] = group_sums.at(group);
      text += "  all " + group + " factors: the estimated errors sum to " + vectorText(sum) + ", " +
              fixed(sum.norm()) + " long; the sum of their lengths is " + fixed(lengths) + "\n";
      csv << csvField(context) << ",all," << csvField(group) << ",,,,,"
          << csvField("signed sum (sum of lengths " + fixed(lengths) + ")") << ',' << sum.norm() << ",\n";
    }
  }
  csv.close();
  return text;
}

}  // namespace stylet
