#include "plugins/plugin_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "plugins/strict_yaml.hpp"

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

void declareMappingKeys(sdk::KeyTable& keys, const std::string& prefix, const std::string& whose) {
  const TensionMappingParameters defaults;
  keys.numberOrVector3(
          prefix + "curvature_per_tension_per_mm_N", "1/(mm N)",
          sdk::yamlNumber(TendonCurvatureCurve::kPaperCurvaturePerTension),
          "c in kappa_j = c tau_j (eq. 12), one number or one per tendon; the " + whose + "'s own.")
      .above(0.0);
  keys.number(prefix + "tendon_angle_offset_rad", "rad", sdk::yamlNumber(defaults.tendon_angle_offset_rad),
              "theta_e of eq. 11: tendon j lies at 2 pi j / 3 - theta_e.");
  keys.number(prefix + "max_tension_N", "N", sdk::yamlNumber(defaults.max_tension_N),
              "Tendons pull with 0 <= tau <= this.")
      .above(0.0);
  keys.file(prefix + "calibration_file", "\"\"",
            "A calibration file (stylet-calibration/1) whose per-tendon curves replace the coefficient; "
            "empty for none.");
}

Eigen::Vector3d toVector3(const std::array<double, 3>& v) { return {v[0], v[1], v[2]}; }

TensionMappingParameters readTensionMapping(const sdk::Config& config, const std::string& prefix,
                                            const std::string& section) {
  TensionMappingParameters parameters;
  parameters.tendon_angle_offset_rad = config.number(prefix + "tendon_angle_offset_rad");
  parameters.max_tension_N = config.number(prefix + "max_tension_N");
  const std::string calibration = config.text(prefix + "calibration_file");
  if (!calibration.empty()) {
    parameters.tendon_curves = readCalibrationFile(calibration);
    return parameters;
  }
  const Eigen::Vector3d values = toVector3(config.vector3(prefix + "curvature_per_tension_per_mm_N"));
  try {
    for (std::size_t j = 0; j < 3; ++j)
      parameters.tendon_curves[j] = TendonCurvatureCurve::linear(values(static_cast<Eigen::Index>(j)));
  } catch (const std::invalid_argument& e) {
    throw ConfigError(section + ".curvature_per_tension_per_mm_N: " + e.what());
  }
  return parameters;
}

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

}  // namespace stylet
