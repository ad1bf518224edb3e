#include "apps/study/study_check.hpp"

#include <algorithm>
#include <iostream>
#include <map>
#include <optional>

#include "apps/command/plant_guard.hpp"
#include "apps/run/scenario_runner.hpp"
#include "apps/scenario/scenario.hpp"

namespace stylet {
namespace {

// The values a factor can take that stand for all of them (see the file comment).
std::vector<std::string> probeValues(const StudyPlan& plan, std::size_t f) {
  const StudyFactor& factor = plan.study().factors[f];
  if (!factor.random()) return factor.values;
  const FactorDistribution& d = *factor.distribution;
  if (d.kind == DistributionKind::choice) return d.choices;
  double low = 1.0, high = 0.0;
  for (std::uint64_t k = 0; k < plan.study().samples; ++k) {
    const double u = plan.uniformFor(f, k);
    low = std::min(low, u);
    high = std::max(high, u);
  }
  std::vector<std::string> values = {d.valueText(low)};
  if (high > low) values.push_back(d.valueText(high));
  return values;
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
      if (f.key == key) return file + ":" + std::to_string(f.line) + ": factor " + key;
    for (const auto& k : study.seed_keys)
      if (k == key) return file + ": replicates.seed_keys " + key;
    for (const auto& o : study.overrides)
      if (o.rfind(key + "=", 0) == 0) return file + ": set " + key;
  }
  if (probed)
    return file + ":" + std::to_string(study.factors[*probed].line) + ": factor " +
           study.factors[*probed].key;
  return file;
}

}  // namespace

std::vector<std::string> checkStudyScenarios(const StudyPlan& plan) {
  const StudyDefinition& study = plan.study();
  const std::string file = study.file.string();
  std::vector<std::string> problems;
  const PlannedRun first = plan.run(0);
  // Overrides of run 0 with factor f set to `value`: the study's, each factor's first value, the seeds.
  const auto overridesWith = [&](std::size_t f, const std::string& value) {
    std::vector<std::string> overrides = first.overrides;
    overrides[study.overrides.size() + f] = study.factors[f].key + "=" + value;
    return overrides;
  };
  for (const auto& scenario : study.scenarios) {
    try {
      const Scenario s = loadScenario(scenario.string(), first.overrides);
      if (s.mode == "calibration") {
        problems.push_back(file + ": " + scenario.string() +
                           ": mode is calibration; a study runs closed or open loops");
        continue;
      }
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
    for (std::size_t f = 0; f < study.factors.size(); ++f) {
      for (const std::string& value : probeValues(plan, f)) {
        try {
          loadScenario(scenario.string(), overridesWith(f, value));
        } catch (const ScenarioError& e) {
          problems.push_back(placeOf(study, e.what(), f) + " (with " + study.factors[f].key + " = " + value +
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
