#include "simulation/multibody/quasi_static_stylet.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace stylet {
namespace {

// The tangent Newton uses must be the derivative of the residual (central differences, relative to the
// tangent's largest entry, ~1e8 N mm/rad from the tip penalty's lever).
void expectExactTangent(QuasiStaticStylet& stylet, double travel_mm, double duration_s, const char* where) {
  const auto [difference, scale] = stylet.tangentDifference(travel_mm, duration_s);
  EXPECT_LT(difference, 1e-10 * scale) << where;
}

TEST(QuasiStaticStylet, TangentIsTheDerivativeOfTheResidualAtRestCuttingAndRetracting) {
  TissueParameters tissue;
  tissue.lateral_damping_N_s_per_mm2 = 0.02;  // the damping's terms too
  QuasiStaticStylet stylet(StyletGeometry{}, tissue, QuasiStaticSettings{});
  stylet.setTensions(Eigen::Vector3d(5.0, 1.0, 0.0));
  expectExactTangent(stylet, 0.0, 0.05, "at rest, tensioned");
  for (int k = 0; k < 30; ++k) stylet.advance(0.5, 0.025);
  expectExactTangent(stylet, 0.5, 0.025, "cutting");
  expectExactTangent(stylet, -0.3, 0.025, "retracting");
}

TEST(QuasiStaticStylet, TangentStaysExactWithCoulombFriction) {
  TissueParameters tissue;
  tissue.coulomb_friction_coefficient = 0.3;
  QuasiStaticStylet stylet(StyletGeometry{}, tissue, QuasiStaticSettings{});
  stylet.setTensions(Eigen::Vector3d(0.0, 6.0, 2.0));
  for (int k = 0; k < 30; ++k) stylet.advance(0.5, 0.025);
  expectExactTangent(stylet, 0.5, 0.025, "cutting with Coulomb friction");
  expectExactTangent(stylet, -0.3, 0.025, "retracting with Coulomb friction");
}

TEST(QuasiStaticStylet, CoulombFrictionGrowsWithTheNormalForce) {
  // The insertion force after 60 mm: Coulomb friction adds mu times the tissue springs' normal forces, so it
  // adds nothing to a straight insertion, something to a steered one, and twice as much at twice the mu.
  const auto insertionForce = [](double mu, double tension_N) {
    TissueParameters tissue;
    tissue.coulomb_friction_coefficient = mu;
    QuasiStaticStylet stylet(StyletGeometry{}, tissue, QuasiStaticSettings{});
    stylet.setTensions(Eigen::Vector3d(tension_N, 0.0, 0.0));
    for (int k = 0; k < 60; ++k) stylet.advance(1.0, 0.05);
    return stylet.insertionForce();
  };
  EXPECT_NEAR(insertionForce(0.3, 0.0), insertionForce(0.0, 0.0), 1e-9);
  const double added = insertionForce(0.3, 7.0) - insertionForce(0.0, 7.0);
  EXPECT_GT(added, 1e-3);
  EXPECT_NEAR(insertionForce(0.6, 7.0) - insertionForce(0.0, 7.0), 2.0 * added, 0.02 * added);
}

TEST(QuasiStaticStylet, DefaultInsertionNeedsNoFiniteDifferenceJacobianOrDenseFallback) {
  QuasiStaticStylet stylet(StyletGeometry{}, TissueParameters{}, QuasiStaticSettings{});
  stylet.setTensions(Eigen::Vector3d(7.0, 0.0, 0.0));
  for (int k = 0; k < 100; ++k) stylet.advance(1.0, 0.05);
  EXPECT_EQ(stylet.statistics().finite_difference_jacobians, 0);
  EXPECT_EQ(stylet.statistics().dense_tangent_factorizations, 0);
  EXPECT_GT(stylet.statistics().tangent_factorizations, 0);
  // Quadratic convergence: a few iterations per increment.
  EXPECT_LT(stylet.statistics().newton_iterations, 6 * stylet.statistics().increments);
}

TEST(QuasiStaticStylet, TensionSwingsConvergeWithoutHalvingTheStep) {
  // The closed loop's worst case: 7 N moving from one tendon pair to the other every 50 ms.
  QuasiStaticStylet stylet(StyletGeometry{}, TissueParameters{}, QuasiStaticSettings{});
  for (int k = 0; k < 60; ++k) {
    stylet.setTensions(k % 2 ? Eigen::Vector3d(0.0, 7.0, 7.0) : Eigen::Vector3d(7.0, 7.0, 0.0));
    stylet.advance(1.0, 0.05);
  }
  // Three per step, none subdivided: the bend in place at the new tensions, then two 0.5 mm increments.
  EXPECT_EQ(stylet.statistics().increments, 180);
  EXPECT_EQ(stylet.statistics().finite_difference_jacobians, 0);
}

}  // namespace
}  // namespace stylet

namespace stylet {
namespace {

// The articulated section's curvature [1/mm] under tension_N on tendon 0 with (almost) no tissue: the angle
// between successive articulated links' axes over the pitch, joints 2.. of the section (the first takes no
// tendon moment: the tendon leaves the shaft's axis there).
double freeSpaceCurvature(double tension_N, double bending_stiffness_N_mm2, double tendon_radius_mm,
                          bool junction_disk = false, int first_joint_offset = 1) {
  StyletGeometry geometry;
  geometry.junction_disk = junction_disk;
  geometry.articulated_bending_stiffness_N_mm2 = bending_stiffness_N_mm2;
  geometry.tendon_radius_mm = Eigen::Vector3d::Constant(tendon_radius_mm);
  TissueParameters tissue;
  tissue.young_modulus_N_mm2 = 1e-12;
  tissue.tip_lateral_stiffness_N_per_mm = 1e-12;
  tissue.axial_friction_N_per_mm = 0.0;
  tissue.cutting_force_N = 0.0;
  QuasiStaticStylet stylet(geometry, tissue, QuasiStaticSettings{});
  stylet.setTensions(Eigen::Vector3d(tension_N, 0.0, 0.0));
  stylet.advance(0.0, 0.0);
  const ChainKinematics& chain = stylet.chain();
  double curvature = 0.0;
  int joints = 0;
  for (int i = geometry.shaft_link_count + first_joint_offset; i < chain.linkCount(); ++i, ++joints) {
    const double angle =
        std::acos(std::clamp(chain.linkRotation(i - 1).col(2).dot(chain.linkRotation(i).col(2)), -1.0, 1.0));
    curvature += angle / geometry.articulated_pitch_mm;
  }
  return curvature / joints;
}

TEST(QuasiStaticStylet, FreeSpaceCurvatureIsTensionTimesRadiusOverBendingStiffness) {
  const double tension_N = 0.2, ei = 980.0, r = 0.6;
  EXPECT_NEAR(freeSpaceCurvature(tension_N, ei, r), tension_N * r / ei, 2e-3 * tension_N * r / ei);
  // Halving EI doubles it, doubling the radius doubles it.
  EXPECT_NEAR(freeSpaceCurvature(tension_N, ei / 2, r) / freeSpaceCurvature(tension_N, ei, r), 2.0, 4e-3);
  EXPECT_NEAR(freeSpaceCurvature(tension_N, ei, 2 * r) / freeSpaceCurvature(tension_N, ei, r), 2.0, 4e-3);
}

TEST(QuasiStaticStylet, AJunctionDiskGivesTheFirstArticulatedJointItsMoment) {
  // Without the disk the tendon leaves the axis after the first articulated joint: that joint's bend is
  // only what the others pass on; with it, the section bends as one (the first joint in series with half a
  // shaft link, 11 % more compliant, 1.4 % on the mean).
  const double tension_N = 0.2, ei = 980.0, r = 0.6;
  const double all_joints_with_disk = freeSpaceCurvature(tension_N, ei, r, true, 0);
  const double all_joints_without = freeSpaceCurvature(tension_N, ei, r, false, 0);
  const double others = freeSpaceCurvature(tension_N, ei, r, false, 1);
  EXPECT_LT(all_joints_without, 0.95 * others);                                      // the first joint lags
  EXPECT_NEAR(all_joints_with_disk, tension_N * r / ei, 0.02 * tension_N * r / ei);  // it does not
  EXPECT_NEAR(freeSpaceCurvature(tension_N, ei, r, true, 1), tension_N * r / ei, 2e-3 * tension_N * r / ei);
}

TEST(QuasiStaticStylet, CapstanHysteresisBendsMoreAfterReleasingThanAfterPulling) {
  // The same 4 N command reached by pulling from 0 and by releasing from 7 N, then 40 mm of insertion: with
  // friction following the sliding, the released tendon keeps more tension at the tip and steers more.
  const auto lateralTip = [](bool hysteresis, double from_N) {
    StyletGeometry geometry;
    geometry.tendon_friction_coefficient = Eigen::Vector3d::Constant(0.1);
    geometry.tendon_friction_hysteresis = hysteresis;
    QuasiStaticStylet stylet(geometry, TissueParameters{}, QuasiStaticSettings{});
    stylet.setTensions(Eigen::Vector3d(from_N, 0.0, 0.0));
    stylet.advance(0.0, 0.0);
    stylet.setTensions(Eigen::Vector3d(4.0, 0.0, 0.0));
    for (int k = 0; k < 40; ++k) stylet.advance(1.0, 0.05);
    return stylet.tipPosition().y();
  };
  const double pulled = lateralTip(true, 0.0), released = lateralTip(true, 7.0);
  EXPECT_GT(released, 1.05 * pulled);
  EXPECT_NEAR(lateralTip(false, 0.0), lateralTip(false, 7.0), 1e-9);  // without it: no memory
  EXPECT_NEAR(lateralTip(false, 0.0), pulled, 1e-9);                  // pulling is the old behaviour
}

}  // namespace
}  // namespace stylet

namespace stylet {
namespace {

// The shaft alone, as a uniform beam of 2.5 mm links (one short articulated link as stiff as the shaft: each
// articulated joint stands for a whole pitch of the section, an extra half pitch at the junction that a
// uniform beam does not have).
StyletGeometry uniformStylet() {
  StyletGeometry geometry;
  geometry.shaft_link_count = 104;
  geometry.shaft_link_length_mm = 2.5;
  geometry.articulated_link_count = 1;
  geometry.articulated_pitch_mm = 0.5;
  geometry.articulated_bending_stiffness_N_mm2 = geometry.shaft_bending_stiffness_N_mm2;
  geometry.articulated_torsion_stiffness_N_mm2 = geometry.shaft_torsion_stiffness_N_mm2;
  return geometry;
}

// Hetenyi's semi-infinite beam on an elastic (Winkler) foundation k [N/mm^2] with a lateral force P at its
// free end: y(0) = 2 P beta / k and the end's slope 2 P beta^2 / k, beta = (k / 4 EI)^(1/4). Here: the
// uniform stylet 200 mm deep in tissue (beta L = 10), 2.5 mm links against 1 / beta = 19.5 mm, nothing
// holding the tip.
TEST(QuasiStaticStylet, ShaftInTissueIsHetenyisBeamOnAnElasticFoundation) {
  const StyletGeometry geometry = uniformStylet();
  TissueParameters tissue;
  tissue.pre_inserted_depth_mm = 200.0;
  tissue.tip_lateral_stiffness_N_per_mm = 1e-12;
  QuasiStaticSettings settings;
  settings.samples_per_link = 4;
  QuasiStaticStylet stylet(geometry, tissue, settings);
  const double force_N = 0.01;
  stylet.setTipLoad(Eigen::Vector3d(0.0, force_N, 0.0));
  stylet.advance(0.0, 0.0);
  const double k = tissue.lateralStiffnessPerLength(), ei = geometry.shaft_bending_stiffness_N_mm2;
  const double beta = std::pow(k / (4.0 * ei), 0.25);
  const double deflection_mm = 2.0 * force_N * beta / k, slope = 2.0 * force_N * beta * beta / k;
  const double measured_mm = stylet.tipPosition().y();
  EXPECT_NEAR(measured_mm, deflection_mm, 0.01 * deflection_mm);
  EXPECT_NEAR(stylet.tipDirection().y(), slope, 0.02 * slope);
  // Linear in the load.
  stylet.setTipLoad(Eigen::Vector3d(0.0, 2.0 * force_N, 0.0));
  stylet.advance(0.0, 0.0);
  EXPECT_NEAR(stylet.tipPosition().y(), 2.0 * measured_mm, 1e-3 * measured_mm);
}

}  // namespace
}  // namespace stylet

namespace stylet {
namespace {

TissueParameters forceBalanceTissue(double factor_mm2) {
  TissueParameters tissue;
  tissue.tip_model = TipCutModel::force_balance;
  tissue.tip_off_axis_stiffness_factor_mm2 = factor_mm2;
  return tissue;
}

// The tip after inserting length_mm in increments of increment_mm at tension_N on tendon 0.
Eigen::Vector3d tipAfterInsertion(const TissueParameters& tissue, double tension_N, double length_mm,
                                  double increment_mm) {
  QuasiStaticSettings settings;
  settings.max_increment_mm = increment_mm;
  QuasiStaticStylet stylet(StyletGeometry{}, tissue, settings);
  stylet.setTensions(Eigen::Vector3d(tension_N, 0.0, 0.0));
  stylet.advance(length_mm, length_mm / 20.0);
  return stylet.tipPosition();
}

TEST(QuasiStaticStylet, TangentStaysExactWithTheTipForceBalance) {
  QuasiStaticStylet stylet(StyletGeometry{}, forceBalanceTissue(1.69), QuasiStaticSettings{});
  stylet.setTensions(Eigen::Vector3d(6.0, 0.0, 1.0));
  for (int k = 0; k < 30; ++k) stylet.advance(0.5, 0.025);
  expectExactTangent(stylet, 0.5, 0.025, "cutting with the tip force balance");
  expectExactTangent(stylet, 0.0, 0.025, "at rest with the tip force balance");
}

TEST(QuasiStaticStylet, TipForceBalanceTendsToTheCuttingLineAsTheTissueResistsOffAxisCutting) {
  const Eigen::Vector3d cutting_line = tipAfterInsertion(TissueParameters{}, 5.0, 40.0, 0.5);
  // The tendon bends the articulated section more than the tissue lets its tip turn: the tip pushes toward
  // the bend, and the less the tissue resists cutting off the tip's axis, the more the cut turns.
  double previous_y = cutting_line.y();
  for (const double factor : {3e3, 3e2, 3e1, 3e0}) {
    const Eigen::Vector3d tip = tipAfterInsertion(forceBalanceTissue(factor), 5.0, 40.0, 0.5);
    EXPECT_GT(tip.y(), previous_y + 1e-3) << factor;
    previous_y = tip.y();
  }
  // Toward the cutting line as 1 / stiffness.
  const double stiff = (tipAfterInsertion(forceBalanceTissue(3e3), 5.0, 40.0, 0.5) - cutting_line).norm();
  const double ten_times_softer =
      (tipAfterInsertion(forceBalanceTissue(3e2), 5.0, 40.0, 0.5) - cutting_line).norm();
  EXPECT_NEAR(ten_times_softer / stiff, 10.0, 2.0);
  // Stiffer than the penalty over an increment, the penalty's rigid limit takes over: the cutting line.
  EXPECT_LT((tipAfterInsertion(forceBalanceTissue(1e7), 5.0, 40.0, 0.5) - cutting_line).norm(), 1e-9);
  // Without tension or load nothing pushes the tip sideways: the cut stays straight.
  EXPECT_LT(tipAfterInsertion(forceBalanceTissue(1.69), 0.0, 40.0, 0.5).head<2>().norm(), 1e-9);
}

TEST(QuasiStaticStylet, TipForceBalancePathConvergesAsTheIncrementShrinks) {
  // The cut's angle off the tip's heading is force / stiffness whatever the increment (a rate form): the
  // path converges, at first order. A tip spring anchored per increment would shift the cut by the same
  // offset in every increment instead, and the path would grow with the number of increments.
  const TissueParameters tissue = forceBalanceTissue(1.69);
  const Eigen::Vector3d coarse = tipAfterInsertion(tissue, 5.0, 40.0, 0.5);
  const Eigen::Vector3d medium = tipAfterInsertion(tissue, 5.0, 40.0, 0.25);
  const Eigen::Vector3d fine = tipAfterInsertion(tissue, 5.0, 40.0, 0.125);
  const double first = (medium - coarse).norm(), second = (fine - medium).norm();
  EXPECT_GT(first, 1e-4);  // a measurable discretisation error, or the ratio below means nothing
  const double order = std::log2(first / second);
  EXPECT_GT(order, 0.7);
  EXPECT_LT(order, 2.5);
  EXPECT_LT(second, 0.05);
}

TEST(QuasiStaticStylet, TipForceBalanceSteersAtTheBeamOnAnElasticFoundationsSteadyCurvature) {
  // A uniform stylet deep in tissue, a constant lateral force P on its tip. In steady state the channel bends
  // at a constant curvature kappa and the stylet's offset from it, w(x) behind the tip, is Hetenyi's decaying
  // solution of EI w'''' + k w = 0 with w(0) = 0 (the tip is at the front it cuts), a moment-free tip
  // (w''(0) = -kappa) and the tip's shear EI w'''(0) = P - k_phi w'(0), w'(0) being the angle the tip cuts
  // off its heading. So w = B exp(-beta x) sin(beta x), B = P / (2 EI beta^3 + k_phi beta), and
  // kappa = 2 beta P / (2 EI beta^2 + k_phi): straight for the cutting line, P / (EI beta) for a free tip.
  const StyletGeometry geometry = uniformStylet();
  QuasiStaticSettings settings;
  settings.samples_per_link = 4;
  TissueParameters tissue = forceBalanceTissue(1.0);
  tissue.pre_inserted_depth_mm = 100.0;  // 5 / beta
  const double k = tissue.lateralStiffnessPerLength(), ei = geometry.shaft_bending_stiffness_N_mm2;
  const double beta = std::pow(k / (4.0 * ei), 0.25), load_N = 0.05;
  // k_phi from a hundredth to ten times the stylet's own share, 2 EI beta^2.
  for (const double share : {0.01, 1.0, 10.0}) {
    const double k_phi = share * 2.0 * ei * beta * beta;
    tissue.tip_off_axis_stiffness_factor_mm2 = k_phi / tissue.young_modulus_N_mm2;
    QuasiStaticStylet stylet(geometry, tissue, settings);
    stylet.setTipLoad(Eigen::Vector3d(0.0, load_N, 0.0));
    const auto pathAngle = [&] { return std::atan2(stylet.pathDirection().y(), stylet.pathDirection().z()); };
    stylet.advance(100.0, 5.0);  // to the steady state, 5 / beta on
    const double before = pathAngle();
    stylet.advance(40.0, 2.0);
    const double curvature = (pathAngle() - before) / 40.0;
    const double expected = 2.0 * beta * load_N / (2.0 * ei * beta * beta + k_phi);
    EXPECT_NEAR(curvature, expected, 0.01 * expected) << share;
  }
}

TEST(QuasiStaticStylet, TipForceBalanceTurnsTheCutTowardALateralTipLoad) {
  const auto sidewaysAfter20Mm = [](const TissueParameters& tissue, double load_N) {
    QuasiStaticStylet stylet(StyletGeometry{}, tissue, QuasiStaticSettings{});
    stylet.setTipLoad(Eigen::Vector3d(load_N, 0.0, 0.0));
    stylet.advance(20.0, 1.0);
    // The cut leaves the tip's heading toward the load.
    if (tissue.tip_model == TipCutModel::force_balance) {
      EXPECT_GT(std::copysign(1.0, load_N) * (stylet.pathDirection().x() - stylet.tipDirection().x()), 0.0);
    }
    return stylet.tipPosition().x();
  };
  const double pushed = sidewaysAfter20Mm(forceBalanceTissue(1.69), 0.02);
  EXPECT_GT(pushed, 0.05);
  EXPECT_NEAR(sidewaysAfter20Mm(forceBalanceTissue(1.69), -0.02), -pushed, 1e-9);               // symmetric
  EXPECT_NEAR(sidewaysAfter20Mm(forceBalanceTissue(1.69), 0.01), 0.5 * pushed, 0.02 * pushed);  // linear
  // The cutting line holds the tip against the same load (2000 N/mm): the cut hardly moves.
  EXPECT_LT(sidewaysAfter20Mm(TissueParameters{}, 0.02), 0.01 * pushed);
}

}  // namespace
}  // namespace stylet
