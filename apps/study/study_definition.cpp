#include "apps/study/study_definition.hpp"

#include <yaml-cpp/yaml.h>

#include <limits>
#include <map>

#include "apps/study/tip_path_metrics.hpp"
#include "common/strict_yaml.hpp"
#include "common/yaml_file_reader.hpp"

namespace stylet {
namespace {

// Products saturate: a study of 10^9 combinations must be refused, not wrap around to a small count.
std::uint64_t times(std::uint64_t a, std::uint64_t b) {
  if (a != 0 && b > std::numeric_limits<std::uint64_t>::max() / a)
    return std::numeric_limits<std::uint64_t>::max();
  return a * b;
}

std::string flowText(const YAML::Node& node) {
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

const std::map<std::string, DistributionKind>& distributionNames() {
  static const std::map<std::string, DistributionKind> names = {
      {"uniform", DistributionKind::uniform},
      {"normal", DistributionKind::normal},
      {"truncated_normal", DistributionKind::truncated_normal},
      {"log_uniform", DistributionKind::log_uniform},
      {"choice", DistributionKind::choice}};
  return names;
}

class StudyReader : public YamlFileReader<StudyFileError> {
 public:
  using YamlFileReader::YamlFileReader;

  StudyDefinition read(const std::filesystem::path& file) const {
    const YAML::Node& top = root();
    if (!top.IsMap()) fail(top, "(top level)", "expected a mapping with format, scenarios and factors");
    onlyKnownKeys(top, "",
                  {"format", "name", "scenarios", "set", "factors", "sampling", "seed", "replicates",
                   "metrics", "success", "run_timeout_s"});
    if (!top["format"] || !top["format"].IsScalar() || top["format"].Scalar() != "stylet-study/1")
      fail(top["format"], "format", "expected 'format: stylet-study/1'");
    StudyDefinition study;
    study.file = file;
    study.name = top["name"] ? text(top, "", "name") : file.stem().string();
    readScenarios(top, file, study);
    if (const YAML::Node set = top["set"]) {
      if (!set.IsMap()) fail(set, "set", "expected a mapping of scenario keys to values");
      for (const auto& entry : set)
        study.overrides.push_back(keyText(entry.first, "set") + "=" + flowText(entry.second));
    }
    if (top["seed"]) study.seed = static_cast<std::uint64_t>(integer(top, "", "seed", 0, 1LL << 53));
    readFactors(top, study);
    // A study's thousands of runs are read from their tables, not looked at one by one: no plots unless
    // asked.
    bool plots_chosen = top["set"] && top["set"]["outputs.plots"];
    for (const auto& f : study.factors) plots_chosen = plots_chosen || f.key == "outputs.plots";
    if (!plots_chosen) study.overrides.insert(study.overrides.begin(), "outputs.plots=false");
    readSampling(top, study);
    readReplicates(top, study);
    readMetrics(top, study);
    readSuccess(top, study);
    if (top["run_timeout_s"]) {
      study.run_timeout_s = number(top, "", "run_timeout_s");
      if (!(study.run_timeout_s > 0.0 && study.run_timeout_s <= 7 * 24 * 3600.0))
        fail(top["run_timeout_s"], "run_timeout_s", "expected seconds in (0, 604800]");
    }
    if (study.runCount() > kMaxStudyRuns) {
      fail(top["factors"] ? top["factors"] : top, "factors",
           "the study plans " + countText(study.runCount()) +
               " runs (scenarios x grid combinations x samples x "
               "replicates), more than " +
               std::to_string(kMaxStudyRuns));
    }
    return study;
  }

 private:
  static std::string countText(std::uint64_t count) {
    return count == std::numeric_limits<std::uint64_t>::max() ? std::string("more than 2^64")
                                                              : std::to_string(count);
  }

  std::string keyText(const YAML::Node& key, const std::string& where) const {
    if (!key.IsScalar() || key.Scalar().empty())
      fail(key, where, "expected a scenario key path such as sensor.noise_mm");
    return key.Scalar();
  }

  void readScenarios(const YAML::Node& top, const std::filesystem::path& file, StudyDefinition& study) const {
    const YAML::Node list = top["scenarios"];
    if (!list || !(list.IsSequence() || list.IsScalar()) || (list.IsSequence() && list.size() == 0))
      fail(list, "scenarios",
           "expected a scenario file or a list of them (paths relative to the study file)");
    const std::filesystem::path base = std::filesystem::absolute(file).parent_path();
    const auto add = [&](const YAML::Node& entry, const std::string& where) {
      if (!entry.IsScalar() || entry.Scalar().empty()) fail(entry, where, "expected a scenario file path");
      const std::filesystem::path path = (base / entry.Scalar()).lexically_normal();
      std::error_code ec;
      if (!std::filesystem::is_regular_file(path, ec))
        fail(entry, where, "no such scenario file: " + path.string());
      study.scenarios.push_back(path);
    };
    if (list.IsScalar()) {
      add(list, "scenarios");
    } else {
      for (std::size_t i = 0; i < list.size(); ++i) add(list[i], "scenarios[" + std::to_string(i) + "]");
    }
  }

  void readFactors(const YAML::Node& top, StudyDefinition& study) const {
    const YAML::Node list = top["factors"];
    if (!list) return;
    if (!list.IsSequence()) fail(list, "factors", "expected a list of factors, each with a key");
    std::map<std::string, int> first_line;
    for (const auto& entry : study.overrides) first_line.emplace(entry.substr(0, entry.find('=')), -1);
    for (std::size_t i = 0; i < list.size(); ++i) {
      const YAML::Node f = list[i];
      const std::string where = "factors[" + std::to_string(i) + "]";
      if (!f.IsMap()) fail(f, where, "expected a mapping with key and values, or key and distribution");
      onlyKnownKeys(
          f, where + ".",
          {"key", "values", "distribution", "low", "high", "mean", "standard_deviation", "choices"});
      StudyFactor factor;
      factor.key = text(f, where + ".", "key");
      factor.line = f.Mark().line + 1;
      const auto [seen, inserted] = first_line.emplace(factor.key, factor.line);
      if (!inserted) {
        fail(f["key"], where + ".key",
             factor.key + " is already " +
                 (seen->second < 0 ? std::string("given under set")
                                   : "varied on line " + std::to_string(seen->second)));
      }
      if (f["values"] && f["distribution"])
        fail(f["distribution"], where, "give either values or a distribution, not both");
      if (const YAML::Node values = f["values"]) {
        if (!values.IsSequence() || values.size() == 0)
          fail(values, where + ".values", "expected a non-empty list of values");
        for (const auto& v : values) factor.values.push_back(flowText(v));
        for (const char* other : {"low", "high", "mean", "standard_deviation", "choices"})
          if (f[other])
            fail(f[other], where + "." + other, "belongs to a distribution; this factor lists values");
      } else if (f["distribution"]) {
        factor.distribution = distribution(f, where);
      } else {
        fail(f, where, "expected values (a grid) or a distribution");
      }
      study.factors.push_back(std::move(factor));
    }
  }

  FactorDistribution distribution(const YAML::Node& f, const std::string& where) const {
    const std::string name = text(f, where + ".", "distribution");
    const auto kind = distributionNames().find(name);
    if (kind == distributionNames().end())
      fail(f["distribution"], where + ".distribution",
           "unknown distribution '" + name +
               "'; expected uniform, normal, truncated_normal, log_uniform or choice");
    FactorDistribution d;
    d.kind = kind->second;
    std::set<std::string> parameters;
    switch (d.kind) {
      case DistributionKind::uniform:
      case DistributionKind::log_uniform:
        parameters = {"low", "high"};
        break;
      case DistributionKind::normal:
        parameters = {"mean", "standard_deviation"};
        break;
      case DistributionKind::truncated_normal:
        parameters = {"mean", "standard_deviation", "low", "high"};
        break;
      case DistributionKind::choice:
        parameters = {"choices"};
        break;
    }
    for (const char* p : {"low", "high", "mean", "standard_deviation", "choices"}) {
      if (parameters.count(p) && !f[p])
        fail(f, where + "." + p, "missing; a " + name + " distribution needs it");
      if (!parameters.count(p) && f[p])
        fail(f[p], where + "." + p, "not a parameter of a " + name + " distribution");
    }
    if (f["low"]) d.low = number(f, where + ".", "low");
    if (f["high"]) d.high = number(f, where + ".", "high");
    if (f["mean"]) d.mean = number(f, where + ".", "mean");
    if (f["standard_deviation"]) d.standard_deviation = number(f, where + ".", "standard_deviation");
    if (const YAML::Node choices = f["choices"]) {
      if (!choices.IsSequence()) fail(choices, where + ".choices", "expected a list of values");
      for (const auto& c : choices) d.choices.push_back(flowText(c));
    }
    if (const std::string problem = d.problem(); !problem.empty())
      fail(f["distribution"], where, "a " + name + " distribution " + problem);
    return d;
  }

  void readSampling(const YAML::Node& top, StudyDefinition& study) const {
    bool any_random = false;
    for (const auto& f : study.factors) any_random = any_random || f.random();
    const YAML::Node s = top["sampling"];
    if (!s) {
      if (any_random)
        fail(top["factors"], "sampling", "missing; random factors need sampling: {method, samples}");
      return;
    }
    if (!any_random) fail(s, "sampling", "the study has no random factor to sample");
    if (!s.IsMap()) fail(s, "sampling", "expected a mapping with method and samples");
    onlyKnownKeys(s, "sampling.", {"method", "samples"});
    const std::string method = s["method"] ? text(s, "sampling.", "method") : "monte_carlo";
    if (method == "monte_carlo") {
      study.sampling = SamplingMethod::monte_carlo;
    } else if (method == "latin_hypercube") {
      study.sampling = SamplingMethod::latin_hypercube;
    } else {
      fail(s["method"], "sampling.method",
           "unknown method '" + method + "'; expected monte_carlo or latin_hypercube");
    }
    study.samples = static_cast<std::uint64_t>(
        integer(s, "sampling.", "samples", 1, static_cast<long long>(kMaxStudyRuns)));
  }

  void readReplicates(const YAML::Node& top, StudyDefinition& study) const {
    const YAML::Node r = top["replicates"];
    if (!r) return;
    if (!r.IsMap()) fail(r, "replicates", "expected a mapping with count and seed_keys");
    onlyKnownKeys(r, "replicates.", {"count", "seed_keys"});
    study.replicates = static_cast<std::uint64_t>(
        integer(r, "replicates.", "count", 1, static_cast<long long>(kMaxStudyRuns)));
    const YAML::Node keys = r["seed_keys"];
    if (!keys || !keys.IsSequence() || keys.size() == 0)
      fail(keys ? keys : r, "replicates.seed_keys",
           "expected a list of the scenario keys that take each replicate's seed (e.g. [sensor.seed])");
    for (std::size_t i = 0; i < keys.size(); ++i) {
      const std::string key = keyText(keys[i], "replicates.seed_keys[" + std::to_string(i) + "]");
      for (const auto& f : study.factors)
        if (f.key == key) fail(keys[i], "replicates.seed_keys", key + " is also a factor");
      study.seed_keys.push_back(key);
    }
  }

  // A tip_path.NAME metric must be one the study host computes.
  void checkTipPathMetric(const YAML::Node& node, const std::string& where, const std::string& path) const {
    if (!isTipPathMetric(path)) return;
    const std::string name = path.substr(std::string(kTipPathMetricPrefix).size());
    std::string known;
    for (const std::string& n : tipPathMetricNames()) {
      if (n == name) return;
      known += (known.empty() ? "" : ", ") + std::string(kTipPathMetricPrefix) + n;
    }
    fail(node, where, "no tip path metric " + path + " (there are " + known + ")");
  }

  void readMetrics(const YAML::Node& top, StudyDefinition& study) const {
    const YAML::Node m = top["metrics"];
    if (!m) {
      // Timings (solve_time_us, wall_time_s) vary from run to run; the defaults are the ones that do not.
      study.metrics = {"final_error_mm", "rms_error_mm", "max_error_mm", "max_tension_N", "steps"};
      return;
    }
    if (!m.IsSequence() || m.size() == 0)
      fail(m, "metrics", "expected a list of summary.json paths (e.g. final_error_mm)");
    for (std::size_t i = 0; i < m.size(); ++i) {
      const std::string path = keyText(m[i], "metrics[" + std::to_string(i) + "]");
      checkTipPathMetric(m[i], "metrics[" + std::to_string(i) + "]", path);
      for (const auto& known : study.metrics)
        if (known == path) fail(m[i], "metrics[" + std::to_string(i) + "]", path + " is listed twice");
      study.metrics.push_back(path);
    }
  }

  void readSuccess(const YAML::Node& top, StudyDefinition& study) const {
    const YAML::Node s = top["success"];
    if (!s) return;
    if (!s.IsMap())
      fail(s, "success", "expected a mapping of summary.json paths to {at_most, at_least, equals}");
    for (const auto& entry : s) {
      SuccessCriterion c;
      c.metric = keyText(entry.first, "success");
      const std::string where = "success." + c.metric;
      checkTipPathMetric(entry.first, where, c.metric);
      const YAML::Node condition = entry.second;
      if (!condition.IsMap() || condition.size() == 0)
        fail(condition, where, "expected {at_most: x}, {at_least: x} or {equals: text}");
      onlyKnownKeys(condition, where + ".", {"at_most", "at_least", "equals"});
      if (condition["at_most"]) c.at_most = number(condition, where + ".", "at_most");
      if (condition["at_least"]) c.at_least = number(condition, where + ".", "at_least");
      if (condition["equals"]) c.equals = text(condition, where + ".", "equals");
      if (c.equals && (c.at_most || c.at_least))
        fail(condition, where, "equals compares a text; it cannot have bounds too");
      if (c.at_most && c.at_least && *c.at_least > *c.at_most)
        fail(condition, where, "at_least is above at_most: no run could succeed");
      study.success.push_back(std::move(c));
    }
  }
};

}  // namespace

std::uint64_t StudyDefinition::gridCombinations() const {
  std::uint64_t count = 1;
  for (const auto& f : factors)
    if (!f.random()) count = times(count, f.values.size());
  return count;
}

std::uint64_t StudyDefinition::runCount() const {
  return times(times(times(scenarios.size(), gridCombinations()), samples), replicates);
}

StudyDefinition readStudyFile(const std::filesystem::path& file) {
  YAML::Node root;
  try {
    root = loadStrictYamlFile(file.string());
  } catch (const StrictYamlError& e) {
    throw StudyFileError(std::string("study file ") + e.what());
  }
  return StudyReader(file.string(), root).read(file);
}

}  // namespace stylet
