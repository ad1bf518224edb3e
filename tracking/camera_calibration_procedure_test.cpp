#include "tracking/camera_calibration_procedure.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "render/bench_cameras.hpp"
#include "render/osmesa_renderer.hpp"
#include "tracking/calibration_views.hpp"

namespace stylet {
namespace {

void expectRecovered(const Camera& truth) {
  const CameraCalibrationResult result = calibrateFromRenders(truth, {});
  const CameraIntrinsics& k = result.camera.intrinsics;
  const CameraIntrinsics& t = truth.intrinsics;
  EXPECT_GE(result.intrinsic.views, 12);
  EXPECT_LT(result.intrinsic.rms_reprojection_px, 0.2);
  EXPECT_NEAR(k.fx_px, t.fx_px, 0.005 * t.fx_px);
  EXPECT_NEAR(k.fy_px, t.fy_px, 0.005 * t.fy_px);
  EXPECT_NEAR(k.cx_px, t.cx_px, 2.0);
  EXPECT_NEAR(k.cy_px, t.cy_px, 2.0);
  EXPECT_NEAR(k.distortion[0], t.distortion[0], 0.01);
  EXPECT_LT((result.camera.pose.centerMm() - truth.pose.centerMm()).norm(), 1.5);
  // What matters for tracking: points of the motion plane reproject where the true camera sees them.
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(0, 0, 100), Eigen::Vector3d(0, 40, 200), Eigen::Vector3d(0, -30, 10)})
    EXPECT_LT((*result.camera.project(p) - *truth.project(p)).norm(), 0.3) << p.transpose();
}

TEST(CameraCalibration, RecoversTheTopCameraFromRenderedBoards) { expectRecovered(benchTopCamera()); }

TEST(CameraCalibration, RecoversTheSideCameraFromRenderedBoards) { expectRecovered(benchSideCamera()); }

TEST(CameraCalibration, RecoversAStronglyDistortedCamera) {
  Camera camera = benchTopCamera();
  camera.intrinsics.distortion = {-0.25, 0.09, 0.001, -0.0015, 0.0};
  camera.intrinsics.cx_px += 7.0;
  expectRecovered(camera);
}

TEST(CameraCalibration, FindsTheBoardInEitherOrientation) {
  const Camera camera = benchTopCamera();
  const CheckerboardSpec board;
  OsMesaRenderer renderer(camera);
  BoardPlacement placement = referencePlacement(camera, board);
  for (const bool flipped : {false, true}) {
    BoardPlacement p = placement;
    if (flipped) {  // the same board turned by 180 degrees in its plane
      p.first_corner_mm += (board.inner_columns - 1) * board.square_mm * p.u_axis +
                           (board.inner_rows - 1) * board.square_mm * p.v_axis;
      p.u_axis = -p.u_axis;
      p.v_axis = -p.v_axis;
    }
    RgbImage image;
    renderer.render(checkerboardScene(board, p), image);
    const auto corners = findCheckerboard(image, board);
    ASSERT_TRUE(corners);
    EXPECT_LT(((*corners)[0] - *camera.project(p.first_corner_mm)).norm(), 0.5) << flipped;
  }
}

RgbImage blankImage(int width, int height) {
  RgbImage blank;
  blank.resize(width, height);
  return blank;
}

TEST(CameraCalibration, TooFewBoardsIsAClearError) {
  try {
    calibrateFromImages(
        "top", 2, [](int) { return blankImage(640, 480); }, [] { return blankImage(640, 480); }, {}, {});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("found in 0 of 2 views"), std::string::npos) << e.what();
  }
}

TEST(CameraCalibration, AViewOfAnotherSizeIsNamed) {
  try {
    calibrateFromImages(
        "top", 3, [](int i) { return blankImage(i == 2 ? 320 : 640, 480); },
        [] { return blankImage(640, 480); }, {}, {});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("view 3 is 320x480 px, the first 640x480"), std::string::npos)
        << e.what();
  }
}

// Views are asked for one at a time, so a source that throws (an interruption, a bad file) ends the
// procedure before the next view is read.
TEST(CameraCalibration, ASourceThatThrowsEndsTheProcedureBetweenViews) {
  std::vector<int> asked;
  const auto view = [&](int i) {
    asked.push_back(i);
    if (i == 1) throw std::runtime_error("interrupted");
    return blankImage(64, 48);
  };
  EXPECT_THROW(calibrateFromImages("top", 5, view, [] { return blankImage(64, 48); }, {}, {}),
               std::runtime_error);
  EXPECT_EQ(asked, (std::vector<int>{0, 1}));
}

}  // namespace
}  // namespace stylet
