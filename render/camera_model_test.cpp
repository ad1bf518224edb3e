#include "render/camera_model.hpp"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <random>

namespace stylet {
namespace {

Camera webcam() {
  Camera camera;
  camera.intrinsics = CameraIntrinsics::fromHorizontalFov(640, 480, 1.0);
  camera.intrinsics.cx_px = 322.3;
  camera.intrinsics.cy_px = 236.1;
  camera.intrinsics.fy_px = camera.intrinsics.fx_px * 1.01;
  camera.intrinsics.distortion = {-0.21, 0.08, 0.0012, -0.0008, -0.01};
  camera.pose = CameraPose::lookAt({220, 10, 100}, {0, 0, 105}, {0, 1, 0});
  return camera;
}

TEST(CameraModel, ProjectsAsOpenCvProjectPoints) {
  const Camera camera = webcam();
  std::mt19937 generator(3);
  std::uniform_real_distribution<double> y(-60, 60), z(-10, 230), x(-20, 20);
  std::vector<cv::Point3d> points;
  for (int i = 0; i < 200; ++i) points.emplace_back(x(generator), y(generator), z(generator));
  const CameraIntrinsics& k = camera.intrinsics;
  const cv::Matx33d matrix(k.fx_px, 0, k.cx_px, 0, k.fy_px, k.cy_px, 0, 0, 1);
  cv::Matx33d rotation;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) rotation(r, c) = camera.pose.rotation(r, c);
  cv::Vec3d rvec,
      tvec(camera.pose.translation_mm.x(), camera.pose.translation_mm.y(), camera.pose.translation_mm.z());
  cv::Rodrigues(rotation, rvec);
  std::vector<cv::Point2d> expected;
  cv::projectPoints(points, rvec, tvec, matrix, std::vector<double>(k.distortion.begin(), k.distortion.end()),
                    expected);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto pixel = camera.project({points[i].x, points[i].y, points[i].z});
    ASSERT_TRUE(pixel);
    EXPECT_NEAR(pixel->x(), expected[i].x, 1e-7);
    EXPECT_NEAR(pixel->y(), expected[i].y, 1e-7);
  }
}

TEST(CameraModel, RayThroughProjectionPassesThroughThePoint) {
  const Camera camera = webcam();
  const Eigen::Vector3d point(0, 31.0, 150.0);
  const auto pixel = camera.project(point);
  ASSERT_TRUE(pixel);
  const Eigen::Vector3d ray = camera.rayDirection(*pixel);
  const Eigen::Vector3d to_point = (point - camera.pose.centerMm()).normalized();
  EXPECT_LT((ray - to_point).norm(), 1e-10);
  const auto on_plane =
      intersectPixelWithPlane(camera, *pixel, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX());
  ASSERT_TRUE(on_plane);
  EXPECT_LT((*on_plane - point).norm(), 1e-8);
}

TEST(CameraModel, LookAtPutsTheTargetAtThePrincipalPointAndUpUp) {
  Camera camera = webcam();
  camera.intrinsics.distortion = {0, 0, 0, 0, 0};
  const auto center = camera.project({0, 0, 105});
  ASSERT_TRUE(center);
  EXPECT_NEAR(center->x(), camera.intrinsics.cx_px, 1e-9);
  EXPECT_NEAR(center->y(), camera.intrinsics.cy_px, 1e-9);
  const auto above = camera.project({0, 10, 105});
  EXPECT_LT(above->y(), center->y());           // +y (up) appears higher in the image
  EXPECT_FALSE(camera.project({400, 0, 105}));  // behind the camera
}

TEST(CameraModel, ProblemsAreNamed) {
  Camera camera = webcam();
  EXPECT_FALSE(cameraProblem(camera));
  camera.intrinsics.fx_px = -1;
  EXPECT_NE(cameraProblem(camera)->find("focal"), std::string::npos);
  camera = webcam();
  camera.pose.rotation(0, 0) = 2.0;
  EXPECT_NE(cameraProblem(camera)->find("rotation"), std::string::npos);
  camera = webcam();
  camera.intrinsics.width_px = 4;
  EXPECT_NE(cameraProblem(camera)->find("size"), std::string::npos);
}

}  // namespace
}  // namespace stylet
