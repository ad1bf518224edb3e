#pragma once
/// @file
/// The ends of a documented key's range, as `--set` values: what the schema says it accepts at its edges.
/// The range-walk tests set each key to each end and check that the code survives it (a clear refusal or a
/// run that ends with its reason, never a crash or a hang).

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "apps/scenario/scenario_schema.hpp"

namespace stylet::test {

inline std::string numberText(double value) {
  std::ostringstream text;
  text.precision(17);
  text << value;
  return text.str();
}

/// The lowest and highest values a numeric key accepts (a hair inside an exclusive bound, 1e9 in size where
/// a side is unbounded), as YAML: lists get the value in every entry. Empty for keys that are not numbers.
inline std::vector<std::string> rangeEnds(const KeySpec& key) {
  const bool integer = key.kind == ValueKind::integer;
  const bool list = key.kind == ValueKind::vector2 || key.kind == ValueKind::vector3 ||
                    key.kind == ValueKind::number_or_vector3 || key.kind == ValueKind::number_list;
  if (!integer && !list && key.kind != ValueKind::number) return {};
  const auto inside = [&](double bound, bool exclusive, double toward) {
    if (!std::isfinite(bound)) return toward * 1e9;
    if (!exclusive) return bound;
    if (integer) return bound + toward;
    return bound + toward * std::max(1e-9, std::abs(bound) * 1e-9);
  };
  std::vector<std::string> ends;
  for (const double value :
       {inside(key.minimum, key.minimum_exclusive, 1.0), inside(key.maximum, key.maximum_exclusive, -1.0)}) {
    const std::string one = numberText(integer ? std::round(value) : value);
    const int entries = key.kind == ValueKind::vector2 ? 2 : list ? 3 : 1;
    std::string text = entries == 1 ? one : "[" + one;
    for (int i = 1; i < entries; ++i) text += ", " + one;
    ends.push_back(entries == 1 ? text : text + "]");
  }
  return ends;
}

/// Whether the key applies when `key` has `value` (its only_when condition names it), or always.
inline bool appliesWhen(const KeySpec& spec, const std::string& key, const std::string& value) {
  if (spec.only_when_key.empty()) return true;
  if (spec.only_when_key != key) return false;
  for (const auto& v : spec.only_when_values)
    if (v == value) return true;
  return false;
}

}  // namespace stylet::test
