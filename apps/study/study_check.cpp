#include "apps/study/study_check.hpp"

#include <algorithm>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "apps/command/plant_guard.hpp"
#include "apps/run/scenario_runner.hpp"
#include "apps/scenario/scenario.hpp"

namespace stylet {
namespace {

// The levels a factor can take that stand for all of them (see the file comment), each a value per key.
std::vector<std::vector<std::string>> probeLevels(const StudyPlan& plan, std::size_t f) {
  const StudyFactor& factor = plan.study().factors[f];
  if (factor.from) return {};      // its files are written by the used study's runs: checked as they start
  if (factor.variable) return {};  // no key of its own: the derived keys are checked in every run
  if (!factor.random()) return factor.levels;
  const FactorDistribution& d = *factor.distribution;
  std::vector<std::vector<std::string>> levels;
  if (d.kind == DistributionKind::choice) {
    for (const std::string& choice : d.choices) levels.push_back({choice});
    return levels;
  }
  double low = 1.0, high = 0.0;
  for (std::uint64_t k = 0; k < plan.study().samples; ++k) {
    const double u = plan.uniformFor(f, k);
    low = std::min(low, u);
    high = std::max(high, u);
  }
  levels.push_back({d.valueText(low)});
  if (high > low) levels.push_back({d.valueText(high)});
  return levels;
}

std::string levelText(const StudyFactor& factor, const std::vector<std::string>& level) {
  std::string text;
  for (std::size_t k = 0; k < factor.keys.size(); ++k)
    text += (k ? ", " : "") + factor.keys[k] + " = " + level[k];
  return text;
}

std::string firstLine(const std::string& text) { return text.substr(0, text.find('\n')); }

// Where the study gives the key a scenario error names ("--set KEY: ..."): a factor's line, "set" or
// "replicates.seed_keys"; or the probed factor when the error names none of them.
std::string placeOf(const StudyDefinition& study, const std::string& error,
                    std::optional<std::size_t> probed) {
  const std::string file = study.file.string();
  const std::size_t at = error.find("--set ");
  if (at != std::string::npos) {
    const std::size_t end = error.find(':', at);
    const std::string key = error.substr(at + 6, end == std::string::npos ? std::string::npos : end - at - 6);
    for (const auto& f : study.factors)
      if (std::count(f.keys.begin(), f.keys.end(), key))
        return file + ":" + std::to_string(f.line) + ": factor " + key;
    for (const auto& k : study.seed_keys)
      if (k == key) return file + ": replicates.seed_keys " + key;
    for (const auto& o : study.overrides)
      if (o.rfind(key + "=", 0) == 0) return file + ": set " + key;
    for (const auto& d : study.derived)
      if (d.key == key) return file + ":" + std::to_string(d.line) + ": derived " + key;
  }
  if (probed)
    return file + ":" + std::to_string(study.factors[*probed].line) + ": factor " +
           study.factors[*probed].keys[0];
  return file;
}

// Run `index`, its used files' overrides emptied: those files do not exist before the used study runs, so
// the scenario's own value stands for them.
PlannedRun runWithoutUsedFiles(const StudyPlan& plan, std::uint64_t index = 0) {
  PlannedRun run = plan.run(index);
  for (std::size_t at : run.study_folder_paths) run.overrides[at].clear();
  return run;
}

// The numbers of a derived override "key=[a, b]" or "key=a".
std::vector<double> derivedNumbers(const std::string& override_text) {
  std::vector<double> numbers;
  std::string text = override_text.substr(override_text.find('=') + 1);
  for (char& c : text)
    if (c == '[' || c == ']' || c == ',') c = ' ';
  std::istringstream in(text);
  for (double value; in >> value;) numbers.push_back(value);
  return numbers;
}

// The runs whose derived values are the smallest or the largest of a component of a derived key: key ranges
// are intervals, so these stand for every run. Throws StudyFileError for a value that is not a number.
std::set<std::uint64_t> derivedExtremeRuns(const StudyPlan& plan) {
  const StudyDefinition& study = plan.study();
  std::set<std::uint64_t> runs;
  if (study.derived.empty()) return runs;
  std::map<std::pair<std::size_t, std::size_t>, std::pair<double, std::uint64_t>> low, high;
  for (std::uint64_t i = 0; i < plan.size(); ++i) {
    const PlannedRun r = plan.run(i);
    const std::size_t first = r.overrides.size() - study.seed_keys.size() - study.derived.size();
    for (std::size_t d = 0; d < study.derived.size(); ++d) {
      const std::vector<double> values = derivedNumbers(r.overrides[first + d]);
      for (std::size_t c = 0; c < values.size(); ++c) {
        const auto at = std::make_pair(d, c);
        if (!low.count(at) || values[c] < low[at].first) low[at] = {values[c], i};
        if (!high.count(at) || values[c] > high[at].first) high[at] = {values[c], i};
      }
    }
  }
  for (const auto& [at, extreme] : low) runs.insert(extreme.second);
  for (const auto& [at, extreme] : high) runs.insert(extreme.second);
  return runs;
}

std::vector<std::string> withoutCleared(std::vector<std::string> overrides) {
  overrides.erase(std::remove(overrides.begin(), overrides.end(), std::string()), overrides.end());
  return overrides;
}

}  // namespace

std::string studyScenarioCommand(const StudyPlan& plan, std::size_t scenario) {
  const Scenario s = loadScenario(plan.study().scenarios.at(scenario).string(),
                                  withoutCleared(runWithoutUsedFiles(plan).overrides));
  return s.mode == "calibration" ? "calibrate" : "run";
}

std::vector<std::string> checkStudyScenarios(const StudyPlan& plan) {
  const StudyDefinition& study = plan.study();
  const std::string file = study.file.string();
  std::vector<std::string> problems;
  for (std::size_t u = 0; u < study.uses.size(); ++u) {
    for (const std::string& problem : checkStudyScenarios(plan.used(u)))
      problems.push_back(file + ": uses." + study.uses[u].name + ": " + problem);
  }
  // Every run's derived keys must be numbers (each run's values are computed, cheaply, without running it).
  std::set<std::uint64_t> derived_extremes;
  try {
    derived_extremes = derivedExtremeRuns(plan);
  } catch (const StudyFileError& e) {
    problems.push_back(e.what());
    return problems;
  }
  const PlannedRun first = runWithoutUsedFiles(plan);
  std::vector<std::size_t> first_override;  // of each factor's first key among run 0's overrides
  for (std::size_t f = 0, at = study.overrides.size(); f < study.factors.size(); ++f) {
    first_override.push_back(at);
    if (!study.factors[f].variable) at += study.factors[f].keys.size();
  }
  // Overrides of run 0 with factor f at `level`: the study's, each factor's first value, the seeds.
  const auto overridesWith = [&](std::size_t f, const std::vector<std::string>& level) {
    std::vector<std::string> overrides = first.overrides;
    for (std::size_t k = 0; k < level.size(); ++k)
      overrides[first_override[f] + k] = study.factors[f].keys[k] + "=" + level[k];
    return withoutCleared(overrides);
  };
  for (const auto& scenario : study.scenarios) {
    try {
      const Scenario s = loadScenario(scenario.string(), withoutCleared(first.overrides));
      const LoadedPlant plant = loadScenarioPlant(s);
      if (auto refusal = hardwareRefusal(*plant.plant, "study", false)) {
        problems.push_back(file + ": " + scenario.string() + ": " + *refusal);
        continue;
      }
    } catch (const ScenarioError& e) {
      problems.push_back(placeOf(study, e.what(), std::nullopt) +
                         " (the first run's values): " + firstLine(e.what()));
      continue;
    } catch (const std::exception& e) {
      problems.push_back(file + ": " + scenario.string() + ": " + e.what());
      continue;
    }
    for (std::uint64_t run : derived_extremes) {
      try {
        loadScenario(scenario.string(), withoutCleared(runWithoutUsedFiles(plan, run).overrides));
      } catch (const ScenarioError& e) {
        problems.push_back(placeOf(study, e.what(), std::nullopt) + " (run " + std::to_string(run) +
                           "'s values): " + firstLine(e.what()));
        break;
      }
    }
    for (std::size_t f = 0; f < study.factors.size(); ++f) {
      for (const std::vector<std::string>& level : probeLevels(plan, f)) {
        try {
          loadScenario(scenario.string(), overridesWith(f, level));
        } catch (const ScenarioError& e) {
          problems.push_back(placeOf(study, e.what(), f) + " (with " + levelText(study.factors[f], level) +
                             "): " + firstLine(e.what()));
          break;  // one value of a factor says enough
        }
      }
    }
  }
  return problems;
}

std::optional<StudyPlan> checkedStudyPlan(const std::string& study_file) {
  try {
    StudyPlan plan(readStudyFile(study_file));
    const std::vector<std::string> problems = checkStudyScenarios(plan);
    if (problems.empty()) return plan;
    for (const auto& p : problems) std::cerr << "error: " << p << "\n";
  } catch (const StudyFileError& e) {
    std::cerr << "error: " << e.what() << "\n";
  }
  return std::nullopt;
}

}  // namespace stylet
