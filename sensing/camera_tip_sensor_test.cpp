#include "sensing/camera_tip_sensor.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace stylet {
namespace {

// A needle inserted along +z from the template, bending toward +y (and +x for the side camera), at time t.
PlantShape insertedNeedle(double depth_mm) {
  PlantShape shape;
  shape.centerline_radius_mm = 0.65;
  for (int i = 0; i <= 60; ++i) {
    const double s = depth_mm * i / 60.0;
    shape.centerline_mm.emplace_back(1.5e-3 * s * s / 2.0, 2.0e-3 * s * s / 2.0, s);
  }
  return shape;
}

CameraSensorSettings settings(int views, int window_px, double noise) {
  CameraSensorSettings s;
  s.views = views;
  s.frame_rate_hz = 20.0;
  s.latency_frames = 0;
  s.tracking_window_px = window_px;
  s.pixel_noise_std = noise;
  return s;
}

// Steps a sensor through an insertion (with a pull back that leaves the window) and returns its readings.
std::vector<SensorReading> readings(const CameraSensorSettings& s) {
  const auto sensor = makeCameraTipSensor(s);
  sensor->reset();
  std::vector<SensorReading> out;
  for (int step = 0; step < 40; ++step) {
    const double depth = step == 25 ? 60.0 : 80.0 + 2.0 * step;  // step 25: 70 mm back, out of the window
    out.push_back(sensor->observe(Measurement{}, insertedNeedle(depth), 0.05 * (step + 1)));
  }
  return out;
}

// The window computes the pixels the whole frame would (render, track): without noise, a sensor tracking in
// windows reads what one tracking whole frames reads, to the last digit, also after the tip left its window.
TEST(CameraTipSensor, TrackingInAWindowReadsWhatTheWholeFrameReads) {
  for (const int views : {1, 2}) {
    const std::vector<SensorReading> windowed = readings(settings(views, 128, 0.0));
    const std::vector<SensorReading> whole = readings(settings(views, 0, 0.0));
    ASSERT_EQ(windowed.size(), whole.size());
    for (std::size_t i = 0; i < whole.size(); ++i) {
      ASSERT_TRUE(whole[i].valid) << "view(s) " << views << " step " << i << ": " << whole[i].status;
      ASSERT_TRUE(windowed[i].valid) << "view(s) " << views << " step " << i << ": " << windowed[i].status;
      EXPECT_EQ(windowed[i].measurement.tip_position_mm, whole[i].measurement.tip_position_mm) << i;
      EXPECT_EQ(windowed[i].measurement.tip_direction, whole[i].measurement.tip_direction) << i;
    }
  }
}

// With noise the windowed frames are still a function of the seed: equal seeds, equal readings; and the
// tracked tip stays within a tenth of a millimetre of the one the whole noisy frames give.
TEST(CameraTipSensor, WindowedNoisyFramesAreRepeatableAndAsAccurate) {
  const std::vector<SensorReading> a = readings(settings(2, 128, 2.0)), b = readings(settings(2, 128, 2.0));
  const std::vector<SensorReading> whole = readings(settings(2, 0, 2.0));
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_TRUE(a[i].valid && whole[i].valid) << i;
    EXPECT_EQ(a[i].measurement.tip_position_mm, b[i].measurement.tip_position_mm) << i;
    EXPECT_LT((a[i].measurement.tip_position_mm - whole[i].measurement.tip_position_mm).norm(), 0.1) << i;
  }
}

}  // namespace
}  // namespace stylet
