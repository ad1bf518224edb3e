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
double freeSpaceCurvature(double tension_N, double bending_stiffness_N_mm2, double tendon_radius_mm) {
  StyletGeometry geometry;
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
  for (int i = geometry.shaft_link_count + 1; i < chain.linkCount(); ++i, ++joints) {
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

}  // namespace
}  // namespace stylet
