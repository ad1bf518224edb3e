#include "tracking/camera_calibration_procedure.hpp"

#include <gtest/gtest.h>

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

TEST(CameraCalibration, TooFewBoardsIsAClearError) {
  RgbImage blank;
  blank.resize(640, 480);
  try {
    calibrateFromImages("top", {blank, blank}, blank, {}, {});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("found in 0 of 2 views"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace stylet
