#include "simulation/sensor_model.hpp"

#include <cmath>
#include <stdexcept>

namespace stylet {

SensorModel::SensorModel(const SensorSettings& settings) : settings_(settings), generator_(settings.seed) {
  auto valid = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (!valid(settings_.position_noise_std_mm) || !valid(settings_.direction_noise_std_rad)) {
    throw std::invalid_argument("sensor noise standard deviations must be finite and >= 0");
  }
}

Measurement SensorModel::observe(const Measurement& truth) {
  Measurement seen = truth;
  if (settings_.position_noise_std_mm > 0.0) {
    for (int i = 0; i < 3; ++i)
      seen.tip_position_mm(i) += settings_.position_noise_std_mm * normal_(generator_);
  }
  if (settings_.direction_noise_std_rad > 0.0) {
    for (int i = 0; i < 3; ++i)
      seen.tip_direction(i) += settings_.direction_noise_std_rad * normal_(generator_);
    seen.tip_direction.normalize();
  }
  return seen;
}

}  // namespace stylet
