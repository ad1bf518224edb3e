#include "tracking/tip_tracker.hpp"

#include <gtest/gtest.h>

#include "render/frame_effects.hpp"
#include "tracking/tip_localization.hpp"
#include "tracking/tracking_test_scene.hpp"

namespace stylet {
namespace {

using testing::arcNeedle;
using testing::benchScene;

class TipTrackerTest : public ::testing::Test {
 protected:
  Camera camera_ = benchTopCamera();
  OsMesaRenderer renderer_{camera_};
  TipTracker tracker_;
  RgbImage frame_;
  // Far behind the needle's base: left of the image, along the insertion (+z runs left to right).
  Eigen::Vector2d entry() const {
    return *camera_.project(Eigen::Vector3d::Zero()) - Eigen::Vector2d(5000, 0);
  }

  TipObservation trackScene(const Scene& scene) {
    renderer_.render(scene, frame_);
    return tracker_.track(frame_, entry());
  }
  // Tracks a needle and returns the located tip's error against the true tip (mm).
  double planarError(const std::vector<Eigen::Vector3d>& needle) {
    const TipObservation observation = trackScene(benchScene({needle}));
    EXPECT_TRUE(observation.found()) << trackStatusName(observation.status);
    const auto tip = locateTipOnPlane(camera_, observation, {}, 0.65);
    if (!tip) return 1e9;
    const Eigen::Vector3d true_direction = (needle.back() - needle[needle.size() - 2]).normalized();
    EXPECT_LT(std::acos(std::min(1.0, tip->direction.dot(true_direction))), 0.03);
    return (tip->position_mm - needle.back()).norm();
  }
};

// 0.12 mm is 0.3 px of the bench webcam (0.38 mm/px on the motion plane).
TEST_F(TipTrackerTest, FindsStraightAndBentTipsToAThirdOfAPixel) {
  for (const double kappa : {0.0, 2.6e-3, -2.6e-3, 1.2e-3})
    for (const double length : {40.0, 120.0, 190.0})
      EXPECT_LT(planarError(arcNeedle(kappa, length)), 0.12) << "kappa " << kappa << " length " << length;
}

// In a window around the tip the tracker finds the tip the whole frame gives, to the last digit; a window
// whose edge comes too close to the tip says so instead of refining a cut needle.
TEST_F(TipTrackerTest, AWindowAroundTheTipFindsTheTipOfTheWholeFrame) {
  for (const double kappa : {0.0, 2.6e-3, -2.6e-3}) {
    const TipObservation whole = trackScene(benchScene({arcNeedle(kappa, 150.0)}));
    ASSERT_TRUE(whole.found());
    const ImageRegion window{static_cast<int>(whole.tip_px.x()) - 64, static_cast<int>(whole.tip_px.y()) - 64,
                             128, 128};
    const TipObservation windowed = tracker_.track(frame_, entry(), &window);
    ASSERT_TRUE(windowed.found()) << trackStatusName(windowed.status);
    EXPECT_EQ(windowed.tip_px, whole.tip_px);
    EXPECT_EQ(windowed.axis, whole.axis);
    const ImageRegion short_of_it{static_cast<int>(whole.tip_px.x()) - 120,
                                  static_cast<int>(whole.tip_px.y()) - 64, 136,
                                  128};  // ends 16 px past the tip
    EXPECT_EQ(tracker_.track(frame_, entry(), &short_of_it).status, TrackStatus::tip_outside_window);
  }
}

TEST_F(TipTrackerTest, FindsATipNearTheImageBorder) {
  // 222 mm of insertion put the tip about 12 px from the right edge.
  const auto needle = arcNeedle(0.0, 222.0);
  const auto pixel = camera_.project(needle.back());
  ASSERT_GT(pixel->x(), 620.0);
  EXPECT_LT(planarError(needle), 0.15);
}

TEST_F(TipTrackerTest, FindsThePartlyHiddenNeedlesTip) {
  const auto needle = arcNeedle(2.0e-3, 170.0);
  Scene scene = benchScene({needle});
  // An opaque strip in front of the middle of the needle cuts it in two.
  scene.boxes.push_back({{30, 0, 90}, {1, 40, 6}, Eigen::Quaterniond::Identity(), {0.8f, 0.8f, 0.78f, 1.0f}});
  const TipObservation observation = trackScene(scene);
  ASSERT_TRUE(observation.found()) << trackStatusName(observation.status);
  const auto tip = locateTipOnPlane(camera_, observation, {}, 0.65);
  ASSERT_TRUE(tip);
  EXPECT_LT((tip->position_mm - needle.back()).norm(), 0.1);
}

TEST_F(TipTrackerTest, ToleratesNoiseAndBlur) {
  PixelNoise noise(3.0, 5);
  FrameAverager averager;
  RgbImage sub_frame;
  // The tip moves 150 -> 152 mm during the exposure: the blurred tip is the mean position, 151 mm.
  averager.begin(camera_.intrinsics.width_px, camera_.intrinsics.height_px);
  for (int i = 0; i < 5; ++i) {
    renderer_.render(benchScene({arcNeedle(1.5e-3, 150.0 + 0.5 * i)}), sub_frame);
    averager.add(sub_frame);
  }
  averager.finish(frame_);
  noise.apply(frame_);
  const TipObservation observation = tracker_.track(frame_, entry());
  ASSERT_TRUE(observation.found()) << trackStatusName(observation.status);
  const auto tip = locateTipOnPlane(camera_, observation, {}, 0.65);
  ASSERT_TRUE(tip);
  EXPECT_LT((tip->position_mm - arcNeedle(1.5e-3, 151.0).back()).norm(), 0.2);
}

TEST_F(TipTrackerTest, SaysLostInsteadOfGuessing) {
  EXPECT_EQ(trackScene(benchScene({})).status, TrackStatus::no_needle);
  EXPECT_EQ(trackScene(benchScene({arcNeedle(0.0, 250.0)})).status, TrackStatus::tip_outside_image);
  // Two needles side by side: which is ours?
  auto second = arcNeedle(0.0, 150.0);
  for (auto& p : second) p.y() += 30.0;
  EXPECT_EQ(trackScene(benchScene({arcNeedle(0.0, 150.0), second})).status, TrackStatus::several_candidates);
}

TEST_F(TipTrackerTest, TwoViewsTriangulateA3dTip) {
  const Camera side = benchSideCamera();
  OsMesaRenderer side_renderer(side);
  TipTracker side_tracker;
  RgbImage side_frame;
  for (const double out_of_plane : {-6.0, 0.0, 4.0}) {
    const auto needle = arcNeedle(2.0e-3, 160.0, out_of_plane);
    const Scene scene = benchScene({needle});
    renderer_.render(scene, frame_);
    side_renderer.render(scene, side_frame);
    const TipObservation top = tracker_.track(frame_, entry());
    const TipObservation from_side =
        side_tracker.track(side_frame, *side.project(Eigen::Vector3d::Zero()) - Eigen::Vector2d(5000, 0));
    ASSERT_TRUE(top.found() && from_side.found())
        << trackStatusName(top.status) << " / " << trackStatusName(from_side.status);
    const auto tip = triangulateTip(camera_, top, side, from_side, 0.65);
    ASSERT_TRUE(tip);
    EXPECT_LT((tip->position_mm - needle.back()).norm(), 0.15) << out_of_plane;
    const Eigen::Vector3d true_direction = (needle.back() - needle[needle.size() - 2]).normalized();
    EXPECT_LT(std::acos(std::min(1.0, tip->direction.dot(true_direction))), 0.03);
  }
}

TEST(TipTrackerSettings, BadSettingsAreRefused) {
  TrackerSettings settings;
  settings.threshold = 300;
  EXPECT_THROW(TipTracker{settings}, std::invalid_argument);
  settings = {};
  settings.axis_length_px = 2;
  EXPECT_THROW(TipTracker{settings}, std::invalid_argument);
}

}  // namespace
}  // namespace stylet
