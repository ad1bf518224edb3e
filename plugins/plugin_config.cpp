#include "plugins/plugin_config.hpp"

#include <cmath>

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

YAML::Node parseConfigText(const char* text) {
  if (text == nullptr) throw ConfigError("no configuration text");
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(std::string("configuration is not valid YAML: ") + e.what());
  }
}

double readNumber(const YAML::Node& parent, const std::string& key, const std::string& path) {
  return asFiniteNumber(child(parent, key, path), path + "." + key);
}

int readInteger(const YAML::Node& parent, const std::string& key, const std::string& path) {
  const YAML::Node node = child(parent, key, path);
  int value = 0;
  if (!node.IsScalar() || !YAML::convert<int>::decode(node, value)) {
    throw ConfigError(path + "." + key + ": expected an integer");
  }
  return value;
}

std::string readString(const YAML::Node& parent, const std::string& key, const std::string& path) {
  const YAML::Node node = child(parent, key, path);
  if (!node.IsScalar()) throw ConfigError(path + "." + key + ": expected a string");
  return node.as<std::string>();
}

Eigen::Vector3d readVector3(const YAML::Node& parent, const std::string& key, const std::string& path) {
  const std::vector<double> values = asNumberList(child(parent, key, path), path + "." + key);
  if (values.size() != 3) throw ConfigError(path + "." + key + ": expected 3 numbers");
  return {values[0], values[1], values[2]};
}

Eigen::Vector3d readNumberOrVector3(const YAML::Node& parent, const std::string& key,
                                    const std::string& path) {
  const YAML::Node node = child(parent, key, path);
  const std::string where = path + "." + key;
  if (!node.IsSequence()) return Eigen::Vector3d::Constant(asFiniteNumber(node, where));
  return readVector3(parent, key, path);
}

TensionMappingParameters readTensionMapping(const YAML::Node& mapping, const std::string& path) {
  TensionMappingParameters parameters;
  parameters.tendon_angle_offset_rad = readNumber(mapping, "tendon_angle_offset_rad", path);
  parameters.max_tension_N = readNumber(mapping, "max_tension_N", path);
  const std::string calibration = readString(mapping, "calibration_file", path);
  if (!calibration.empty()) {
    parameters.tendon_curves = readCalibrationFile(calibration);
    return parameters;
  }
  const std::string where = path + ".curvature_per_tension_per_mm_N";
  const Eigen::Vector3d values = readNumberOrVector3(mapping, "curvature_per_tension_per_mm_N", path);
  try {
    for (std::size_t j = 0; j < 3; ++j)
      parameters.tendon_curves[j] = TendonCurvatureCurve::linear(values(static_cast<Eigen::Index>(j)));
  } catch (const std::invalid_argument& e) {
    throw ConfigError(where + ": " + e.what());
  }
  return parameters;
}

std::array<TendonCurvatureCurve, 3> readCalibrationFile(const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::BadFile&) {
    throw ConfigError(file + ": cannot open calibration file");
  } catch (const YAML::Exception& e) {
    throw ConfigError(file + ": not valid YAML: " + e.what());
  }
  if (!root.IsMap() || !root["format"] || root["format"].as<std::string>("") != "stylet-calibration/1") {
    throw ConfigError(file + ": expected 'format: stylet-calibration/1'");
  }
  const YAML::Node tendons = root["tendons"];
  if (!tendons.IsSequence() || tendons.size() != 3)
    throw ConfigError(file + ": tendons: expected a list of 3 entries");
  std::array<TendonCurvatureCurve, 3> curves;
  for (std::size_t j = 0; j < 3; ++j)
    curves[j] = calibrationCurve(tendons[j], file + ": tendons[" + std::to_string(j) + "]");
  return curves;
}

}  // namespace stylet
