#include "simulation/multibody/quasi_static_stylet.hpp"

#include <gtest/gtest.h>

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
  EXPECT_EQ(stylet.statistics().increments, 120);  // two per step: none was subdivided
  EXPECT_EQ(stylet.statistics().finite_difference_jacobians, 0);
}

}  // namespace
}  // namespace stylet
