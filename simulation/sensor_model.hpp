#pragma once
/// @file
/// What the controller sees of the plant's measurement: ideal, or with Gaussian noise from a fixed seed.

#include <cstdint>
#include <random>

#include "simulation/run_types.hpp"

namespace stylet {

struct SensorSettings {
  double position_noise_std_mm = 0.0;    ///< per axis
  double direction_noise_std_rad = 0.0;  ///< per axis, direction renormalised afterwards
  std::uint64_t seed = 1;
};

class SensorModel final {
 public:
  /// Throws std::invalid_argument on negative or non-finite standard deviations.
  explicit SensorModel(const SensorSettings& settings);
  Measurement observe(const Measurement& truth);
  void reset() { generator_.seed(settings_.seed); }

 private:
  SensorSettings settings_;
  std::mt19937_64 generator_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace stylet
