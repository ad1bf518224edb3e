#include "simulation/sensor_model.hpp"

#include <gtest/gtest.h>

namespace stylet {
namespace {

TEST(SensorModel, IdealPassesThroughAndNoiseIsSeeded) {
  SensorModel ideal(SensorSettings{});
  Measurement truth;
  truth.tip_position_mm << 1, 2, 3;
  EXPECT_EQ(ideal.observe(truth).tip_position_mm, truth.tip_position_mm);
  SensorSettings noisy{0.5, 0.01, 42};
  SensorModel a(noisy), b(noisy);
  const Measurement ma = a.observe(truth), mb = b.observe(truth);
  EXPECT_EQ(ma.tip_position_mm, mb.tip_position_mm);
  EXPECT_NE(ma.tip_position_mm, truth.tip_position_mm);
  EXPECT_NEAR(ma.tip_direction.norm(), 1.0, 1e-12);
  a.reset();
  EXPECT_EQ(a.observe(truth).tip_position_mm, ma.tip_position_mm);
  EXPECT_THROW(SensorModel(SensorSettings{-1.0, 0.0, 1}), std::invalid_argument);
}

}  // namespace
}  // namespace stylet
