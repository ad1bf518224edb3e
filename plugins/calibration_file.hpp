#pragma once
/// @file
/// The calibration file (format: stylet-calibration/1), read and written in one place: per tendon either the
/// linear coefficient c of kappa = c tau, or samples of a curvature-tension curve.
///
///     format: stylet-calibration/1
///     tendons:
///       - curvature_per_tension_per_mm_N: 3.9e-4          # linear
///       - {tension_N: [0, 3, 7], curvature_per_mm: [0, 0.0012, 0.0026]}  # a curve through samples

#include <array>
#include <string>

#include "controller/tendon_curvature_curve.hpp"
#include "plugins/config_error.hpp"

namespace stylet {

/// Reads a calibration file. Throws ConfigError naming the file, line, column and entry.
std::array<TendonCurvatureCurve, 3> readCalibrationFile(const std::string& file);

/// One tendon's line of a written file: its linear coefficient and a comment after it ("" for none).
struct CalibrationFileTendon {
  double curvature_per_tension_per_mm_N = 0.0;
  std::string comment;
};

/// The text of a calibration file of linear coefficients, `header` as its first (comment) line.
std::string calibrationFileText(const std::string& header,
                                const std::array<CalibrationFileTendon, 3>& tendons);

}  // namespace stylet
