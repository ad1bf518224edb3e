#include "apps/study/study_plan.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace stylet {
namespace {

std::uint64_t splitMix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// (0, 1) from the top 53 bits, never 0 or 1 (a quantile of either would be infinite).
double openUnit(std::uint64_t bits) { return (static_cast<double>(bits >> 11) + 0.5) * 0x1.0p-53; }

// Streams of the generator, so that draws for different purposes never coincide.
constexpr std::uint64_t kFactorStream = 1, kStrataStream = 2, kSeedStream = 3;

}  // namespace

std::uint64_t mixedHash(std::uint64_t a, std::uint64_t b, std::uint64_t c, std::uint64_t d) {
  return splitMix(splitMix(splitMix(splitMix(a) ^ b) ^ c) ^ d);
}

StudyPlan::StudyPlan(StudyDefinition study) : study_(std::move(study)) {
  if (study_.runCount() > kMaxStudyRuns) throw std::invalid_argument("StudyPlan: too many runs");
  if (study_.sampling != SamplingMethod::latin_hypercube) return;
  strata_.resize(study_.factors.size());
  for (std::size_t f = 0; f < study_.factors.size(); ++f) {
    if (!study_.factors[f].random()) continue;
    std::vector<std::uint32_t>& order = strata_[f];
    order.resize(study_.samples);
    std::iota(order.begin(), order.end(), 0u);
    // Fisher-Yates with the counter-based generator: the permutation depends on (seed, factor) alone.
    for (std::uint64_t i = order.size(); i > 1; --i) {
      const std::uint64_t j = mixedHash(study_.seed, kStrataStream, f, i) % i;
      std::swap(order[i - 1], order[j]);
    }
  }
}

double StudyPlan::uniformFor(std::size_t factor, std::uint64_t sample) const {
  const double u = openUnit(mixedHash(study_.seed, kFactorStream, factor, sample));
  if (study_.sampling != SamplingMethod::latin_hypercube) return u;
  return (static_cast<double>(strata_.at(factor).at(sample)) + u) / static_cast<double>(study_.samples);
}

std::uint64_t StudyPlan::replicateSeed(std::uint64_t sample, std::uint64_t replicate) const {
  return mixedHash(study_.seed, kSeedStream, sample, replicate) % kMaxReplicateSeed;
}

PlannedRun StudyPlan::run(std::uint64_t index) const {
  if (index >= size()) throw std::out_of_range("StudyPlan::run: index " + std::to_string(index));
  PlannedRun r;
  r.index = index;
  r.replicate = index % study_.replicates;
  index /= study_.replicates;
  r.sample = index % study_.samples;
  index /= study_.samples;
  std::uint64_t grid = index % study_.gridCombinations();
  r.scenario = static_cast<std::size_t>(index / study_.gridCombinations());
  r.factor_values.resize(study_.factors.size());
  for (std::size_t f = study_.factors.size(); f-- > 0;) {  // the last grid factor varies fastest
    const StudyFactor& factor = study_.factors[f];
    if (factor.random()) {
      r.factor_values[f] = factor.distribution->valueText(uniformFor(f, r.sample));
    } else {
      r.factor_values[f] = factor.values[grid % factor.values.size()];
      grid /= factor.values.size();
    }
  }
  r.overrides = study_.overrides;
  for (std::size_t f = 0; f < study_.factors.size(); ++f)
    r.overrides.push_back(study_.factors[f].key + "=" + r.factor_values[f]);
  if (!study_.seed_keys.empty()) {
    r.seed = replicateSeed(r.sample, r.replicate);
    for (const std::string& key : study_.seed_keys) r.overrides.push_back(key + "=" + std::to_string(r.seed));
  }
  return r;
}

RunRange shardRange(std::uint64_t runs, std::uint64_t index, std::uint64_t count) {
  if (count == 0 || index >= count || count > std::max<std::uint64_t>(runs, 1))
    throw std::invalid_argument("a shard index must be below the shard count, which must be 1 to the runs");
  // i * runs stays far below 2^64: a study holds at most kMaxStudyRuns runs, and count <= runs.
  const auto at = [&](std::uint64_t i) { return i * runs / count; };
  return {at(index), at(index + 1)};
}

}  // namespace stylet
