#pragma once
/// @file
/// A study file (format: stylet-study/1), read strictly: base scenarios, overrides for every run, factors
/// (grids of values or random variables), the sampling of the random ones, replicates with their own seeds,
/// the metrics taken from each run's summary.json and the criteria of a successful run. docs/studies.md
/// documents every key.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/study/factor_distribution.hpp"
#include "apps/study/study_expression.hpp"

namespace stylet {

/// A study file that cannot be used; the message names file:line:column and key.
class StudyFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A grid factor whose levels refine a discretisation: varied one at a time from its first level (the
/// scenario's default, as a rule), each level `ratio` times finer than the one before. The report estimates
/// the order of convergence and the first level's error from them (apps/study/convergence_analysis.hpp).
struct FactorRefinement {
  double ratio = 2.0;
  std::string group = "discretisation";  ///< the estimates of one group are summed (e.g. penalty apart)
};

/// A factor whose values are a file of each run of a study this one uses (`uses`), e.g. the calibration.yaml
/// that a calibration at each tissue level wrote.
struct UsedStudyFiles {
  std::string study;  ///< its name under `uses`
  std::string file;   ///< the file in each of its run folders
  /// Empty: a grid over every run of the used study. Otherwise the value of each run is the file of the used
  /// run whose values of these keys equal this run's (the factor is then no dimension of the grid).
  std::vector<std::string> match;
};

/// Scenario keys the study varies: one key, or several set together (a linked factor: each level gives
/// every key a value), over a list of levels (a grid) or drawn from a distribution (one key).
struct StudyFactor {
  std::vector<std::string> keys;  ///< scenario key paths, e.g. plant.tissue.young_modulus_N_mm2
  std::vector<std::vector<std::string>> levels;    ///< grid: each level's YAML text for each key
  std::optional<FactorDistribution> distribution;  ///< random: what its values are drawn from
  std::optional<FactorRefinement> refinement;      ///< grid: levels of a convergence study
  std::optional<UsedStudyFiles> from;              ///< grid: files of a used study's runs
  int line = 0;                                    ///< where the study file declares it (1-based)
  /// A study variable (`name:` in place of `key:`): a number the derived keys' expressions use, a column of
  /// runs.csv, no scenario key.
  bool variable = false;
  bool random() const { return distribution.has_value(); }
  /// A dimension of the grid: neither random nor matched to this run's other values.
  bool grid() const { return !random() && !(from && !from->match.empty()); }
};

/// A scenario key whose value the study computes for each run from its variables (`derived`): one expression,
/// or a list of them for a vector key.
struct StudyDerivedKey {
  std::string key;
  std::vector<StudyExpression> parts;
  bool list = false;
  int line = 0;
};

struct StudyDefinition;

/// A study whose runs' files this one's runs take (`uses: {NAME: FILE}`); its folder is DIR/uses/NAME.
struct UsedStudy {
  std::string name;
  std::shared_ptr<const StudyDefinition> study;
};

enum class SamplingMethod { monte_carlo, latin_hypercube };

/// A condition on one metric of a run: at_most and at_least bound a number, equals compares a text.
struct SuccessCriterion {
  std::string metric;  ///< a summary.json path
  std::optional<double> at_most, at_least;
  std::optional<std::string> equals;
};

/// The most runs a study may plan (scenarios x grid combinations x samples x replicates).
constexpr std::uint64_t kMaxStudyRuns = 1000000;

struct StudyDefinition {
  std::filesystem::path file;                    ///< the study file as given
  std::string name;                              ///< defaults to the file name without .yaml
  std::vector<std::filesystem::path> scenarios;  ///< absolute paths, in the file's order
  std::vector<std::string> overrides;            ///< "key=value" for every run
  std::vector<StudyFactor> factors;
  std::vector<UsedStudy> uses;  ///< run, complete, before this study's runs
  /// `variables`: named numbers (given, or read from a YAML file) for the derived keys' expressions.
  std::vector<std::pair<std::string, double>> constants;
  std::vector<std::filesystem::path> variable_files;  ///< the files they were read from (fingerprinted)
  std::vector<StudyDerivedKey> derived;
  /// A grid factor of two levels whose runs the report compares pairwise (runs alike in everything else).
  std::string paired_factor;
  SamplingMethod sampling = SamplingMethod::monte_carlo;
  std::uint64_t samples = 1;  ///< draws of the random factors (1 when there are none)
  std::uint64_t seed = 1;     ///< of the draws and the replicates' seeds
  std::uint64_t replicates = 1;
  std::vector<std::string> seed_keys;  ///< scenario keys given each replicate's seed
  std::vector<std::string> metrics;    ///< summary.json paths, one runs.csv column each
  /// The metrics whose values form the vector the convergence analysis follows (empty: no refinement).
  std::vector<std::string> convergence_metrics;
  std::vector<SuccessCriterion> success;
  double run_timeout_s = 600;  ///< a run still going after this is killed and counted failed

  /// The grid's combinations: the product of the level counts of the crossed grid factors, times
  /// 1 + the sum of (levels - 1) over the refined ones (varied one at a time); 1 with no grid factor.
  std::uint64_t gridCombinations() const;
  /// Every factor's keys in the factors' order: the factor columns of runs.csv.
  std::vector<std::string> factorKeys() const;
  /// The names the derived keys' expressions may use: the constants, then the variable factors.
  std::vector<std::string> expressionNames() const;
  /// The used study of that name, or null.
  const UsedStudy* used(const std::string& name) const;
  std::uint64_t runCount() const;  ///< scenarios x grid x samples x replicates
};

/// Reads and checks `file` (everything that needs no scenario: the scenarios' keys are checked by
/// checkStudyScenarios). Throws StudyFileError.
StudyDefinition readStudyFile(const std::filesystem::path& file);

}  // namespace stylet
