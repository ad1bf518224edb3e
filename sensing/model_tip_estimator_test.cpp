#include "sensing/model_tip_estimator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <random>
#include <stdexcept>

namespace stylet {
namespace {

constexpr double kStepS = 0.05;

// Reports the truth of `delay_steps` steps ago, saying it is `reported_latency_s` old, with optional
// Gaussian noise on the position; every `fresh_every` steps a new reading, else the last one held.
class DelayedTruthSensor final : public TipSensor {
 public:
  DelayedTruthSensor(int delay_steps, double reported_latency_s, double noise_mm = 0.0, int fresh_every = 1)
      : delay_steps_(delay_steps),
        reported_latency_s_(reported_latency_s),
        noise_mm_(noise_mm),
        fresh_every_(fresh_every) {}
  void reset() override {
    past_.clear();
    calls_ = held_steps_ = 0;
    generator_.seed(3);
  }
  SensorReading observe(const Measurement& truth, const PlantShape&, double) override {
    past_.push_back(truth);
    if (static_cast<int>(past_.size()) > delay_steps_ + 1) past_.pop_front();
    SensorReading reading;
    reading.fresh = calls_++ % fresh_every_ == 0;
    if (reading.fresh) {
      last_ = past_.front();
      for (int j = 0; j < 3; ++j) last_.tip_position_mm(j) += noise_mm_ * normal_(generator_);
    }
    reading.measurement = last_;
    reading.latency_s = reported_latency_s_;
    if (reading.fresh) {
      held_steps_ = 0;
    } else if (repeats_as_device_does) {
      // As a bench does: its latest tip in every state, marked new, older by the time since it came.
      reading.fresh = true;
      reading.latency_s += ++held_steps_ * kStepS;
    }
    reading.acquired_truth_mm = past_.front().tip_position_mm;
    reading.valid = valid;
    return reading;
  }
  bool valid = true;
  bool repeats_as_device_does = false;

 private:
  int delay_steps_;
  double reported_latency_s_, noise_mm_;
  int fresh_every_;
  std::deque<Measurement> past_;
  Measurement last_;
  int calls_ = 0, held_steps_ = 0;
  std::mt19937_64 generator_{3};
  std::normal_distribution<double> normal_{0.0, 1.0};
};

// The geometric model as the plant, inserting at 20 mm/s while it bends; each step the estimator is asked
// for the tip and told the command. Returns the estimate's position error at each step [mm].
std::vector<double> estimateErrors(TipSensor& sensor, int steps) {
  TipState truth = makeTipState(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
  sensor.reset();
  std::vector<double> errors;
  for (int k = 0; k < steps; ++k) {
    const double t = k * kStepS;
    Measurement measured;
    measured.time_s = t;
    measured.tip_position_mm = tipPosition(truth);
    measured.tip_direction = tipDirection(truth);
    const SensorReading reading = sensor.observe(measured, PlantShape{}, t);
    errors.push_back((reading.measurement.tip_position_mm - tipPosition(truth)).norm());
    Command command;
    command.virtual_input = VirtualInput(20.0, 0.05 * std::sin(0.5 * t), -0.03);
    sensor.commandApplied(command, t);
    truth = stepTipState(truth, command.virtual_input, kStepS, Discretization::exact);
  }
  return errors;
}

double rms(const std::vector<double>& values, std::size_t from) {
  double sum = 0.0;
  for (std::size_t i = from; i < values.size(); ++i) sum += values[i] * values[i];
  return std::sqrt(sum / static_cast<double>(values.size() - from));
}

TipEstimatorSettings modelEstimator() {
  TipEstimatorSettings settings;
  settings.type = "model";
  return settings;
}

TEST(ModelTipEstimator, AReadingTwoStepsOldIsCarriedForwardToTheTipNow) {
  DelayedTruthSensor late(2, 2 * kStepS);
  const std::vector<double> as_read = estimateErrors(late, 100);
  EXPECT_NEAR(as_read.back(), 2.0, 0.01);  // 0.1 s behind at 20 mm/s
  ModelTipEstimator estimator(std::make_unique<DelayedTruthSensor>(2, 2 * kStepS), modelEstimator());
  const std::vector<double> estimated = estimateErrors(estimator, 100);
  for (std::size_t k = 3; k < estimated.size(); ++k) EXPECT_LT(estimated[k], 1e-9) << k;
}

TEST(ModelTipEstimator, ALatencyTheSensorDoesNotReportIsAddedFromTheSettings) {
  TipEstimatorSettings settings = modelEstimator();
  settings.added_latency_s = 3 * kStepS;
  ModelTipEstimator estimator(std::make_unique<DelayedTruthSensor>(3, 0.0), settings);
  const std::vector<double> estimated = estimateErrors(estimator, 60);
  for (std::size_t k = 4; k < estimated.size(); ++k) EXPECT_LT(estimated[k], 1e-9) << k;
}

TEST(ModelTipEstimator, NoiseOnTheReadingsIsMostlyFilteredOut) {
  constexpr double kNoiseMm = 0.03;
  DelayedTruthSensor noisy(0, 0.0, kNoiseMm);
  const double read_rms = rms(estimateErrors(noisy, 400), 50);
  EXPECT_NEAR(read_rms, kNoiseMm * std::sqrt(3.0), 0.01);
  ModelTipEstimator estimator(std::make_unique<DelayedTruthSensor>(0, 0.0, kNoiseMm), modelEstimator());
  const double estimated_rms = rms(estimateErrors(estimator, 400), 50);
  EXPECT_LT(estimated_rms, 0.5 * read_rms);
}

TEST(ModelTipEstimator, AHeldReadingGivesThePredictionAndAnInvalidOneStaysInvalid) {
  // A new reading every third step only: the steps between are predicted, exactly here (no noise).
  ModelTipEstimator estimator(std::make_unique<DelayedTruthSensor>(0, 0.0, 0.0, 3), modelEstimator());
  const std::vector<double> estimated = estimateErrors(estimator, 30);
  for (double error : estimated) EXPECT_LT(error, 1e-9);

  auto inner = std::make_unique<DelayedTruthSensor>(0, 0.0);
  DelayedTruthSensor* sensor = inner.get();
  ModelTipEstimator lossy(std::move(inner), modelEstimator());
  lossy.reset();
  Measurement truth;
  EXPECT_TRUE(lossy.observe(truth, PlantShape{}, 0.0).valid);
  sensor->valid = false;
  EXPECT_FALSE(lossy.observe(truth, PlantShape{}, kStepS).valid);
}

TEST(ModelTipEstimator, AFrameRepeatedWithItsGrowingAgeIsUsedOnce) {
  // A noisy reading every third step. Marked held, or repeated as new with its age growing (a bench's
  // STATEs between tracker frames): the same estimates, since the repeats carry the same acquisition time.
  ModelTipEstimator held(std::make_unique<DelayedTruthSensor>(1, kStepS, 0.03, 3), modelEstimator());
  auto inner = std::make_unique<DelayedTruthSensor>(1, kStepS, 0.03, 3);
  inner->repeats_as_device_does = true;
  ModelTipEstimator repeated(std::move(inner), modelEstimator());
  const std::vector<double> from_held = estimateErrors(held, 90),
                            from_repeated = estimateErrors(repeated, 90);
  ASSERT_EQ(from_held.size(), from_repeated.size());
  for (std::size_t k = 0; k < from_held.size(); ++k) EXPECT_NEAR(from_repeated[k], from_held[k], 1e-12) << k;
  EXPECT_GT(rms(from_held, 10), 0.0);  // noise there is, so a second use of a frame would show
}

TEST(ModelTipEstimator, AfterAResetTheFirstReadingIsTakenAsItIs) {
  ModelTipEstimator estimator(std::make_unique<DelayedTruthSensor>(0, 0.0), modelEstimator());
  estimateErrors(estimator, 20);
  estimator.reset();
  Measurement elsewhere;
  elsewhere.tip_position_mm = Eigen::Vector3d(5.0, -3.0, 40.0);
  const SensorReading reading = estimator.observe(elsewhere, PlantShape{}, 0.0);
  EXPECT_LT((reading.measurement.tip_position_mm - elsewhere.tip_position_mm).norm(), 1e-12);
}

TEST(ModelTipEstimator, SettingsOutOfRangeAreRefused) {
  TipEstimatorSettings settings = modelEstimator();
  settings.position_noise_mm = 0.0;
  EXPECT_THROW(ModelTipEstimator(std::make_unique<DelayedTruthSensor>(0, 0.0), settings),
               std::invalid_argument);
  settings = modelEstimator();
  settings.added_latency_s = -0.1;
  EXPECT_THROW(ModelTipEstimator(std::make_unique<DelayedTruthSensor>(0, 0.0), settings),
               std::invalid_argument);
  EXPECT_THROW(ModelTipEstimator(nullptr, modelEstimator()), std::invalid_argument);
}

}  // namespace
}  // namespace stylet
