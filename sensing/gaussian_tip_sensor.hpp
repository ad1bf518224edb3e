#pragma once
/// @file
/// A tip sensor that adds Gaussian noise from a fixed seed to the true tip position and direction.

#include <cstdint>
#include <limits>
#include <random>

#include "simulation/tip_sensor.hpp"

namespace stylet {

struct GaussianSensorSettings {
  double position_noise_std_mm = 0.0;    ///< per axis
  double direction_noise_std_rad = 0.0;  ///< per axis, direction renormalised afterwards
  std::uint64_t seed = 1;
  /// A sensor outage: no reading from dropout_start_s for dropout_duration_s (the host holds the last one).
  double dropout_start_s = std::numeric_limits<double>::infinity();
  double dropout_duration_s = 0.0;

  /// Its `sensor` keys (apps/scenario/settings_keys.hpp); defaults are the initialisers above.
  template <typename Keys>
  static void declareKeys(Keys& k) {
    using S = GaussianSensorSettings;
    k.number("position_noise_std_mm", &S::position_noise_std_mm, "mm", "Per-axis position noise.").atLeast(0);
    k.number("direction_noise_std_rad", &S::direction_noise_std_rad, "rad", "Per-axis direction noise.")
        .atLeast(0);
    k.integer("seed", &S::seed, "", "Random seed; equal seeds give equal runs.").atLeast(0);
    k.number("dropout_start_s", &S::dropout_start_s, "s",
             "Start of an outage with no reading (the host holds the last one); .inf: none.")
        .atLeast(0);
    k.number("dropout_duration_s", &S::dropout_duration_s, "s", "Length of that outage.").atLeast(0);
  }
};

class GaussianTipSensor final : public TipSensor {
 public:
  /// Throws std::invalid_argument on negative or non-finite standard deviations.
  explicit GaussianTipSensor(const GaussianSensorSettings& settings);
  void reset() override { generator_.seed(settings_.seed); }
  SensorReading observe(const Measurement& truth, const PlantShape& shape, double time_s) override;

 private:
  GaussianSensorSettings settings_;
  std::mt19937_64 generator_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace stylet
