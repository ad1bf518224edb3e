#include "plugins/plugin_config.hpp"

#include <cmath>

#include "plugins/calibration_file.hpp"

namespace stylet {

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

}  // namespace stylet
