#include "apps/compare/bench_comparison_command.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <utility>

#include "apps/exit_codes.hpp"
#include "apps/io/command_input_error.hpp"
#include "apps/run/summary_file.hpp"
#include "apps/video/run_log.hpp"
#include "common/regular_input_file.hpp"
#include "common/strict_yaml.hpp"

namespace stylet {
namespace {

namespace fs = std::filesystem;

Eigen::Vector3d position(const nlohmann::json& summary, const fs::path& run) {
  const auto& p = summary.at("final_position_mm");
  if (!p.is_array() || p.size() != 3)
    throw CommandInputError((run / "summary.json").string() + ": no final_position_mm");
  return {p[0].get<double>(), p[1].get<double>(), p[2].get<double>()};
}

// The tip of the plant behind the emulator at device time time_s. emulator.csv has a row every state period
// (5 ms: 0.1 mm of insertion at 20 mm/s): the tip is carried from the last two rows at or before time_s along
// their line (the row after it may already hold the stop the host's release caused), or is the nearest row
// when there are not two.
Eigen::Vector3d trueTipAt(const fs::path& csv, double time_s) {
  std::ifstream in = openRegularInputFile(csv);
  if (!in)
    throw CommandInputError(csv.string() +
                            ": cannot be read (run the bench scenario with scripts/run_on_emulator.sh)");
  std::string line;
  std::getline(in, line);
  std::optional<std::pair<double, Eigen::Vector3d>> older, before, after;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) v.push_back(std::strtod(cell.c_str(), nullptr));
    if (v.size() != 15) continue;  // the last row of a killed emulator may be cut off
    const std::pair<double, Eigen::Vector3d> row{v[0], Eigen::Vector3d(v[12], v[13], v[14])};
    if (!row.second.allFinite()) continue;
    if (row.first > time_s) {
      after = row;
      break;
    }
    older = before;
    before = row;
  }
  Eigen::Vector3d tip = Eigen::Vector3d::Constant(NAN);
  if (older && before && time_s - before->first <= 0.1 && before->first > older->first) {
    const double w = (time_s - before->first) / (before->first - older->first);
    tip = before->second + w * (before->second - older->second);
  } else if (before && time_s - before->first <= 0.1) {
    tip = before->second;
  } else if (after && after->first - time_s <= 0.1) {
    tip = after->second;
  }
  if (!tip.allFinite())
    throw CommandInputError(csv.string() + ": no row near the bench run's last step at " +
                            std::to_string(time_s) + " s");
  return tip;
}

// The simulated run's true tip at time_s after its first step, between its logged steps by linear
// interpolation (a 50 ms step at 20 mm/s is 1 mm of a curve whose radius is tens of mm: the chord is within
// a micrometre of it).
Eigen::Vector3d simulatedTipAt(const std::vector<LoggedStep>& steps, const fs::path& run, double time_s) {
  if (steps.empty()) throw CommandInputError((run / "log.csv").string() + ": no steps");
  const double t = steps.front().time_s + time_s;
  if (t <= steps.front().time_s) return steps.front().tip_mm;
  for (std::size_t i = 1; i < steps.size(); ++i) {
    if (steps[i].time_s < t) continue;
    const double span = steps[i].time_s - steps[i - 1].time_s;
    const double w = span > 0.0 ? (t - steps[i - 1].time_s) / span : 1.0;
    return (1.0 - w) * steps[i - 1].tip_mm + w * steps[i].tip_mm;
  }
  return steps.back().tip_mm;
}

// The first place two YAML trees differ ("reference.target_mm[1]: 10 vs -10"), or nothing.
std::optional<std::string> firstDifference(const YAML::Node& a, const YAML::Node& b,
                                           const std::string& path) {
  const auto text = [](const YAML::Node& n) { return n.IsDefined() ? YAML::Dump(n) : std::string("(none)"); };
  if (a.Type() != b.Type()) return path + ": " + text(a) + " vs " + text(b);
  if (a.IsMap()) {
    for (const auto& entry : a) {
      const std::string key = entry.first.as<std::string>();
      if (auto d = firstDifference(entry.second, b[key], path + "." + key)) return d;
    }
    for (const auto& entry : b)
      if (!a[entry.first.as<std::string>()].IsDefined())
        return path + "." + entry.first.as<std::string>() + ": (none) vs " + text(entry.second);
    return std::nullopt;
  }
  if (a.IsSequence()) {
    if (a.size() != b.size()) return path + ": " + text(a) + " vs " + text(b);
    for (std::size_t i = 0; i < a.size(); ++i)
      if (auto d = firstDifference(a[i], b[i], path + "[" + std::to_string(i) + "]")) return d;
    return std::nullopt;
  }
  if (a.IsScalar() && a.Scalar() != b.Scalar()) return path + ": " + a.Scalar() + " vs " + b.Scalar();
  return std::nullopt;
}

// A comparison of two runs means something only when both ran to their end and did the same thing: the
// same reference for the same time. Anything else is refused, naming the run and why.
void checkComparable(const fs::path& bench, const nlohmann::json& b, const fs::path& sim,
                     const nlohmann::json& s) {
  for (const auto& [run, summary] : {std::pair{bench, &b}, std::pair{sim, &s}}) {
    const std::string state = summary->value("state", std::string("(none)"));
    if (state == "running")
      throw CommandInputError(run.string() +
                              ": summary.json says running: the run was killed or is still going");
    if (state != "finished")
      throw CommandInputError(run.string() + ": the run " + state + " (" +
                              summary->value("stop_reason", std::string()) +
                              "); only runs that finished can be compared");
  }
  const double bench_s = b.at("steps_planned").get<double>() * b.at("sample_time_s").get<double>();
  const double sim_s = s.at("steps_planned").get<double>() * s.at("sample_time_s").get<double>();
  if (std::abs(bench_s - sim_s) > 1e-9 * std::max(1.0, sim_s))
    throw CommandInputError(bench.string() + " ran " + std::to_string(bench_s) + " s, " + sim.string() + " " +
                            std::to_string(sim_s) + " s: not the same experiment");
  const YAML::Node bench_scenario = loadStrictYamlFile((bench / "scenario.resolved.yaml").string());
  const YAML::Node sim_scenario = loadStrictYamlFile((sim / "scenario.resolved.yaml").string());
  if (auto d = firstDifference(bench_scenario["reference"], sim_scenario["reference"], "reference"))
    throw CommandInputError(bench.string() + " and " + sim.string() + " followed different references (" +
                            *d + "): not the same experiment");
}

}  // namespace

int runBenchComparisonCommand(const BenchComparisonOptions& options) {
  if (options.run_folders.empty() || options.run_folders.size() % 2 != 0) {
    std::cerr << "error: give run folders in pairs: BENCH_RUN SIM_RUN ...\n";
    return kExitBadInput;
  }
  int code = kExitOk;
  std::printf("%-26s %-9s %14s %14s %18s %18s %18s %11s %7s\n", "bench run", "same .so", "bench err mm",
              "sim err mm", "tracked tip - sim", "tracked - sim then", "true tip - sim mm", "jitter p99",
              "misses");
  try {
    for (std::size_t i = 0; i < options.run_folders.size(); i += 2) {
      const fs::path bench = options.run_folders[i], sim = options.run_folders[i + 1];
      const nlohmann::json b = readRunSummary(bench), s = readRunSummary(sim);
      checkComparable(bench, b, sim, s);
      const std::vector<LoggedStep> steps = readRunLog(bench / "log.csv");
      if (steps.empty()) throw CommandInputError((bench / "log.csv").string() + ": no steps");
      const Eigen::Vector3d sim_tip = position(s, sim);
      const double tracked = (position(b, bench) - sim_tip).norm();
      // The tracker's tip against the simulated one when the tracker acquired it (a bench of before 0.17
      // does not say how old its tip is: then as at the last step).
      const double tip_age_s = b.value("final_tip_age_s", 0.0);
      const double run_s = b.at("steps_planned").get<double>() * b.at("sample_time_s").get<double>();
      const double tracked_then =
          (position(b, bench) - simulatedTipAt(readRunLog(sim / "log.csv"), sim, run_s - tip_age_s)).norm();
      const double truth = (trueTipAt(bench / "emulator.csv", steps.back().time_s) - sim_tip).norm();
      // A summary without the plugins' fingerprints (or of another shape) cannot show the same controller.
      const auto controllerSha = [](const nlohmann::json& summary) {
        const nlohmann::json plugins = summary.value("plugins_sha256", nlohmann::json::object());
        return plugins.is_object() ? plugins.value("controller", nlohmann::json()) : nlohmann::json();
      };
      const nlohmann::json bench_controller = controllerSha(b);
      const bool same = bench_controller.is_string() && bench_controller == controllerSha(s);
      const auto& rt = b.value("realtime", nlohmann::json::object());
      const double jitter = rt.contains("loop_jitter_ms") ? rt["loop_jitter_ms"].value("p99", NAN) : NAN;
      std::printf("%-26s %-9s %14.3f %14.3f %18.3f %18.3f %18.3f %8.3f ms %7d\n",
                  bench.filename().string().c_str(), same ? "yes" : "NO", b.value("final_error_mm", NAN),
                  s.value("final_error_mm", NAN), tracked, tracked_then, truth, jitter,
                  rt.value("deadline_misses", 0));
      if (!same || (options.max_difference_mm > 0.0 && !(truth <= options.max_difference_mm)))
        code = kExitRunStopped;
    }
  } catch (const CommandInputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const RunDataError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const StrictYamlError& e) {  // a resolved scenario that cannot be read
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const YAML::Exception& e) {
    std::cerr << "error: a scenario.resolved.yaml of another shape: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const nlohmann::json::exception& e) {
    std::cerr << "error: a summary.json without the expected fields: " << e.what() << "\n";
    return kExitBadInput;
  }
  return code;
}

}  // namespace stylet
