#include "simulation/multibody/tendon_route.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace stylet {
namespace {

TEST(TendonRoute, StraightTendonPullsItsEndsTogetherWithTheTension) {
  TendonRouteForces out;
  computeTendonRouteForces({{0, 0, 0}, {0, 0, 5}, {0, 0, 10}}, 2.0, 0.0, out);
  EXPECT_DOUBLE_EQ(out.length_mm, 10.0);
  EXPECT_NEAR((out.force_N[0] - Eigen::Vector3d(0, 0, 2)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(out.force_N[1].norm(), 0.0, 1e-12);
  EXPECT_NEAR((out.force_N[2] - Eigen::Vector3d(0, 0, -2)).norm(), 0.0, 1e-12);
}

TEST(TendonRoute, ForcesAreMinusTheGradientOfTensionTimesLength) {
  const std::vector<Eigen::Vector3d> via = {{0, 0.6, 0}, {0.1, 0.6, 4}, {0.3, 0.5, 6}, {0.8, 0.4, 10}};
  TendonRouteForces out, moved;
  computeTendonRouteForces(via, 3.0, 0.0, out);
  const double h = 1e-6;
  for (std::size_t k = 0; k < via.size(); ++k) {
    for (int axis = 0; axis < 3; ++axis) {
      auto shifted = via;
      shifted[k](axis) += h;
      computeTendonRouteForces(shifted, 3.0, 0.0, moved);
      EXPECT_NEAR(out.force_N[k](axis), -3.0 * (moved.length_mm - out.length_mm) / h, 1e-5);
    }
  }
}

TEST(TendonRoute, CapstanFrictionLowersTheTensionPastEachTurn) {
  // Two 90 degree turns: the distal tension is tau exp(-mu pi).
  TendonRouteForces out;
  computeTendonRouteForces({{0, 0, 0}, {0, 0, 1}, {1, 0, 1}, {1, 0, 0}}, 4.0, 0.2, out);
  EXPECT_NEAR(out.distal_tension_N, 4.0 * std::exp(-0.2 * M_PI), 1e-12);
  EXPECT_NEAR(out.force_N[3].norm(), out.distal_tension_N, 1e-12);
}

TEST(TendonRoute, ReleasedTendonGainsTensionPastEachTurn) {
  // The capstan equation's other branch: sliding back, friction holds the distal end, T exp(+mu alpha).
  TendonRouteForces pulled, released;
  const std::vector<Eigen::Vector3d> route = {{0, 0, 0}, {0, 0, 1}, {1, 0, 1}, {1, 0, 0}};
  computeTendonRouteForces(route, 4.0, 0.2, pulled, 1.0);
  computeTendonRouteForces(route, 4.0, 0.2, released, -1.0);
  EXPECT_NEAR(released.distal_tension_N, 4.0 * std::exp(0.2 * M_PI), 1e-12);
  EXPECT_NEAR(released.distal_tension_N * pulled.distal_tension_N, 16.0, 1e-12);
}

}  // namespace
}  // namespace stylet
