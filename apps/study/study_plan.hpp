#pragma once
/// @file
/// The runs a study definition plans, computed on demand from a run's index (a 10^5-run study holds no list
/// of runs). Index order: scenario, then grid combination (last factor fastest), then sample, then replicate.
/// Every random number comes from a counter-based generator keyed by (study seed, factor, sample) or (study
/// seed, sample, replicate): a run's values do not depend on which runs ran before it, on -j, or on a shard.
/// Samples and replicate seeds are shared across scenarios and grid levels (common random numbers), so a
/// comparison between levels is not blurred by different draws.

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "apps/study/study_definition.hpp"

namespace stylet {

/// Replicate seeds lie below this: the range every seed key of the host takes (sensor.seed: 0 to 10^8).
constexpr std::uint64_t kMaxReplicateSeed = 100000000;

struct PlannedRun {
  std::uint64_t index = 0;
  std::size_t scenario = 0;  ///< index into StudyDefinition::scenarios
  std::uint64_t sample = 0, replicate = 0;
  /// The YAML text of each factor key's value, in the order of StudyDefinition::factorKeys().
  std::vector<std::string> factor_values;
  std::uint64_t seed = 0;  ///< given to every seed key (0 when the study has none)
  std::vector<std::string>
      overrides;  ///< the study's, then each factor key's, then the seed keys', as key=value
  /// The overrides whose value is a path relative to the study's folder (a used study's file): the runner
  /// makes them absolute.
  std::vector<std::size_t> study_folder_paths;
};

class StudyPlan final {
 public:
  /// run() throws StudyFileError when a derived key is not a finite number (checkStudyScenarios finds it
  /// first). Throws StudyFileError when a matched factor (from: {match}) finds no run, or several, of its
  /// used study for a combination of this study's values.
  explicit StudyPlan(StudyDefinition study);

  const StudyDefinition& study() const { return study_; }
  std::uint64_t size() const { return study_.runCount(); }
  PlannedRun run(std::uint64_t index) const;
  /// The plan of the used study `u` (index into study().uses).
  const StudyPlan& used(std::size_t u) const { return *used_.at(u); }

  /// The u in (0, 1) whose quantile gives factor `factor`'s value in sample `sample`.
  double uniformFor(std::size_t factor, std::uint64_t sample) const;
  /// The seed of replicate `replicate` of sample `sample`, below kMaxReplicateSeed.
  std::uint64_t replicateSeed(std::uint64_t sample, std::uint64_t replicate) const;

 private:
  /// A derived key's value in `run` (its factor values set). Throws StudyFileError for a value that is not a
  /// finite number.
  std::string derivedValue(const StudyDerivedKey& derived, const PlannedRun& run) const;

  StudyDefinition study_;
  std::vector<std::shared_ptr<const StudyPlan>> used_;  ///< one per study.uses
  /// For each matched factor: its used study's runs by their normalised values of the match keys.
  std::map<std::size_t, std::map<std::vector<std::string>, std::uint64_t>> matches_;
  std::vector<std::size_t> first_column_;  ///< of each factor among the factor keys
  /// Latin hypercube: for each random factor, the stratum of each sample (a seeded permutation).
  std::vector<std::vector<std::uint32_t>> strata_;
};

/// The runs [begin, end) of a study of `runs` runs that shard `index` of `count` holds: contiguous, in index
/// order, their sizes differing by at most one. Throws std::invalid_argument unless index < count <= runs.
struct RunRange {
  std::uint64_t begin = 0, end = 0;
  std::uint64_t size() const { return end - begin; }
};
RunRange shardRange(std::uint64_t runs, std::uint64_t index, std::uint64_t count);

/// A 64-bit mix of the inputs (SplitMix64's finaliser applied in turn); the counter-based generator above.
std::uint64_t mixedHash(std::uint64_t a, std::uint64_t b, std::uint64_t c, std::uint64_t d);

}  // namespace stylet
