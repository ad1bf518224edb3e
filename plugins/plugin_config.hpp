#pragma once
/// @file
/// Reading a plugin's YAML configuration text (what create() receives) and calibration files.
/// Every reader throws ConfigError naming the key path and what was expected.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <stdexcept>
#include <string>

#include "controller/tension_mapping.hpp"

namespace stylet {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

YAML::Node parseConfigText(const char* text);

double readNumber(const YAML::Node& parent, const std::string& key, const std::string& path);
int readInteger(const YAML::Node& parent, const std::string& key, const std::string& path);
std::string readString(const YAML::Node& parent, const std::string& key, const std::string& path);
Eigen::Vector3d readVector3(const YAML::Node& parent, const std::string& key, const std::string& path);
/// One number (for all three) or a list of three.
Eigen::Vector3d readNumberOrVector3(const YAML::Node& parent, const std::string& key,
                                    const std::string& path);

/// The `mapping` section: curvature_per_tension_per_mm_N (one number or three), tendon_angle_offset_rad,
/// max_tension_N, calibration_file (empty for none; its curves replace the coefficients).
TensionMappingParameters readTensionMapping(const YAML::Node& mapping, const std::string& path);

/// A calibration file (format: stylet-calibration/1). Throws ConfigError naming the file.
std::array<TendonCurvatureCurve, 3> readCalibrationFile(const std::string& file);

}  // namespace stylet
