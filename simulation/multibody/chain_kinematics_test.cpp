#include "simulation/multibody/chain_kinematics.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "simulation/multibody/chain_force_derivatives.hpp"
#include "simulation/multibody/chain_loads.hpp"
#include "simulation/multibody/stylet_chain.hpp"

namespace stylet {
namespace {

StyletGeometry smallGeometry() {
  StyletGeometry g;
  g.shaft_link_count = 3;
  g.shaft_link_length_mm = 10.0;
  g.articulated_link_count = 3;
  g.articulated_pitch_mm = 5.0;
  return g;
}

ChainKinematics closedForm(const StyletGeometry& g) {
  std::vector<double> lengths(g.shaft_link_count, g.shaft_link_length_mm);
  lengths.insert(lengths.end(), g.articulated_link_count, g.articulated_pitch_mm);
  return ChainKinematics(lengths);
}

Eigen::VectorXd randomAngles(int count, unsigned seed, double scale = 0.4) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> angle(-scale, scale);
  Eigen::VectorXd q(count);
  for (auto& value : q) value = angle(random);
  return q;
}

TEST(ChainKinematics, PosesAndJacobiansMatchSimbodysGimbalChain) {
  const StyletGeometry g = smallGeometry();
  StyletChain simbody(g);
  ChainKinematics chain = closedForm(g);
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Eigen::VectorXd q = randomAngles(chain.angleCount(), seed);
    simbody.setConfiguration(-12.5, q);
    chain.setConfiguration(-12.5, q);
    std::vector<int> links;
    std::vector<Eigen::Vector3d> stations;
    for (int i = 0; i < chain.linkCount(); ++i) {
      EXPECT_LT((chain.linkOrigin(i) - simbody.linkOrigin(i)).norm(), 1e-10);
      EXPECT_LT((chain.linkRotation(i) - simbody.linkRotation(i)).norm(), 1e-12);
      links.push_back(i);
      stations.emplace_back(0.3, -0.6, 0.7 * chain.linkLengthMm(i));
    }
    Eigen::MatrixXd expected, point_jacobian;
    simbody.stationJacobians(links, stations, expected);
    for (int i = 0; i < chain.linkCount(); ++i) {
      chain.pointJacobian(i, chain.stationPosition(i, stations[i]), point_jacobian);
      EXPECT_LT((point_jacobian - expected.middleRows(3 * i, 3)).lpNorm<Eigen::Infinity>(), 1e-10)
          << "link " << i << ", seed " << seed;
    }
  }
}

TEST(ChainKinematics, GeneralizedForcesMatchSimbody) {
  const StyletGeometry g = smallGeometry();
  StyletChain simbody(g);
  ChainKinematics chain = closedForm(g);
  const Eigen::VectorXd q = randomAngles(chain.angleCount(), 7);
  simbody.setConfiguration(3.0, q);
  chain.setConfiguration(3.0, q);
  ChainLoads loads(chain.linkCount());
  LinkWrenches wrenches;
  wrenches.resize(chain.linkCount());
  for (int i = 0; i < chain.linkCount(); ++i) {
    const Eigen::Vector3d p = chain.stationPosition(i, Eigen::Vector3d(0.5, 0.1, 2.0));
    const Eigen::Vector3d f(0.1 * i - 0.2, 0.3, -0.05 * i);
    loads.add(i, p, f);
    wrenches.force_N[i] += f;
    wrenches.moment_N_mm[i] += (p - chain.linkOrigin(i)).cross(f);
  }
  Eigen::VectorXd ours, expected;
  loads.generalizedForces(chain, ours);
  simbody.generalizedForces(wrenches, expected);
  EXPECT_LT((ours - expected).lpNorm<Eigen::Infinity>(), 1e-10);
}

TEST(ChainKinematics, GeometricStiffnessIsTheChangeOfQUnderConstantForces) {
  const StyletGeometry g = smallGeometry();
  ChainKinematics chain = closedForm(g);
  const Eigen::VectorXd q = randomAngles(chain.angleCount(), 11);
  const auto generalized = [&](const Eigen::VectorXd& angles) {
    chain.setConfiguration(0.0, angles);
    ChainLoads loads(chain.linkCount());
    for (int i = 0; i < chain.linkCount(); ++i) {
      loads.add(i, chain.stationPosition(i, Eigen::Vector3d(0.4, -0.2, 1.5)),
                Eigen::Vector3d(0.7, -0.3 * i, 1.1));
      loads.add(i, chain.stationPosition(i, Eigen::Vector3d(-0.6, 0.0, 3.0)),
                Eigen::Vector3d(-0.2, 0.5, 0.1 * i));
    }
    Eigen::VectorXd forces;
    loads.generalizedForces(chain, forces);
    return std::make_pair(forces, loads);
  };
  auto [forces, loads] = generalized(q);
  Eigen::MatrixXd stiffness = Eigen::MatrixXd::Zero(q.size(), q.size());
  std::vector<Eigen::Matrix3d> load_stiffness;
  loads.jointLoadStiffness(chain, load_stiffness);
  ChainForceDerivatives(chain.linkCount()).addTo(chain, stiffness, &load_stiffness);
  const double h = 1e-6;
  for (Eigen::Index j = 0; j < q.size(); ++j) {
    Eigen::VectorXd plus = q, minus = q;
    plus(j) += h, minus(j) -= h;
    const Eigen::VectorXd column = (generalized(plus).first - generalized(minus).first) / (2 * h);
    EXPECT_LT((stiffness.col(j) - column).lpNorm<Eigen::Infinity>(), 1e-6) << "angle " << j;
  }
  EXPECT_LT((stiffness - stiffness.transpose()).lpNorm<Eigen::Infinity>(), 1e-12);
}

}  // namespace
}  // namespace stylet
