#include "simulation/multibody/chain_force_derivatives.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "simulation/multibody/chain_loads.hpp"

namespace stylet {
namespace {

// Forces of every kind the stylet uses: a spring between points on two links (either order), a spring to a
// fixed world point, and a force along a direction carried by another link. The assembled dQ/dq (these
// dependences plus the loads' geometric stiffness) must be the finite-difference change of Q.
struct TestForces {
  ChainKinematics chain{std::vector<double>{10, 10, 10, 5, 5, 5}};
  Eigen::VectorXd generalized(const Eigen::VectorXd& q, ChainForceDerivatives* derivatives,
                              ChainLoads* loads_out) {
    chain.setConfiguration(-4.0, q);
    ChainLoads loads(chain.linkCount());
    const Eigen::Matrix3d spring = Eigen::Vector3d(2.0, 3.0, 0.5).asDiagonal();
    const auto couple = [&](int a, const Eigen::Vector3d& sa, int b, const Eigen::Vector3d& sb) {
      const Eigen::Vector3d pa = chain.stationPosition(a, sa), pb = chain.stationPosition(b, sb);
      loads.add(a, pa, spring * (pb - pa));
      loads.add(b, pb, -spring * (pb - pa));
      if (!derivatives) return;
      derivatives->addPositionDependence(a, pa, b, pb, spring);
      derivatives->addPositionDependence(a, pa, a, pa, -spring);
      derivatives->addPositionDependence(b, pb, b, pb, -spring);
      derivatives->addPositionDependence(b, pb, a, pa, spring);
    };
    couple(0, {0.6, 0, 10}, 1, {0.6, 0, 0});
    couple(2, {0, 0.6, 8}, 4, {0.3, 0.3, 1});
    const Eigen::Vector3d anchor(1.0, -2.0, 30.0);
    const Eigen::Vector3d p3 = chain.stationPosition(3, {0.2, 0.1, 2.5});
    loads.add(3, p3, 4.0 * (anchor - p3));
    if (derivatives) derivatives->addPositionDependence(3, p3, 3, p3, -4.0 * Eigen::Matrix3d::Identity());
    // A force on link 1 along the last link's axis, and one on the last link along link 2's axis.
    const Eigen::Vector3d tip_axis = chain.linkRotation(5).col(2), axis2 = chain.linkRotation(2).col(2);
    const Eigen::Vector3d p1 = chain.stationPosition(1, {0, 0.5, 5}),
                          p5 = chain.stationPosition(5, {0, 0, 5});
    loads.add(1, p1, 1.5 * tip_axis);
    loads.add(5, p5, -0.8 * axis2);
    if (derivatives) {
      derivatives->addDirectionDependence(1, p1, 5, tip_axis, 1.5 * Eigen::Matrix3d::Identity());
      derivatives->addDirectionDependence(5, p5, 2, axis2, -0.8 * Eigen::Matrix3d::Identity());
    }
    Eigen::VectorXd forces;
    loads.generalizedForces(chain, forces);
    if (loads_out) *loads_out = loads;
    return forces;
  }
};

TEST(ChainForceDerivatives, AssembledDerivativeIsTheChangeOfTheGeneralizedForces) {
  TestForces test;
  std::mt19937 random(3);
  std::uniform_real_distribution<double> angle(-0.3, 0.3);
  Eigen::VectorXd q(test.chain.angleCount());
  for (auto& value : q) value = angle(random);
  ChainForceDerivatives derivatives(test.chain.linkCount());
  ChainLoads loads;
  test.generalized(q, &derivatives, &loads);
  Eigen::MatrixXd stiffness = Eigen::MatrixXd::Zero(q.size(), q.size());
  std::vector<Eigen::Matrix3d> load_stiffness;
  loads.jointLoadStiffness(test.chain, load_stiffness);
  derivatives.addTo(test.chain, stiffness, &load_stiffness);
  const double h = 1e-6;
  for (Eigen::Index j = 0; j < q.size(); ++j) {
    Eigen::VectorXd plus = q, minus = q;
    plus(j) += h, minus(j) -= h;
    const Eigen::VectorXd column =
        (test.generalized(plus, nullptr, nullptr) - test.generalized(minus, nullptr, nullptr)) / (2 * h);
    EXPECT_LT((stiffness.col(j) - column).lpNorm<Eigen::Infinity>(), 1e-5 * (1.0 + column.norm()))
        << "angle " << j;
  }
}

TEST(ChainForceDerivatives, ClearForgetsEveryTerm) {
  TestForces test;
  ChainForceDerivatives derivatives(test.chain.linkCount());
  test.generalized(Eigen::VectorXd::Constant(test.chain.angleCount(), 0.1), &derivatives, nullptr);
  derivatives.clear();
  Eigen::MatrixXd stiffness = Eigen::MatrixXd::Zero(test.chain.angleCount(), test.chain.angleCount());
  derivatives.addTo(test.chain, stiffness);
  EXPECT_EQ(stiffness.lpNorm<Eigen::Infinity>(), 0.0);
}

}  // namespace
}  // namespace stylet
