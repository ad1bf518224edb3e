#include "sensing/gaussian_tip_sensor.hpp"

#include <gtest/gtest.h>

#include "sensing/ideal_tip_sensor.hpp"

namespace stylet {
namespace {

TEST(TipSensor, IdealPassesTheTruthThroughWithoutDelay) {
  IdealTipSensor ideal;
  Measurement truth;
  truth.tip_position_mm << 1, 2, 3;
  const SensorReading r = ideal.observe(truth, PlantShape{}, 0.0);
  EXPECT_EQ(r.measurement.tip_position_mm, truth.tip_position_mm);
  EXPECT_TRUE(r.valid);
  EXPECT_EQ(r.latency_s, 0.0);
  EXPECT_FALSE(ideal.needsShape());
}

TEST(GaussianTipSensor, NoiseIsSeededAndResettable) {
  Measurement truth;
  truth.tip_position_mm << 1, 2, 3;
  const GaussianSensorSettings noisy{0.5, 0.01, 42};
  GaussianTipSensor a(noisy), b(noisy);
  const PlantShape none;
  const Measurement ma = a.observe(truth, none, 0.0).measurement,
                    mb = b.observe(truth, none, 0.0).measurement;
  EXPECT_EQ(ma.tip_position_mm, mb.tip_position_mm);
  EXPECT_NE(ma.tip_position_mm, truth.tip_position_mm);
  EXPECT_NEAR(ma.tip_direction.norm(), 1.0, 1e-12);
  a.reset();
  EXPECT_EQ(a.observe(truth, none, 0.0).measurement.tip_position_mm, ma.tip_position_mm);
  EXPECT_THROW(GaussianTipSensor(GaussianSensorSettings{-1.0, 0.0, 1}), std::invalid_argument);
}

TEST(GaussianTipSensor, ADropoutGivesNoReadingForItsDurationOnly) {
  GaussianSensorSettings settings;
  settings.dropout_start_s = 1.0;
  settings.dropout_duration_s = 0.25;
  GaussianTipSensor sensor(settings);
  const Measurement truth;
  const PlantShape none;
  EXPECT_TRUE(sensor.observe(truth, none, 0.95).valid);
  EXPECT_FALSE(sensor.observe(truth, none, 1.0).valid);
  EXPECT_STREQ(sensor.observe(truth, none, 1.2).status, "dropout");
  EXPECT_TRUE(sensor.observe(truth, none, 1.25).valid);
}

}  // namespace
}  // namespace stylet
