#pragma once
/// @file
/// A study file (format: stylet-study/1), read strictly: base scenarios, overrides for every run, factors
/// (grids of values or random variables), the sampling of the random ones, replicates with their own seeds,
/// the metrics taken from each run's summary.json and the criteria of a successful run. docs/studies.md
/// documents every key.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/study/factor_distribution.hpp"

namespace stylet {

/// A study file that cannot be used; the message names file:line:column and key.
class StudyFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A scenario key the study varies: over a list of values (a grid) or drawn from a distribution.
struct StudyFactor {
  std::string key;                  ///< scenario key path, e.g. plant.tissue.young_modulus_N_mm2
  std::vector<std::string> values;  ///< grid: the YAML texts of its values
  std::optional<FactorDistribution> distribution;  ///< random: what its values are drawn from
  int line = 0;                                    ///< where the study file declares it (1-based)
  bool random() const { return distribution.has_value(); }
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
  SamplingMethod sampling = SamplingMethod::monte_carlo;
  std::uint64_t samples = 1;  ///< draws of the random factors (1 when there are none)
  std::uint64_t seed = 1;     ///< of the draws and the replicates' seeds
  std::uint64_t replicates = 1;
  std::vector<std::string> seed_keys;  ///< scenario keys given each replicate's seed
  std::vector<std::string> metrics;    ///< summary.json paths, one runs.csv column each
  std::vector<SuccessCriterion> success;
  double run_timeout_s = 600;  ///< a run still going after this is killed and counted failed

  std::uint64_t gridCombinations() const;  ///< product of the grid factors' value counts (1 with none)
  std::uint64_t runCount() const;          ///< scenarios x grid x samples x replicates
};

/// Reads and checks `file` (everything that needs no scenario: the scenarios' keys are checked by
/// checkStudyScenarios). Throws StudyFileError.
StudyDefinition readStudyFile(const std::filesystem::path& file);

}  // namespace stylet
