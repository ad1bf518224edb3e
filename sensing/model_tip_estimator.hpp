#pragma once
/// @file
/// A tip estimate for the controller from the paper's geometric model (Kheradmand et al., eqs. 1-7) and a
/// sensor's readings: an extended Kalman filter on the tip state (position, direction) whose prediction is
/// the model under the commands the host applied, updated by each new reading at the time it was acquired
/// (a camera's reading is 33-66 ms old) and carried forward to now. The model predicts a 50 ms step of the
/// multibody plant to a few micrometres, a camera's reading is noisy to some 0.04 mm: docs/sensing.md.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "simulation/tip_sensor.hpp"

namespace stylet {

struct TipEstimatorSettings {
  std::string type = "none";          ///< none: the sensor's readings as they are; model: the estimate
  double position_noise_mm = 0.03;    ///< a reading's tip position error, standard deviation per axis
  double direction_noise_rad = 0.05;  ///< a reading's direction error, standard deviation per axis
  double model_position_noise_mm_per_sqrt_s = 0.01;     ///< the model's position error, growth per sqrt(s)
  double model_direction_noise_rad_per_sqrt_s = 0.002;  ///< the model's direction error, growth per sqrt(s)
  double added_latency_s = 0.0;  ///< age of the readings beyond what the sensor reports

  /// Its `estimator` keys (apps/scenario/settings_keys.hpp); defaults are the initialisers above.
  template <typename Keys>
  static void declareKeys(Keys& k) {
    using S = TipEstimatorSettings;
    k.choice(
        "type", &S::type, {"none", "model"},
        "What the controller is given: none: the sensor's readings; model: the tip estimated by a Kalman "
        "filter whose prediction is the geometric model under the commands applied, updated by each new "
        "reading at the time it was acquired (docs/sensing.md).");
    k.number("position_noise_mm", &S::position_noise_mm, "mm",
             "With type model: a reading's tip position error, standard deviation per axis.")
        .above(0);
    k.number("direction_noise_rad", &S::direction_noise_rad, "rad",
             "With type model: a reading's tip direction error, standard deviation per axis.")
        .above(0);
    k.number("model_position_noise_mm_per_sqrt_s", &S::model_position_noise_mm_per_sqrt_s, "mm/sqrt(s)",
             "With type model: how fast the model's predicted tip position drifts from the plant's "
             "(standard deviation after 1 s without readings).")
        .above(0)
        .atMost(100);
    k.number("model_direction_noise_rad_per_sqrt_s", &S::model_direction_noise_rad_per_sqrt_s, "rad/sqrt(s)",
             "With type model: the same for the tip direction.")
        .above(0)
        .atMost(10);
    k.number("added_latency_s", &S::added_latency_s, "s",
             "With type model: how much older the readings are than the sensor says (e.g. a bench "
             "whose firmware predates stylet 0.17 and does not report its tracker's latency).")
        .atLeast(0)
        .atMost(1);
  }
};

/// Wraps a sensor. Invalid readings stay invalid (the host holds the last estimate and counts the loss); a
/// valid reading that is not new (no camera frame this period) gives the prediction. Throws
/// std::invalid_argument for settings out of range.
class ModelTipEstimator final : public TipSensor {
 public:
  ModelTipEstimator(std::unique_ptr<TipSensor> sensor, const TipEstimatorSettings& settings);
  void reset() override;
  bool needsShape() const override { return sensor_->needsShape(); }
  SensorReading observe(const Measurement& truth, const PlantShape& shape, double time_s) override;
  void commandApplied(const Command& command, double time_s) override;

 private:
  struct Estimate {
    TipState state;
    Matrix6d covariance;
    double time_s;  ///< when the newest reading taken into it was acquired
  };
  /// `state` at from_s carried to to_s under the commands held meanwhile (none before the first); with a
  /// covariance, that too (the model's Jacobians and its noise).
  TipState propagate(TipState state, double from_s, double to_s, Matrix6d* covariance = nullptr) const;
  void update(const Measurement& reading, double acquired_s);

  struct HeldCommand {
    double from_s;
    VirtualInput input;
  };
  std::unique_ptr<TipSensor> sensor_;
  TipEstimatorSettings settings_;
  std::vector<HeldCommand> commands_;  ///< oldest first, back to the estimate's time
  std::optional<Estimate> estimate_;
  std::optional<double> last_acquired_s_;  ///< when the last reading used was acquired
};

}  // namespace stylet
