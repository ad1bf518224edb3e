#include "apps/study/study_definition.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>

#include "apps/io/run_folder.hpp"
#include "apps/study/study_folder.hpp"
#include "apps/study/tip_path_metrics.hpp"
#include "common/strict_yaml.hpp"
#include "common/yaml_file_reader.hpp"

namespace stylet {
namespace {

// Every walk over a study (its fingerprint, its plan, its submission) visits each use as often as the uses
// reach it: a diamond of uses read twenty deep would be a million studies. The expanded count is bounded, and
// each file is read once.
constexpr std::uint64_t kMaxExpandedUses = 64;

// The study files of one readStudyFile call: those whose uses are being read (a circle of uses is refused),
// and those already read, with the count of studies each expands to (itself and its uses, each time reached).
struct UsesReading {
  std::vector<std::filesystem::path> stack;
  std::map<std::filesystem::path, std::pair<std::shared_ptr<const StudyDefinition>, std::uint64_t>> read;
};

// Reads `file` into `reading.read` (once), and returns it with its expanded count.
const std::pair<std::shared_ptr<const StudyDefinition>, std::uint64_t>& readStudyFileUsing(
    const std::filesystem::path& file, UsesReading& reading);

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

  StudyDefinition read(const std::filesystem::path& file, UsesReading& reading) const {
    const YAML::Node& top = root();
    if (!top.IsMap()) fail(top, "(top level)", "expected a mapping with format, scenarios and factors");
    onlyKnownKeys(
        top, "",
        {"format", "name", "scenarios", "set", "factors", "sampling", "seed", "replicates", "metrics",
         "success", "run_timeout_s", "uses", "convergence", "variables", "derived", "paired"});
    if (!top["format"] || !top["format"].IsScalar() || top["format"].Scalar() != "stylet-study/1")
      fail(top["format"], "format", "expected 'format: stylet-study/1'");
    StudyDefinition study;
    study.file = file;
    study.name = top["name"] ? text(top, "", "name") : file.stem().string();
    // The name names the study's folder below results/ and its Slurm jobs: a name, never a path or a line.
    if (const std::string problem = runNameProblem(study.name); !problem.empty())
      fail(top["name"] ? top["name"] : top, "name",
           "expected a name (no '/', no control characters, printable UTF-8, at most 100 bytes); '" +
               study.name.substr(0, 100) + "' " + problem);
    readScenarios(top, file, study);
    if (const YAML::Node set = top["set"]) {
      if (!set.IsMap()) fail(set, "set", "expected a mapping of scenario keys to values");
      for (const auto& entry : set)
        study.overrides.push_back(keyText(entry.first, "set") + "=" + flowText(entry.second));
    }
    if (top["seed"]) study.seed = static_cast<std::uint64_t>(integer(top, "", "seed", 0, 1LL << 53));
    readUses(top, file, study, reading);
    readVariables(top, file, study);
    readFactors(top, study);
    readDerived(top, study);
    readPaired(top, study);
    // A study's thousands of runs are read from their tables, not looked at one by one: no plots unless
    // asked.
    bool plots_chosen = top["set"] && top["set"]["outputs.plots"];
    for (const auto& f : study.factors)
      plots_chosen = plots_chosen || std::count(f.keys.begin(), f.keys.end(), "outputs.plots");
    if (!plots_chosen) study.overrides.insert(study.overrides.begin(), "outputs.plots=false");
    readSampling(top, study);
    readReplicates(top, study);
    readMetrics(top, study);
    readSuccess(top, study);
    readConvergence(top, study);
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
    // A key is joined to its value as key=value (and so labels the run's row): no '=' or space in it.
    const std::string& path = key.Scalar();
    if (path.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_.-") !=
            std::string::npos ||
        path.front() == '.' || path.back() == '.' || path.find("..") != std::string::npos)
      fail(key, where,
           "expected a scenario key path such as sensor.noise_mm (letters, digits, '_', '-' and '.'): '" +
               path.substr(0, 100) + "'");
    return path;
  }

  void readScenarios(const YAML::Node& top, const std::filesystem::path& file, StudyDefinition& study) const {
    const YAML::Node list = top["scenarios"];
    if (!list || !(list.IsSequence() || list.IsScalar()) || (list.IsSequence() && list.size() == 0))
      fail(list, "scenarios",
           "expected a scenario file or a list of them (paths relative to the study file)");
    const std::filesystem::path base = std::filesystem::absolute(file).parent_path();
    const auto add = [&](const YAML::Node& entry, const std::string& where) {
      if (!entry.IsScalar() || entry.Scalar().empty()) fail(entry, where, "expected a scenario file path");
      // Each run's row of runs.csv names its scenario: a line break or other control character in the
      // path would cut the row.
      if (std::any_of(entry.Scalar().begin(), entry.Scalar().end(),
                      [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7F; }))
        fail(entry, where, "a scenario file path holds a control character (a line break?)");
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

  void readUses(const YAML::Node& top, const std::filesystem::path& file, StudyDefinition& study,
                UsesReading& reading) const {
    const YAML::Node uses = top["uses"];
    if (!uses) return;
    if (!uses.IsMap() || uses.size() == 0)
      fail(uses, "uses", "expected a mapping of names to study files (relative to this file)");
    const std::filesystem::path base = std::filesystem::absolute(file).parent_path();
    std::uint64_t expanded = 0;
    for (const auto& entry : uses) {
      const std::string name = keyText(entry.first, "uses");
      if (name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos)
        fail(entry.first, "uses." + name, "expected a name of lower-case letters, digits and _");
      if (!entry.second.IsScalar() || entry.second.Scalar().empty())
        fail(entry.second, "uses." + name, "expected a study file path");
      const std::filesystem::path used = (base / entry.second.Scalar()).lexically_normal();
      std::error_code ec;
      if (!std::filesystem::is_regular_file(used, ec))
        fail(entry.second, "uses." + name, "no such study file: " + used.string());
      const std::filesystem::path canonical = std::filesystem::weakly_canonical(used, ec);
      if (std::find(reading.stack.begin(), reading.stack.end(), canonical) != reading.stack.end())
        fail(entry.second, "uses." + name, used.string() + " uses this study: the uses go round in a circle");
      const auto& [definition, count] = readStudyFileUsing(used, reading);
      expanded = std::min(expanded + count, kMaxExpandedUses + 1);
      if (expanded > kMaxExpandedUses)
        fail(entry.second, "uses." + name,
             "the uses reach more than " + std::to_string(kMaxExpandedUses) +
                 " studies, counting each as often as it is reached (a study used by several others counts "
                 "once for each)");
      study.uses.push_back({name, definition});
    }
  }

  static bool isVariableName(const std::string& name) {
    return !name.empty() && !std::isdigit(static_cast<unsigned char>(name[0])) &&
           name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") == std::string::npos;
  }

  // The keys of factor `f`: `key`, `keys` (a linked factor) or `name` (a study variable).
  std::vector<std::string> factorKeys(const YAML::Node& f, const std::string& where) const {
    if ((f["key"] ? 1 : 0) + (f["keys"] ? 1 : 0) + (f["name"] ? 1 : 0) > 1)
      fail(f, where, "give one of key, keys and name");
    if (f["name"]) {
      const std::string name = text(f, where + ".", "name");
      if (!isVariableName(name))
        fail(f["name"], where + ".name",
             "expected a variable name of lower-case letters, digits and _ (a scenario key takes key:)");
      return {name};
    }
    if (f["key"]) return {keyText(f["key"], where + ".key")};
    const YAML::Node keys = f["keys"];
    if (!keys || !keys.IsSequence() || keys.size() == 0)
      fail(keys ? keys : f, where + ".keys", "expected a key, or keys: a list of scenario keys set together");
    std::vector<std::string> list;
    for (std::size_t k = 0; k < keys.size(); ++k) {
      list.push_back(keyText(keys[k], where + ".keys[" + std::to_string(k) + "]"));
      if (std::count(list.begin(), list.end(), list.back()) > 1)
        fail(keys[k], where + ".keys", list.back() + " is listed twice");
    }
    return list;
  }

  void readLevels(const YAML::Node& values, const std::string& where, StudyFactor& factor) const {
    if (!values.IsSequence() || values.size() == 0)
      fail(values, where + ".values", "expected a non-empty list of values");
    for (std::size_t v = 0; v < values.size(); ++v) {
      if (factor.keys.size() == 1) {
        factor.levels.push_back({flowText(values[v])});
        continue;
      }
      // A linked factor: each level is a list with a value for each key.
      if (!values[v].IsSequence() || values[v].size() != factor.keys.size())
        fail(values[v], where + ".values[" + std::to_string(v) + "]",
             "expected a list of " + std::to_string(factor.keys.size()) + " values, one for each of keys");
      std::vector<std::string> level;
      for (const auto& value : values[v]) level.push_back(flowText(value));
      factor.levels.push_back(std::move(level));
    }
  }

  FactorRefinement refinement(const YAML::Node& r, const std::string& where,
                              const StudyFactor& factor) const {
    if (!r.IsMap()) fail(r, where, "expected {ratio: r, group: name}");
    onlyKnownKeys(r, where + ".", {"ratio", "group"});
    FactorRefinement refinement;
    refinement.ratio = number(r, where + ".", "ratio");
    if (!(refinement.ratio > 1.0))
      fail(r["ratio"], where + ".ratio", "expected the ratio of one level's step to the next's, > 1");
    if (r["group"]) refinement.group = text(r, where + ".", "group");
    if (factor.levels.size() < 2)
      fail(r, where, "a refinement needs at least two levels (three for an order of convergence)");
    return refinement;
  }

  UsedStudyFiles usedFiles(const YAML::Node& from, const std::string& where, const StudyDefinition& study,
                           StudyFactor& factor) const {
    if (!from.IsMap()) fail(from, where, "expected {study: NAME, file: FILE, match: [keys]}");
    onlyKnownKeys(from, where + ".", {"study", "file", "match"});
    UsedStudyFiles files;
    files.study = text(from, where + ".", "study");
    const UsedStudy* used = study.used(files.study);
    if (!used) fail(from["study"], where + ".study", "no study " + files.study + " under uses");
    files.file = text(from, where + ".", "file");
    const std::filesystem::path file(files.file);
    if (files.file.empty() || file.is_absolute() || file.lexically_normal().string().rfind("..", 0) == 0)
      fail(from["file"], where + ".file", "expected a file inside each run's folder, e.g. calibration.yaml");
    if (factor.keys.size() != 1) fail(from, where, "a factor from a used study sets one key");
    if (const YAML::Node match = from["match"]) {
      if (!match.IsSequence() || match.size() == 0)
        fail(match, where + ".match", "expected a list of keys both studies set");
      for (std::size_t k = 0; k < match.size(); ++k)
        files.match.push_back(keyText(match[k], where + ".match[" + std::to_string(k) + "]"));
    }
    // One level per run of the used study: its file, relative to this study's folder.
    const std::filesystem::path folder = std::filesystem::path("uses") / files.study;
    for (std::uint64_t i = 0; i < used->study->runCount(); ++i)
      factor.levels.push_back({(studyRunDirectory(folder, i) / file).lexically_normal().string()});
    return files;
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
      onlyKnownKeys(f, where + ".",
                    {"key", "keys", "name", "values", "distribution", "low", "high", "mean",
                     "standard_deviation", "choices", "refinement", "from"});
      StudyFactor factor;
      factor.keys = factorKeys(f, where);
      factor.variable = f["name"].IsDefined();
      factor.line = f.Mark().line + 1;
      for (const std::string& key : factor.keys) {
        const auto [seen, inserted] = first_line.emplace(key, factor.line);
        if (!inserted) {
          fail(f[f["key"] ? "key" : "keys"], where,
               key + " is already " +
                   (seen->second < 0 ? std::string("given under set")
                                     : "varied on line " + std::to_string(seen->second)));
        }
      }
      const int sources = (f["values"] ? 1 : 0) + (f["distribution"] ? 1 : 0) + (f["from"] ? 1 : 0);
      if (sources > 1) fail(f, where, "give one of values, distribution and from");
      if (const YAML::Node values = f["values"]) {
        readLevels(values, where, factor);
        for (const char* other : {"low", "high", "mean", "standard_deviation", "choices"})
          if (f[other])
            fail(f[other], where + "." + other, "belongs to a distribution; this factor lists values");
      } else if (f["distribution"]) {
        if (factor.keys.size() != 1) fail(f["distribution"], where, "a distribution draws one key's values");
        factor.distribution = distribution(f, where);
      } else if (f["from"]) {
        factor.from = usedFiles(f["from"], where + ".from", study, factor);
      } else {
        fail(f, where, "expected values (a grid), a distribution, or from (a used study's files)");
      }
      if (factor.variable) {
        if (factor.from) fail(f["from"], where, "a variable is a number; a used study's files set a key");
        if (factor.distribution && factor.distribution->kind == DistributionKind::choice)
          fail(f["distribution"], where, "a variable is a number; choose among numbers with values");
        for (std::size_t v = 0; v < factor.levels.size(); ++v)
          numberAt(f["values"][v], where + ".values[" + std::to_string(v) + "]");
        for (const auto& c : study.constants)
          if (c.first == factor.keys[0]) fail(f["name"], where + ".name", c.first + " is already a variable");
      }
      if (f["refinement"]) {
        if (!f["values"]) fail(f["refinement"], where + ".refinement", "refines a factor that lists values");
        factor.refinement = refinement(f["refinement"], where + ".refinement", factor);
      }
      study.factors.push_back(std::move(factor));
    }
    for (std::size_t i = 0; i < study.factors.size(); ++i) checkMatch(list[i], study, study.factors[i]);
  }

  // A matched factor's keys must be set by both studies as a grid or a fixed value (a drawn value would
  // never match).
  void checkMatch(const YAML::Node& f, const StudyDefinition& study, const StudyFactor& factor) const {
    if (!factor.from || factor.from->match.empty()) return;
    const StudyDefinition& used = *study.used(factor.from->study)->study;
    for (const std::string& key : factor.from->match) {
      for (const StudyDefinition* s : {&study, &used}) {
        const auto it = std::find_if(s->factors.begin(), s->factors.end(), [&](const StudyFactor& g) {
          return std::find(g.keys.begin(), g.keys.end(), key) != g.keys.end();
        });
        const bool set = std::any_of(s->overrides.begin(), s->overrides.end(),
                                     [&](const std::string& o) { return o.rfind(key + "=", 0) == 0; });
        if ((it == s->factors.end() || !it->grid()) && !set)
          fail(f["from"]["match"], "from.match",
               key + " is not a grid factor or a set key of " +
                   (s == &study ? std::string("this study") : "the used study " + factor.from->study));
      }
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
        if (std::count(f.keys.begin(), f.keys.end(), key))
          fail(keys[i], "replicates.seed_keys", key + " is also a factor");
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

  void readVariables(const YAML::Node& top, const std::filesystem::path& file, StudyDefinition& study) const {
    const YAML::Node variables = top["variables"];
    if (!variables) return;
    if (!variables.IsMap())
      fail(variables, "variables", "expected a mapping of names to numbers or {file, key}");
    const std::filesystem::path base = std::filesystem::absolute(file).parent_path();
    for (const auto& entry : variables) {
      const std::string name = keyText(entry.first, "variables");
      const std::string where = "variables." + name;
      if (!isVariableName(name))
        fail(entry.first, where, "expected a name of lower-case letters, digits and _");
      if (entry.second.IsScalar()) {
        study.constants.emplace_back(name, numberAt(entry.second, where));
        continue;
      }
      if (!entry.second.IsMap())
        fail(entry.second, where, "expected a number or {file: FILE, key: path.0.in.it}");
      onlyKnownKeys(entry.second, where + ".", {"file", "key"});
      const std::filesystem::path source =
          (base / text(entry.second, where + ".", "file")).lexically_normal();
      const std::string path = text(entry.second, where + ".", "key");
      YAML::Node node;
      try {
        node = loadStrictYamlFile(source.string());  // a regular file (not a folder or a FIFO), bounded
      } catch (const StrictYamlError& e) {
        fail(entry.second["file"], where + ".file", std::string("cannot be read: ") + e.what());
      }
      // Down the path: a mapping's key, or a list's index.
      for (std::size_t start = 0; start <= path.size();) {
        const std::size_t dot = std::min(path.find('.', start), path.size());
        const std::string part = path.substr(start, dot - start);
        const bool index = !part.empty() && part.size() <= 9 &&  // std::stoul cannot overflow
                           part.find_first_not_of("0123456789") == std::string::npos;
        YAML::Node next;
        if (node.IsSequence() && index && std::stoul(part) < node.size()) {
          next = node[std::stoul(part)];
        } else if (node.IsMap() && node[part]) {
          next = node[part];
        } else {
          fail(entry.second["key"], where + ".key", source.string() + " has no " + path.substr(0, dot));
        }
        node = next;
        start = dot + 1;
      }
      double value = 0.0;
      if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value))
        fail(entry.second["key"], where + ".key", source.string() + ": " + path + " is not a number");
      study.constants.emplace_back(name, value);
      study.variable_files.push_back(source);
    }
  }

  StudyExpression expression(const YAML::Node& node, const std::string& where,
                             const std::vector<std::string>& names) const {
    if (!node.IsScalar() || node.Scalar().empty()) fail(node, where, "expected an expression or a number");
    try {
      return StudyExpression(node.Scalar(), names);
    } catch (const StudyExpressionError& e) {
      fail(node, where, e.what());
    }
  }

  void readDerived(const YAML::Node& top, StudyDefinition& study) const {
    const YAML::Node derived = top["derived"];
    if (!derived) return;
    if (!derived.IsMap() || derived.size() == 0)
      fail(derived, "derived", "expected a mapping of scenario keys to expressions (or lists of them)");
    const std::vector<std::string> names = study.expressionNames();
    const std::vector<std::string> keys = study.factorKeys();
    for (const auto& entry : derived) {
      StudyDerivedKey d;
      d.key = keyText(entry.first, "derived");
      d.line = entry.first.Mark().line + 1;
      const std::string where = "derived." + d.key;
      if (std::count(keys.begin(), keys.end(), d.key))
        fail(entry.first, where, d.key + " is already a factor");
      for (const std::string& o : study.overrides)
        if (o.rfind(d.key + "=", 0) == 0) fail(entry.first, where, d.key + " is already given under set");
      if (entry.second.IsSequence()) {
        d.list = true;
        for (std::size_t i = 0; i < entry.second.size(); ++i)
          d.parts.push_back(expression(entry.second[i], where + "[" + std::to_string(i) + "]", names));
      } else {
        d.parts.push_back(expression(entry.second, where, names));
      }
      study.derived.push_back(std::move(d));
    }
  }

  void readPaired(const YAML::Node& top, StudyDefinition& study) const {
    const YAML::Node paired = top["paired"];
    if (!paired) return;
    const std::string name = keyText(paired, "paired");
    for (const auto& f : study.factors) {
      if (f.keys.size() != 1 || f.keys[0] != name) continue;
      if (!f.grid() || f.refinement || f.from || f.levels.size() != 2)
        fail(paired, "paired", name + " must be a grid factor of two levels (the two sides of each pair)");
      study.paired_factor = name;
      return;
    }
    fail(paired, "paired", "no factor " + name + " (a factor's key or name, of one key)");
  }

  void readConvergence(const YAML::Node& top, StudyDefinition& study) const {
    const bool refined = std::any_of(study.factors.begin(), study.factors.end(),
                                     [](const StudyFactor& f) { return f.refinement.has_value(); });
    const YAML::Node c = top["convergence"];
    if (!c) {
      if (refined)
        fail(
            top["factors"], "convergence",
            "missing; refined factors need convergence: {metrics: [the components of the vector to follow]}");
      return;
    }
    if (!refined) fail(c, "convergence", "no factor has a refinement to analyse");
    if (!c.IsMap()) fail(c, "convergence", "expected {metrics: [summary.json paths]}");
    onlyKnownKeys(c, "convergence.", {"metrics"});
    const YAML::Node m = c["metrics"];
    if (!m || !m.IsSequence() || m.size() == 0)
      fail(m ? m : c, "convergence.metrics",
           "expected a list of the metrics that form the vector, e.g. [final_position_mm.0, "
           "final_position_mm.1, final_position_mm.2]");
    for (std::size_t i = 0; i < m.size(); ++i) {
      const std::string path = keyText(m[i], "convergence.metrics[" + std::to_string(i) + "]");
      checkTipPathMetric(m[i], "convergence.metrics[" + std::to_string(i) + "]", path);
      study.convergence_metrics.push_back(path);
      if (std::find(study.metrics.begin(), study.metrics.end(), path) == study.metrics.end())
        study.metrics.push_back(path);  // a column of runs.csv like any metric
    }
  }
};

}  // namespace

namespace {

const std::pair<std::shared_ptr<const StudyDefinition>, std::uint64_t>& readStudyFileUsing(
    const std::filesystem::path& file, UsesReading& reading) {
  std::error_code ec;
  const std::filesystem::path canonical = std::filesystem::weakly_canonical(file, ec);
  if (const auto known = reading.read.find(canonical); known != reading.read.end()) return known->second;
  YAML::Node root;
  try {
    root = loadStrictYamlFile(file.string());
  } catch (const StrictYamlError& e) {
    throw StudyFileError(std::string("study file ") + e.what());
  }
  reading.stack.push_back(canonical);
  auto study = std::make_shared<StudyDefinition>(StudyReader(file.string(), root).read(file, reading));
  reading.stack.pop_back();
  std::uint64_t expanded = 1;  // readUses has bounded the sum
  for (const UsedStudy& u : study->uses)
    for (const auto& [path, entry] : reading.read)
      if (entry.first == u.study) expanded += entry.second;
  return reading.read.emplace(canonical, std::make_pair(std::move(study), expanded)).first->second;
}

}  // namespace

std::uint64_t StudyDefinition::gridCombinations() const {
  std::uint64_t crossed = 1, one_at_a_time = 1;
  for (const auto& f : factors) {
    if (!f.grid()) continue;
    if (f.refinement)
      one_at_a_time += f.levels.size() - 1;
    else
      crossed = times(crossed, f.levels.size());
  }
  return times(crossed, one_at_a_time);
}

std::vector<std::string> StudyDefinition::factorKeys() const {
  std::vector<std::string> keys;
  for (const auto& f : factors) keys.insert(keys.end(), f.keys.begin(), f.keys.end());
  return keys;
}

std::vector<std::string> StudyDefinition::expressionNames() const {
  std::vector<std::string> names;
  for (const auto& c : constants) names.push_back(c.first);
  for (const auto& f : factors)
    if (f.variable) names.push_back(f.keys[0]);
  return names;
}

const UsedStudy* StudyDefinition::used(const std::string& study_name) const {
  for (const auto& u : uses)
    if (u.name == study_name) return &u;
  return nullptr;
}

std::uint64_t StudyDefinition::runCount() const {
  return times(times(times(scenarios.size(), gridCombinations()), samples), replicates);
}

StudyDefinition readStudyFile(const std::filesystem::path& file) {
  UsesReading reading;
  return *readStudyFileUsing(file, reading).first;
}

}  // namespace stylet
