#include "simulation/multibody/multibody_plant.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace stylet {
namespace {

// Inserts depth_mm at 20 mm/s with constant tensions and returns the sampled tip path (every 5 mm).
std::vector<Eigen::Vector3d> insert(const Eigen::Vector3d& tensions_N, double depth_mm,
                                    MultibodyPlantSettings settings = {}) {
  MultibodyPlant plant(settings);
  Command command;
  command.virtual_input << 20.0, 0.0, 0.0;
  command.tendon_tensions_N = tensions_N;
  std::vector<Eigen::Vector3d> path{plant.readMeasurement().tip_position_mm};
  for (double travelled = 0.0; travelled < depth_mm - 1e-9; travelled += 5.0) {
    plant.writeCommand(command);
    plant.advance(0.25);
    path.push_back(plant.readMeasurement().tip_position_mm);
  }
  return path;
}

double lateral(const Eigen::Vector3d& p) { return std::hypot(p.x(), p.y()); }

TEST(MultibodyPlant, NoTensionInsertsStraight) {
  const auto path = insert(Eigen::Vector3d::Zero(), 80.0);
  EXPECT_LT(lateral(path.back()), 1e-9);
  EXPECT_NEAR(path.back().z(), 80.0, 1e-6);
}

TEST(MultibodyPlant, TissueForceVanishesAlongAStraightChannel) {
  // With nothing bending it, every station sits on its straight channel: no spring pulls, nothing bends.
  MultibodyPlant plant(MultibodyPlantSettings{});
  Command command;
  command.virtual_input << 20.0, 0.0, 0.0;
  plant.writeCommand(command);
  plant.advance(2.0);
  PlantShape shape;
  ASSERT_TRUE(plant.readShape(shape));
  for (const auto& point : shape.centerline_mm) EXPECT_LT(std::hypot(point.x(), point.y()), 1e-12);
  EXPECT_NEAR((plant.readMeasurement().tip_direction - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
}

TEST(MultibodyPlant, InsertionForceIsFrictionAlongTheInsertedLengthPlusCutting) {
  MultibodyPlantSettings settings;
  MultibodyPlant plant(settings);
  Command command;
  command.virtual_input << 20.0, 0.0, 0.0;
  plant.writeCommand(command);
  plant.advance(2.0);  // 40 mm: 85 mm inserted with the pre-inserted 45 mm
  const double expected = settings.tissue.cutting_force_N + settings.tissue.axial_friction_N_per_mm * 85.0;
  EXPECT_NEAR(plant.stylet().insertionForce(), expected, 1e-3 * expected);
  const Measurement measured = plant.readMeasurement();  // what a host sees, as a bench load cell would give
  EXPECT_TRUE(measured.has_insertion_force);
  EXPECT_DOUBLE_EQ(measured.insertion_force_N, plant.stylet().insertionForce());
}

TEST(MultibodyPlant, TensionedTipStaysPutWhenTheStageStopsOrBacksOff) {
  // Uncut tissue around the tip end holds it at rest and just behind the front: no jump when the stage stops
  // (a controller dithering around zero speed would otherwise make the tip chatter).
  MultibodyPlant plant(MultibodyPlantSettings{});
  Command command;
  command.virtual_input << 20.0, 0.0, 0.0;
  command.tendon_tensions_N << 0.0, 7.0, 7.0;
  plant.writeCommand(command);
  plant.advance(3.0);
  const Eigen::Vector3d moving = plant.readMeasurement().tip_position_mm;
  command.virtual_input(0) = 0.0;
  plant.writeCommand(command);
  plant.advance(0.05);
  const Eigen::Vector3d stopped = plant.readMeasurement().tip_position_mm;
  EXPECT_LT((stopped - moving).norm(), 1e-3);
  command.virtual_input(0) = -0.4;
  plant.writeCommand(command);
  plant.advance(0.05);
  const Eigen::Vector3d backed_off = plant.readMeasurement().tip_position_mm;
  EXPECT_LT((backed_off - stopped).norm(), 0.05);
}

TEST(MultibodyPlant, EqualTensionsInsertStraight) {
  const auto path = insert(Eigen::Vector3d::Constant(4.0), 80.0);
  EXPECT_LT(lateral(path.back()), 1e-6);
}

TEST(MultibodyPlant, OneTendonBendsThePathTowardItInItsPlane) {
  // Tendon 0 bends like the mapping's tendon 0: curvature (1, 0), i.e. the tip turns toward +y.
  const auto path = insert(Eigen::Vector3d(4.0, 0, 0), 100.0);
  EXPECT_GT(path.back().y(), 3.0);
  // In the plane to the solver's accuracy: its 1e-8 rad angle tolerance at levers of ~100 mm is 1e-6 mm.
  for (const auto& p : path) EXPECT_LT(std::abs(p.x()), 1e-6);
}

TEST(MultibodyPlant, CurvatureGrowsWithTension) {
  double previous = 0.0;
  for (double tension : {1.0, 3.0, 5.0, 7.0}) {
    const double offset = lateral(insert(Eigen::Vector3d(0, 0, tension), 80.0).back());
    EXPECT_GT(offset, previous * 1.2) << tension << " N";
    previous = offset;
  }
}

// Gimbal (X-Y-Z Euler) joint angles make the joint energy isotropic only to second order in the angles, so
// paths in different directions agree to ~1e-4 mm over 80 mm (three orders below any figure we report).
constexpr double kAnisotropyToleranceMm = 1e-3;

TEST(MultibodyPlant, RotatingTheTendonPatternBy120DegreesRotatesThePath) {
  const auto on_tendon_0 = insert(Eigen::Vector3d(5.0, 0, 0), 80.0);
  const auto on_tendon_1 = insert(Eigen::Vector3d(0, 5.0, 0), 80.0);
  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(2.0 * std::numbers::pi / 3.0, Eigen::Vector3d::UnitZ()).matrix();
  for (std::size_t i = 0; i < on_tendon_0.size(); ++i)
    EXPECT_NEAR((rotation * on_tendon_0[i] - on_tendon_1[i]).norm(), 0.0, kAnisotropyToleranceMm) << i;
}

TEST(MultibodyPlant, ShortConvergenceCheckOnTheIncrement) {
  MultibodyPlantSettings fine;
  fine.solver.max_increment_mm = 0.25;
  const Eigen::Vector3d tensions(6.0, 0, 0);
  const double change = (insert(tensions, 60.0).back() - insert(tensions, 60.0, fine).back()).norm();
  EXPECT_LT(change, 0.05);
}

TEST(MultibodyPlant, ResultsAreDeterministic) {
  const Eigen::Vector3d tensions(2.0, 0.5, 3.0);
  EXPECT_EQ(insert(tensions, 40.0).back(), insert(tensions, 40.0).back());
}

TEST(MultibodyPlant, ChannelOffsetAndFrictionWeakenOneTendon) {
  const double nominal = lateral(insert(Eigen::Vector3d(5.0, 0, 0), 80.0).back());
  MultibodyPlantSettings offset;
  offset.geometry.tendon_radius_mm(0) = 0.45;
  EXPECT_LT(lateral(insert(Eigen::Vector3d(5.0, 0, 0), 80.0, offset).back()), 0.9 * nominal);
  MultibodyPlantSettings friction;
  friction.geometry.tendon_friction_coefficient(0) = 0.5;
  EXPECT_LT(lateral(insert(Eigen::Vector3d(5.0, 0, 0), 80.0, friction).back()), nominal);
  // The other tendons are untouched.
  const auto other = insert(Eigen::Vector3d(0, 5.0, 0), 80.0, offset).back();
  EXPECT_NEAR(lateral(other), nominal, kAnisotropyToleranceMm);
}

TEST(MultibodyPlant, WritesNothingToStdout) {
  testing::internal::CaptureStdout();
  insert(Eigen::Vector3d(3.0, 0, 0), 10.0);
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
}

TEST(MultibodyPlant, MeasuresStageTensionsAndTwist) {
  MultibodyPlant plant(MultibodyPlantSettings{});
  Command command;
  command.virtual_input << 10.0, 0.0, 0.0;
  command.tendon_tensions_N << 1.0, -2.0, 3.0;
  plant.writeCommand(command);
  plant.advance(1.0);
  const Measurement m = plant.readMeasurement();
  EXPECT_NEAR(m.stage_position_mm, 10.0, 1e-12);
  EXPECT_EQ(m.tendon_tensions_N, Eigen::Vector3d(1.0, 0.0, 3.0));  // tendons only pull
  EXPECT_NEAR(m.tip_direction.norm(), 1.0, 1e-12);
  EXPECT_EQ(plant.articulatedTwist().size(), 8u);
}

TEST(MultibodyPlant, ShapeHoldsEveryLinkDiskAndTendonRoute) {
  MultibodyPlant plant(MultibodyPlantSettings{});
  Command command;
  command.virtual_input << 20.0, 0.0, 0.0;
  command.tendon_tensions_N << 5.0, 0.0, 0.0;
  plant.writeCommand(command);
  plant.advance(2.0);
  PlantShape shape;
  ASSERT_TRUE(plant.readShape(shape));
  ASSERT_EQ(shape.centerline_mm.size(), 33u);  // 32 joints and the tip
  EXPECT_LT((shape.centerline_mm.back() - plant.readMeasurement().tip_position_mm).norm(), 1e-9);
  int links = 0, disks = 0;
  for (const ShapeBody& body : shape.bodies) (body.kind == ShapeBody::Kind::link ? links : disks)++;
  EXPECT_EQ(links, 32);
  EXPECT_EQ(disks, 16);  // two per articulated link
  // The tip link's frame ends at the tip.
  const ShapeBody& tip_link = shape.bodies[shape.bodies.size() - 3];
  ASSERT_EQ(tip_link.kind, ShapeBody::Kind::link);
  EXPECT_LT((tip_link.position_mm + tip_link.orientation * Eigen::Vector3d(0, 0, tip_link.length_mm) -
             shape.centerline_mm.back())
                .norm(),
            1e-9);
  ASSERT_EQ(shape.tendons_mm.size(), 3u);
  for (const auto& route : shape.tendons_mm) {
    ASSERT_EQ(route.size(), 65u);  // the base and two holes per link
    // The last routing hole sits at the tendon radius from the tip link's axis.
    const Eigen::Vector3d local = tip_link.orientation.inverse() * (route.back() - tip_link.position_mm);
    EXPECT_NEAR(std::hypot(local.x(), local.y()), 0.6, 1e-9);
  }
}

TEST(MultibodyPlant, RejectsNonPhysicalParametersAndCommands) {
  MultibodyPlantSettings bad;
  bad.tissue.young_modulus_N_mm2 = -1.0;
  EXPECT_THROW(MultibodyPlant{bad}, std::invalid_argument);
  MultibodyPlant plant(MultibodyPlantSettings{});
  Command command;
  command.tendon_tensions_N(1) = std::nan("");
  EXPECT_THROW(plant.writeCommand(command), PlantError);
}

TEST(MultibodyPlant, StopsWithAnErrorWhenFullyInserted) {
  MultibodyPlant plant(MultibodyPlantSettings{});
  Command command;
  command.virtual_input << 100.0, 0.0, 0.0;
  plant.writeCommand(command);
  EXPECT_THROW(plant.advance(3.0), PlantError);
}

}  // namespace
}  // namespace stylet
