#include "apps/sweep/sweep_grid.hpp"

#include <yaml-cpp/yaml.h>

#include <limits>

#include "common/strict_yaml.hpp"

namespace stylet {
namespace {

// An element as the text of a `--set key=value` value: scalars as they are, sequences and maps in flow style.
std::string overrideText(const YAML::Node& element) {
  if (element.IsScalar()) return element.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << element;
  return out.c_str();
}

}  // namespace

SweepGrid::SweepGrid(const std::vector<std::string>& variations) {
  for (const std::string& variation : variations) {
    const auto eq = variation.find('=');
    if (eq == std::string::npos || eq == 0)
      throw std::invalid_argument("--vary " + variation + ": expected key.path=[value, ...]");
    SweepAxis axis;
    axis.key = variation.substr(0, eq);
    YAML::Node list;
    try {
      list = loadStrictYamlText(variation.substr(eq + 1), "--vary " + variation + ": values");
    } catch (const StrictYamlError& e) {
      throw std::invalid_argument(e.what());
    }
    if (!list.IsSequence() || list.size() == 0)
      throw std::invalid_argument("--vary " + variation +
                                  ": expected a non-empty YAML list of values, e.g. " + axis.key + "=[a, b]");
    for (const auto& element : list) axis.values.push_back(overrideText(element));
    for (const auto& other : axes_) {
      if (other.key == axis.key) throw std::invalid_argument("--vary " + axis.key + ": key varied twice");
    }
    axes_.push_back(std::move(axis));
  }
}

std::optional<std::size_t> SweepGrid::combinationCount() const {
  std::size_t count = 1;
  for (const auto& axis : axes_) {
    if (count > std::numeric_limits<std::size_t>::max() / axis.values.size()) return std::nullopt;
    count *= axis.values.size();
  }
  return count;
}

std::vector<std::size_t> SweepGrid::valueIndices(std::size_t index) const {
  const std::optional<std::size_t> count = combinationCount();
  if (!count || index >= *count) throw std::out_of_range("sweep combination out of range");
  std::vector<std::size_t> indices(axes_.size());
  for (std::size_t a = axes_.size(); a-- > 0;) {
    indices[a] = index % axes_[a].values.size();
    index /= axes_[a].values.size();
  }
  return indices;
}

std::vector<std::string> SweepGrid::overrides(std::size_t index) const {
  const std::vector<std::size_t> indices = valueIndices(index);
  std::vector<std::string> result;
  for (std::size_t a = 0; a < axes_.size(); ++a)
    result.push_back(axes_[a].key + "=" + axes_[a].values[indices[a]]);
  return result;
}

}  // namespace stylet
