#include "simulation/reference_trajectory.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>

namespace stylet {
namespace {

// Curvature of the path at time t by central differences.
double curvatureAt(const ReferenceTrajectory& r, double t, double h = 1e-3) {
  const Eigen::Vector3d a = r.positionAt(t - h), b = r.positionAt(t), c = r.positionAt(t + h);
  const Eigen::Vector3d d1 = (c - a) / (2 * h), d2 = (c - 2 * b + a) / (h * h);
  return d1.cross(d2).norm() / std::pow(d1.norm(), 3);
}

TEST(ReferenceTrajectory, HelixStartsTangentToZWithConstantCurvature) {
  ReferenceSpec spec;
  spec.type = ReferenceType::helix;
  spec.radius_mm = 2.5;
  spec.pitch_mm = 250.0;
  spec.speed_mm_per_s = 20.0;
  const ReferenceTrajectory helix(spec);
  EXPECT_LT(helix.positionAt(0.0).norm(), 1e-12);
  const Eigen::Vector3d tangent = (helix.positionAt(1e-6) - helix.positionAt(0.0)).normalized();
  EXPECT_NEAR(tangent.z(), 1.0, 1e-9);
  const double c = 250.0 / (2 * M_PI), expected = 2.5 / (2.5 * 2.5 + c * c);
  for (double t : {0.5, 3.0, 7.0, 10.0}) EXPECT_NEAR(curvatureAt(helix, t), expected, 1e-6 * expected + 1e-8);
  EXPECT_NEAR((helix.positionAt(1.0) - helix.positionAt(0.0)).norm(), 20.0, 0.01);  // speed along the path
}

TEST(ReferenceTrajectory, ArcIsTangentAtTheStartHasConstantCurvatureAndEndsAtTheTarget) {
  ReferenceSpec spec;
  spec.type = ReferenceType::arc;
  spec.start_mm = Eigen::Vector3d(1, 2, 3);
  spec.target_mm = Eigen::Vector3d(1, 27, 183);  // 25 mm sideways, 180 mm ahead
  spec.speed_mm_per_s = 20.0;
  const ReferenceTrajectory arc(spec);
  EXPECT_NEAR((arc.positionAt(0.0) - spec.start_mm).norm(), 0.0, 1e-12);
  const Eigen::Vector3d tangent = (arc.positionAt(1e-6) - arc.positionAt(0.0)).normalized();
  EXPECT_NEAR(tangent.z(), 1.0, 1e-6);
  const double expected = 2 * 25.0 / (25.0 * 25.0 + 180.0 * 180.0);
  for (double t : {1.0, 4.0, 8.0}) EXPECT_NEAR(curvatureAt(arc, t), expected, 1e-6);
  EXPECT_NEAR((arc.positionAt(1.0) - arc.positionAt(0.0)).norm(), 20.0, 0.01);
  EXPECT_NEAR((arc.positionAt(100.0) - spec.target_mm).norm(), 0.0, 1e-9);  // held at the target
  spec.target_mm = Eigen::Vector3d(1, 2, -10);
  EXPECT_THROW(ReferenceTrajectory{spec}, std::invalid_argument);  // behind the start
}

TEST(ReferenceTrajectory, SinusoidStartsStraightAndTangent) {
  ReferenceSpec spec;
  spec.type = ReferenceType::sinusoid;
  spec.straight_depth_mm = 40.0;
  const ReferenceTrajectory wave(spec);
  EXPECT_LT((wave.positionAt(1.0) - Eigen::Vector3d(0, 0, 20)).norm(), 1e-12);
  EXPECT_NEAR(wave.positionAt(2.0 + 6.0).x(), 2.0 * (1 - std::cos(2 * M_PI * 120 / 240)), 1e-12);
}

TEST(ReferenceTrajectory, PolylineTravelsAtSpeedAndHoldsItsEnd) {
  ReferenceSpec spec;
  spec.type = ReferenceType::polyline;
  spec.waypoints_mm = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, 10), Eigen::Vector3d(10, 0, 10)};
  spec.speed_mm_per_s = 10.0;
  const ReferenceTrajectory line(spec);
  EXPECT_LT((line.positionAt(1.5) - Eigen::Vector3d(5, 0, 10)).norm(), 1e-12);
  EXPECT_LT((line.positionAt(10.0) - Eigen::Vector3d(10, 0, 10)).norm(), 1e-12);
}

TEST(ReferenceTrajectory, EndTimeFreezesTheReference) {
  ReferenceSpec spec;
  spec.type = ReferenceType::line;
  spec.end_time_s = 2.0;
  const ReferenceTrajectory line(spec);
  EXPECT_EQ(line.positionAt(5.0), line.positionAt(2.0));
  Eigen::Matrix3Xd preview(3, 3);
  line.sample(1.9, 0.1, preview);
  EXPECT_EQ(preview.col(1), preview.col(2));
}

TEST(ReferenceTrajectory, RejectsImpossibleSpecs) {
  ReferenceSpec spec;
  spec.type = ReferenceType::polyline;
  spec.waypoints_mm = {Eigen::Vector3d::Zero()};
  EXPECT_THROW(ReferenceTrajectory{spec}, std::invalid_argument);
  spec.type = ReferenceType::helix;
  spec.pitch_mm = 0.0;
  EXPECT_THROW(ReferenceTrajectory{spec}, std::invalid_argument);
}

TEST(ReferenceTrajectory, CsvWaypointsNameTheBadLine) {
  const auto file = std::filesystem::temp_directory_path() / "stylet_waypoints_test.csv";
  std::ofstream(file) << "time_s,x_mm,y_mm,z_mm\n0,0,0,0\n1,0,0,10\n0.5,0,0,20\n";
  std::vector<double> times;
  std::vector<Eigen::Vector3d> points;
  try {
    readWaypointsCsv(file.string(), times, points);
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), file.string() + ":4: time_s must increase");
  }
  std::ofstream(file) << "0,0,0,0\n2,0,0,10\n";
  readWaypointsCsv(file.string(), times, points);
  ReferenceSpec spec;
  spec.type = ReferenceType::waypoints_csv;
  spec.times_s = times;
  spec.points_mm = points;
  EXPECT_NEAR(ReferenceTrajectory(spec).positionAt(1.0).z(), 5.0, 1e-12);
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace stylet
