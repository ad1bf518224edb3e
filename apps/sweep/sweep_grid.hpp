#pragma once
/// @file
/// The grid of a parameter sweep: scenario keys, each with a list of values; every combination is one run.

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace stylet {

/// Sweeps beyond this many combinations are refused unless forced (stylet sweep --force).
constexpr std::size_t kMaxSweepCombinations = 10000;

/// One varied key and the override texts ("key=value" right-hand sides) it takes.
struct SweepAxis {
  std::string key;
  std::vector<std::string> values;
};

class SweepGrid final {
 public:
  /// Each variation is "key=[v1, v2, ...]" (a YAML sequence; its elements are scenario values, e.g.
  /// `reference.target_mm=[[0, 10, 120], [0, -10, 120]]`). Throws std::invalid_argument naming the
  /// variation on a missing '=', a value that is not a non-empty YAML sequence, or a key varied twice.
  explicit SweepGrid(const std::vector<std::string>& variations);

  const std::vector<SweepAxis>& axes() const { return axes_; }
  /// Number of combinations (1 with no axes: the scenario as given); none when it overflows.
  std::optional<std::size_t> combinationCount() const;
  /// The "key=value" overrides of combination `index` (0 <= index < size()); the last axis varies fastest.
  std::vector<std::string> overrides(std::size_t index) const;
  /// The value index on each axis of combination `index`.
  std::vector<std::size_t> valueIndices(std::size_t index) const;

 private:
  std::vector<SweepAxis> axes_;
};

}  // namespace stylet
