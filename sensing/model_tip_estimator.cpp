#include "sensing/model_tip_estimator.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace stylet {
namespace {

constexpr std::size_t kMaxHeldCommands = 4096;

bool positiveFinite(double value) { return value > 0.0 && std::isfinite(value); }

// The covariance of a reading: position then direction, independent per axis.
Matrix6d readingCovariance(const TipEstimatorSettings& s) {
  Vector6d variances;
  variances << Eigen::Vector3d::Constant(s.position_noise_mm * s.position_noise_mm),
      Eigen::Vector3d::Constant(s.direction_noise_rad * s.direction_noise_rad);
  return variances.asDiagonal();
}

}  // namespace

ModelTipEstimator::ModelTipEstimator(std::unique_ptr<TipSensor> sensor, const TipEstimatorSettings& settings)
    : sensor_(std::move(sensor)), settings_(settings) {
  if (!sensor_) throw std::invalid_argument("tip estimator: no sensor");
  if (!positiveFinite(settings.position_noise_mm) || !positiveFinite(settings.direction_noise_rad) ||
      !positiveFinite(settings.model_position_noise_mm_per_sqrt_s) ||
      !positiveFinite(settings.model_direction_noise_rad_per_sqrt_s))
    throw std::invalid_argument("tip estimator: noise levels must be finite and > 0");
  if (!(settings.added_latency_s >= 0.0 && std::isfinite(settings.added_latency_s)))
    throw std::invalid_argument("tip estimator: added_latency_s must be finite and >= 0");
}

void ModelTipEstimator::reset() {
  sensor_->reset();
  commands_.clear();
  estimate_.reset();
  last_acquired_s_.reset();
}

void ModelTipEstimator::commandApplied(const Command& command, double time_s) {
  while (!commands_.empty() && commands_.back().from_s >= time_s) commands_.pop_back();  // replaced
  commands_.push_back({time_s, command.virtual_input});
  // Without new readings the history would grow for the whole run: a reading older than the oldest command
  // kept is carried with that command (kMaxHeldCommands periods is minutes at the shipped rates).
  if (commands_.size() > kMaxHeldCommands)
    commands_.erase(commands_.begin(), commands_.end() - static_cast<long>(kMaxHeldCommands));
}

TipState ModelTipEstimator::propagate(TipState state, double from_s, double to_s,
                                      Matrix6d* covariance) const {
  Vector6d drift;  // variance added per second
  drift << Eigen::Vector3d::Constant(std::pow(settings_.model_position_noise_mm_per_sqrt_s, 2)),
      Eigen::Vector3d::Constant(std::pow(settings_.model_direction_noise_rad_per_sqrt_s, 2));
  double t = from_s;
  for (std::size_t i = 0; i <= commands_.size() && t < to_s; ++i) {
    // Segment i: held from commands_[i-1] (nothing before the first) until commands_[i] takes over.
    const double segment_end = i < commands_.size() ? std::min(commands_[i].from_s, to_s) : to_s;
    if (segment_end <= t) continue;
    const VirtualInput input = i == 0 ? VirtualInput::Zero() : commands_[i - 1].input;
    const double duration_s = segment_end - t;
    if (covariance) {
      const TipStepLinearization step = linearizeTipStep(state, input, duration_s, Discretization::exact);
      state = step.next_state;
      *covariance = step.wrt_state * *covariance * step.wrt_state.transpose();
      covariance->diagonal() += duration_s * drift;
    } else {
      state = stepTipState(state, input, duration_s, Discretization::exact);
    }
    t = segment_end;
  }
  return state;
}

void ModelTipEstimator::update(const Measurement& reading, double acquired_s) {
  const TipState measured = reading.tipState();
  if (!estimate_) {
    estimate_ = Estimate{measured, readingCovariance(settings_), acquired_s};
    return;
  }
  Estimate& e = *estimate_;
  // Readings arrive in order of acquisition; one older than the estimate is taken as of the estimate's time.
  if (acquired_s > e.time_s) {
    e.state = propagate(e.state, e.time_s, acquired_s, &e.covariance);
    e.time_s = acquired_s;
  }
  // The reading measures the whole state: H = I, gain K = P (P + R)^-1.
  const Matrix6d innovation_covariance = e.covariance + readingCovariance(settings_);
  const Matrix6d gain = innovation_covariance.ldlt().solve(e.covariance).transpose();
  e.state += gain * (measured - e.state);
  e.state.tail<3>().normalize();
  e.covariance = (Matrix6d::Identity() - gain) * e.covariance;
  e.covariance = 0.5 * (e.covariance + e.covariance.transpose()).eval();
  // Commands before the estimate's time are no longer needed (keep the one held at it).
  const auto held = std::upper_bound(commands_.begin(), commands_.end(), e.time_s,
                                     [](double t, const HeldCommand& c) { return t < c.from_s; });
  if (held != commands_.begin()) commands_.erase(commands_.begin(), std::prev(held));
}

SensorReading ModelTipEstimator::observe(const Measurement& truth, const PlantShape& shape, double time_s) {
  SensorReading reading = sensor_->observe(truth, shape, time_s);
  const double acquired_s = time_s - reading.latency_s - settings_.added_latency_s;
  // A device repeats its latest tip in every state until the tracker's next frame: a reading acquired no
  // later than the last one used is that frame again, not a new measurement.
  const bool repeated = last_acquired_s_ && acquired_s <= *last_acquired_s_ + 1e-6;
  if (reading.valid && reading.fresh && !repeated) {
    update(reading.measurement, acquired_s);
    last_acquired_s_ = acquired_s;
  }
  if (!reading.valid || !estimate_) return reading;
  const TipState now = propagate(estimate_->state, estimate_->time_s, time_s);
  reading.measurement.tip_position_mm = tipPosition(now);
  reading.measurement.tip_direction = tipDirection(now).normalized();
  reading.latency_s = 0.0;  // an estimate of the tip now
  reading.measurement.tip_age_s = 0.0;
  if (reading.acquired_truth_mm) reading.acquired_truth_mm = truth.tip_position_mm;
  return reading;
}

}  // namespace stylet
