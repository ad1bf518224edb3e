#include "apps/study/study_plan.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numeric>
#include <optional>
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

namespace {

// The text a run gives `key` (a factor's value, or the study's set value), numbers in one spelling so that
// 0.10 matches 0.1; empty when the study does not set it.
std::optional<std::string> normalisedValue(const StudyDefinition& study, const PlannedRun& run,
                                           const std::string& key) {
  std::optional<std::string> text;
  const std::vector<std::string> keys = study.factorKeys();
  const auto column = std::find(keys.begin(), keys.end(), key);
  if (column != keys.end()) {
    text = run.factor_values[static_cast<std::size_t>(column - keys.begin())];
  } else {
    for (const std::string& o : study.overrides)
      if (o.rfind(key + "=", 0) == 0) text = o.substr(key.size() + 1);
  }
  if (!text) return std::nullopt;
  double value = 0.0;
  const auto [end, error] = std::from_chars(text->data(), text->data() + text->size(), value);
  if (error == std::errc() && end == text->data() + text->size()) return roundTripText(value);
  return text;
}

}  // namespace

StudyPlan::StudyPlan(StudyDefinition study) : study_(std::move(study)) {
  if (study_.runCount() > kMaxStudyRuns) throw std::invalid_argument("StudyPlan: too many runs");
  for (const UsedStudy& u : study_.uses) used_.push_back(std::make_shared<const StudyPlan>(*u.study));
  for (std::size_t f = 0, column = 0; f < study_.factors.size(); column += study_.factors[f++].keys.size())
    first_column_.push_back(column);
  for (std::size_t f = 0; f < study_.factors.size(); ++f) {
    const StudyFactor& factor = study_.factors[f];
    if (factor.grid() || factor.random()) continue;
    std::size_t u = 0;
    while (study_.uses[u].name != factor.from->study) ++u;
    const StudyPlan& used = *used_[u];
    auto& by_values = matches_[f];
    for (std::uint64_t i = 0; i < used.size(); ++i) {
      const PlannedRun r = used.run(i);
      std::vector<std::string> values;
      for (const std::string& key : factor.from->match)
        values.push_back(normalisedValue(used.study(), r, key).value_or(""));
      if (!by_values.emplace(values, i).second) {
        throw StudyFileError(study_.file.string() + ":" + std::to_string(factor.line) + ": factor " +
                             factor.keys[0] + ": several runs of " + factor.from->study +
                             " have the same values of the match keys (scenarios, samples or replicates "
                             "apart; match more keys)");
      }
    }
  }
  // Every grid combination must find its used run: checked here, before anything runs.
  if (!matches_.empty())
    for (std::uint64_t g = 0; g < study_.gridCombinations(); ++g) run(g * study_.samples * study_.replicates);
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
  const std::uint64_t grid = index % study_.gridCombinations();
  r.scenario = static_cast<std::size_t>(index / study_.gridCombinations());
  std::vector<std::size_t> level(study_.factors.size(), 0);
  // The refined factors vary one at a time from their first level, fastest; the crossed ones outside them.
  std::uint64_t one_at_a_time = 1;
  for (const auto& f : study_.factors)
    if (f.grid() && f.refinement) one_at_a_time += f.levels.size() - 1;
  std::uint64_t refined = grid % one_at_a_time, crossed = grid / one_at_a_time;
  for (std::size_t f = 0; f < study_.factors.size() && refined > 0; ++f) {
    const StudyFactor& factor = study_.factors[f];
    if (!factor.grid() || !factor.refinement) continue;
    if (refined < factor.levels.size()) level[f] = static_cast<std::size_t>(refined);
    refined -= std::min<std::uint64_t>(refined, factor.levels.size() - 1);
  }
  for (std::size_t f = study_.factors.size(); f-- > 0;) {  // the last crossed factor varies fastest
    const StudyFactor& factor = study_.factors[f];
    if (!factor.grid() || factor.refinement) continue;
    level[f] = static_cast<std::size_t>(crossed % factor.levels.size());
    crossed /= factor.levels.size();
  }
  r.factor_values.resize(first_column_.empty() ? 0
                                               : first_column_.back() + study_.factors.back().keys.size());
  for (std::size_t f = 0; f < study_.factors.size(); ++f) {
    const StudyFactor& factor = study_.factors[f];
    if (factor.random()) {
      r.factor_values[first_column_[f]] = factor.distribution->valueText(uniformFor(f, r.sample));
    } else if (factor.grid()) {
      for (std::size_t k = 0; k < factor.keys.size(); ++k)
        r.factor_values[first_column_[f] + k] = factor.levels[level[f]][k];
    }
  }
  for (const auto& [f, by_values] : matches_) {  // after the others: a match reads their values
    const StudyFactor& factor = study_.factors[f];
    std::vector<std::string> values;
    for (const std::string& key : factor.from->match)
      values.push_back(normalisedValue(study_, r, key).value_or(""));
    const auto found = by_values.find(values);
    if (found == by_values.end()) {
      std::string which;
      for (std::size_t k = 0; k < values.size(); ++k)
        which += (k ? ", " : "") + factor.from->match[k] + " = " + values[k];
      throw StudyFileError(study_.file.string() + ":" + std::to_string(factor.line) + ": factor " +
                           factor.keys[0] + ": no run of " + factor.from->study + " has " + which);
    }
    r.factor_values[first_column_[f]] = factor.levels[found->second][0];
  }
  r.overrides = study_.overrides;
  const std::vector<std::string> keys = study_.factorKeys();
  for (std::size_t f = 0; f < study_.factors.size(); ++f) {
    if (study_.factors[f].variable) continue;  // no scenario key: the derived keys use it
    for (std::size_t k = 0; k < study_.factors[f].keys.size(); ++k) {
      if (study_.factors[f].from) r.study_folder_paths.push_back(r.overrides.size());
      r.overrides.push_back(keys[first_column_[f] + k] + "=" + r.factor_values[first_column_[f] + k]);
    }
  }
  for (const StudyDerivedKey& d : study_.derived) r.overrides.push_back(d.key + "=" + derivedValue(d, r));
  if (!study_.seed_keys.empty()) {
    r.seed = replicateSeed(r.sample, r.replicate);
    for (const std::string& key : study_.seed_keys) r.overrides.push_back(key + "=" + std::to_string(r.seed));
  }
  return r;
}

std::string StudyPlan::derivedValue(const StudyDerivedKey& derived, const PlannedRun& run) const {
  std::vector<double> values;
  std::string with;  // the variables' values, for a message
  for (const auto& [name, value] : study_.constants) values.push_back(value);
  for (std::size_t f = 0; f < study_.factors.size(); ++f) {
    if (!study_.factors[f].variable) continue;
    const std::string& text = run.factor_values[first_column_[f]];
    double value = std::nan("");
    std::from_chars(text.data(), text.data() + text.size(), value);
    values.push_back(value);
    with += (with.empty() ? "" : ", ") + study_.factors[f].keys[0] + " = " + text;
  }
  std::string result;
  for (std::size_t i = 0; i < derived.parts.size(); ++i) {
    const double value = derived.parts[i].evaluate(values);
    if (!std::isfinite(value)) {
      throw StudyFileError(
          study_.file.string() + ":" + std::to_string(derived.line) + ": derived " + derived.key + ": '" +
          derived.parts[i].text() + "' is " + (std::isnan(value) ? "not a number" : "infinite") +
          (with.empty() ? std::string() : ", with " + with) + " (run " + std::to_string(run.index) + ")");
    }
    result += (i ? ", " : "") + roundTripText(value);
  }
  return derived.list ? "[" + result + "]" : result;
}

RunRange shardRange(std::uint64_t runs, std::uint64_t index, std::uint64_t count) {
  if (count == 0 || index >= count || count > std::max<std::uint64_t>(runs, 1))
    throw std::invalid_argument("a shard index must be below the shard count, which must be 1 to the runs");
  // i * runs stays far below 2^64: a study holds at most kMaxStudyRuns runs, and count <= runs.
  const auto at = [&](std::uint64_t i) { return i * runs / count; };
  return {at(index), at(index + 1)};
}

}  // namespace stylet
