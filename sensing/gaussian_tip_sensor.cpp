#include "sensing/gaussian_tip_sensor.hpp"

#include <cmath>
#include <stdexcept>

namespace stylet {

GaussianTipSensor::GaussianTipSensor(const GaussianSensorSettings& settings)
    : settings_(settings), generator_(settings.seed) {
  auto valid = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (!valid(settings_.position_noise_std_mm) || !valid(settings_.direction_noise_std_rad)) {
    throw std::invalid_argument("sensor noise standard deviations must be finite and >= 0");
  }
}

SensorReading GaussianTipSensor::observe(const Measurement& truth, const PlantShape&, double time_s) {
  Measurement seen = truth;
  const double since_dropout_s = time_s - settings_.dropout_start_s;
  if (since_dropout_s >= 0.0 && since_dropout_s < settings_.dropout_duration_s)
    return {seen, truth.tip_age_s, false, "dropout", false, truth.tip_position_mm};
  if (settings_.position_noise_std_mm > 0.0) {
    for (int i = 0; i < 3; ++i)
      seen.tip_position_mm(i) += settings_.position_noise_std_mm * normal_(generator_);
  }
  if (settings_.direction_noise_std_rad > 0.0) {
    for (int i = 0; i < 3; ++i)
      seen.tip_direction(i) += settings_.direction_noise_std_rad * normal_(generator_);
    seen.tip_direction.normalize();
  }
  return {seen, truth.tip_age_s, true, "gaussian", true, truth.tip_position_mm};
}

}  // namespace stylet
