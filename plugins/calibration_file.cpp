#include "plugins/calibration_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <sstream>

#include "common/strict_yaml.hpp"

namespace stylet {
namespace {

YAML::Node child(const YAML::Node& parent, const std::string& key, const std::string& path) {
  if (!parent || !parent.IsMap()) throw ConfigError(path + ": missing, or not a mapping");
  YAML::Node node = parent[key];
  if (!node) throw ConfigError(path + "." + key + ": missing");
  return node;
}

double asFiniteNumber(const YAML::Node& node, const std::string& where) {
  double value = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value)) {
    throw ConfigError(where + ": expected a finite number");
  }
  return value;
}

std::vector<double> asNumberList(const YAML::Node& node, const std::string& where) {
  if (!node.IsSequence()) throw ConfigError(where + ": expected a list of numbers");
  std::vector<double> values;
  for (std::size_t i = 0; i < node.size(); ++i) {
    values.push_back(asFiniteNumber(node[i], where + "[" + std::to_string(i) + "]"));
  }
  return values;
}

TendonCurvatureCurve calibrationCurve(const YAML::Node& tendon, const std::string& where) {
  if (!tendon.IsMap())
    throw ConfigError(where +
                      ": expected a mapping with curvature_per_tension_per_mm_N, or tension_N and "
                      "curvature_per_mm");
  try {
    if (tendon["curvature_per_tension_per_mm_N"]) {
      return TendonCurvatureCurve::linear(asFiniteNumber(tendon["curvature_per_tension_per_mm_N"], where));
    }
    return TendonCurvatureCurve::fromSamples(
        asNumberList(child(tendon, "tension_N", where), where + ".tension_N"),
        asNumberList(child(tendon, "curvature_per_mm", where), where + ".curvature_per_mm"));
  } catch (const std::invalid_argument& e) {
    throw ConfigError(where + ": " + e.what());
  }
}

}  // namespace

std::array<TendonCurvatureCurve, 3> readCalibrationFile(const std::string& file) {
  YAML::Node root;
  try {
    root = loadStrictYamlFile(file);
  } catch (const StrictYamlError& e) {
    throw ConfigError(std::string("calibration file ") + e.what());
  }
  const auto where = [&](const YAML::Node& node, const std::string& key) {
    const YAML::Mark mark = node ? node.Mark() : root.Mark();
    std::string text = file;
    if (mark.line >= 0) {
      text += ':';
      text += std::to_string(mark.line + 1);
      text += ':';
      text += std::to_string(mark.column + 1);
    }
    text += ": ";
    text += key;
    return text;
  };

  if (!root.IsMap())
    throw ConfigError(where(root, "(top level)") + ": expected a mapping with format and tendons");
  const YAML::Node format = root["format"];
  if (!format || !format.IsScalar() || format.Scalar() != "stylet-calibration/1")
    throw ConfigError(where(format, "format") + ": expected 'format: stylet-calibration/1'");
  const YAML::Node tendons = root["tendons"];
  if (!tendons || !tendons.IsSequence() || tendons.size() != 3)
    throw ConfigError(where(tendons, "tendons") + ": expected a list of 3 entries");
  std::array<TendonCurvatureCurve, 3> curves;
  for (std::size_t j = 0; j < 3; ++j)
    curves[j] = calibrationCurve(tendons[j], where(tendons[j], "tendons[" + std::to_string(j) + "]"));
  return curves;
}

std::string calibrationFileText(const std::string& header,
                                const std::array<CalibrationFileTendon, 3>& tendons) {
  std::ostringstream text;
  text.precision(8);
  text << "# " << header << "\nformat: stylet-calibration/1\ntendons:\n";
  for (const CalibrationFileTendon& t : tendons) {
    text << "  - curvature_per_tension_per_mm_N: " << t.curvature_per_tension_per_mm_N;
    if (!t.comment.empty()) text << "  # " << t.comment;
    text << "\n";
  }
  return text.str();
}

}  // namespace stylet
