#include "simulation/multibody/chain_tangent_solver.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <random>

#include "simulation/multibody/chain_loads.hpp"

namespace stylet {
namespace {

// A chain with every kind of term the stylet uses: springs within links, between neighbouring links (both
// directions), to fixed points, forces along another link's direction (neighbours), and point loads.
struct Problem {
  ChainKinematics chain{std::vector<double>{10, 10, 10, 10, 5, 5, 5, 5}};
  ChainForceDerivatives derivatives{8};
  ChainLoads loads{8};
  Eigen::VectorXd stiffness;
  std::vector<Eigen::Matrix3d> load_stiffness;

  explicit Problem(unsigned seed, bool distant_pair = false) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const auto vector = [&](double scale) -> Eigen::Vector3d {
      return Eigen::Vector3d(unit(random), unit(random), unit(random)) * scale;
    };
    Eigen::VectorXd q(chain.angleCount());
    for (auto& value : q) value = 0.2 * unit(random);
    chain.setConfiguration(-20.0, q);
    const auto point = [&](int link) -> Eigen::Vector3d {
      return chain.stationPosition(link,
                                   Eigen::Vector3d(0.5 * unit(random), 0.5 * unit(random),
                                                   chain.linkLengthMm(link) * 0.5 * (1 + unit(random))));
    };
    for (int i = 0; i < chain.linkCount(); ++i) {
      const Eigen::Vector3d p = point(i);
      const Eigen::Matrix3d spring =
          3.0 * Eigen::Matrix3d::Identity() + vector(1.0) * vector(1.0).transpose();
      derivatives.addPositionDependence(i, p, i, p, -spring);
      loads.add(i, p, vector(2.0));
      if (i + 1 < chain.linkCount()) {
        const Eigen::Vector3d pa = point(i), pb = point(i + 1);
        const Eigen::Vector3d along = (pb - pa).normalized();
        const Eigen::Matrix3d tendon = 4.0 * (Eigen::Matrix3d::Identity() - along * along.transpose());
        derivatives.addPositionDependence(i, pa, i + 1, pb, tendon);
        derivatives.addPositionDependence(i, pa, i, pa, -tendon);
        derivatives.addPositionDependence(i + 1, pb, i + 1, pb, -tendon);
        derivatives.addPositionDependence(i + 1, pb, i, pa, tendon);
        loads.add(i, pa, vector(3.0));
        loads.add(i + 1, pb, vector(3.0));
      }
    }
    const int tip = chain.linkCount() - 1;
    // Not symmetric: the tip's force turns with its own direction and with its neighbour's.
    derivatives.addDirectionDependence(
        tip, point(tip), tip, chain.linkRotation(tip).col(2),
        Eigen::Matrix3d::Identity() * 5.0 + vector(1.0) * vector(2.0).transpose());
    derivatives.addDirectionDependence(tip - 1, point(tip - 1), tip, chain.linkRotation(tip).col(2),
                                       vector(1.0) * vector(1.0).transpose());
    if (distant_pair)
      derivatives.addPositionDependence(1, point(1), 5, point(5), Eigen::Matrix3d::Identity());
    stiffness = Eigen::VectorXd::Constant(chain.angleCount(), 500.0);
    loads.jointLoadStiffness(chain, load_stiffness);
  }

  Eigen::MatrixXd dense() const {
    Eigen::MatrixXd load_derivative = Eigen::MatrixXd::Zero(chain.angleCount(), chain.angleCount());
    derivatives.addTo(chain, load_derivative, &load_stiffness);
    Eigen::MatrixXd tangent = -load_derivative;
    tangent.diagonal() += stiffness;
    return tangent;
  }
};

TEST(ChainTangentSolver, MultipliesLikeTheAssembledMatrix) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    Problem problem(seed);
    ChainTangentSolver solver;
    ASSERT_TRUE(solver.factor(problem.chain, problem.derivatives, problem.load_stiffness, problem.stiffness));
    const Eigen::VectorXd x = Eigen::VectorXd::Random(problem.chain.angleCount());
    const Eigen::VectorXd expected = problem.dense() * x;
    EXPECT_LT((solver.multiply(x) - expected).norm(), 1e-10 * expected.norm()) << "seed " << seed;
  }
}

TEST(ChainTangentSolver, SolvesLikeADenseLU) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    Problem problem(seed);
    ChainTangentSolver solver;
    ASSERT_TRUE(solver.factor(problem.chain, problem.derivatives, problem.load_stiffness, problem.stiffness));
    const Eigen::VectorXd rhs = Eigen::VectorXd::Random(problem.chain.angleCount());
    const Eigen::VectorXd expected = problem.dense().partialPivLu().solve(rhs);
    EXPECT_LT((solver.solve(rhs) - expected).norm(), 1e-9 * expected.norm()) << "seed " << seed;
  }
}

TEST(ChainTangentSolver, RefusesTermsBetweenLinksThatAreNotNeighbours) {
  Problem problem(5, true);
  ChainTangentSolver solver;
  EXPECT_FALSE(solver.factor(problem.chain, problem.derivatives, problem.load_stiffness, problem.stiffness));
}

TEST(ChainTangentSolver, RefusesASingularJointBlock) {
  Problem problem(6);
  problem.stiffness.setZero();
  ChainTangentSolver solver;
  ChainForceDerivatives none(problem.chain.linkCount());
  std::vector<Eigen::Matrix3d> no_load(problem.chain.linkCount(), Eigen::Matrix3d::Zero());
  EXPECT_FALSE(solver.factor(problem.chain, none, no_load, problem.stiffness));
}

}  // namespace
}  // namespace stylet
