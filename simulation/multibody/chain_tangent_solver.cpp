#include "simulation/multibody/chain_tangent_solver.hpp"

#include <cmath>

namespace stylet {
namespace {

constexpr double kMinPivotRatio = 1e-12;

}  // namespace

// Joint i's equation, with v_i = v_{i-1} + T_i x_i, F_i = X_i v_i + N_i (v_{i+1} - v_i) + F_{i+1} and
// g_i = sum over the later joints of S_j A_j x_j (A: the angular rows of T):
//   K_i x_i - W_i x_i - T_i^T (F_i + R_i v_{i-1}) - A_i^T (S_i^T w_{i-1} + g_i) = b_i.
// From the tip, F_{i+1} = P v_i + p, x_{i+1} = E v_i + e and g_i = G v_i + c are affine in v_i.
bool ChainTangentSolver::factor(const ChainKinematics& chain, const ChainForceDerivatives& derivatives,
                                const std::vector<Eigen::Matrix3d>& joint_load_stiffness,
                                const Eigen::VectorXd& joint_stiffness) {
  const int links = chain.linkCount();
  joints_.resize(links);
  for (int i = 0; i < links; ++i) {
    Joint& joint = joints_[i];
    joint.twists = chain.twists().middleCols<3>(3 * i);
    joint.own = derivatives.sameLinkTerm(i);
    joint.to_next.setZero();
    joint.to_previous.setZero();
    joint.load = joint_load_stiffness[i];
    const Eigen::Matrix3d axes = joint.twists.topRows<3>();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        joint.within(r, c) = axes.col(std::min(r, c)).dot(joint.load * axes.col(std::max(r, c)));
    joint.stiffness = joint_stiffness.segment<3>(3 * i);
  }
  for (const auto& pair : derivatives.pairs()) {
    if (pair.link == pair.force_link + 1)
      joints_[pair.force_link].to_next += pair.term;
    else if (pair.link == pair.force_link - 1)
      joints_[pair.force_link].to_previous += pair.term;
    else
      return false;
  }
  Matrix6d transmitted = Matrix6d::Zero();  // P
  Matrix36 later_load = Matrix36::Zero();   // G
  Matrix36 angular = Matrix36::Zero();
  angular.leftCols<3>().setIdentity();
  for (int i = links - 1; i >= 0; --i) {
    Joint& joint = joints_[i];
    const Matrix63& t = joint.twists;
    const Eigen::Matrix3d a = t.topRows<3>();
    Matrix6d phi = joint.own + transmitted;
    if (i + 1 < links) {
      joint.next_force_per_angle = joint.to_next * joints_[i + 1].twists;
      phi.noalias() += joint.next_force_per_angle * joints_[i + 1].gain;
    } else {
      joint.next_force_per_angle.setZero();
    }
    joint.force_per_angle = phi * t;
    Eigen::Matrix3d pivot = joint.stiffness.asDiagonal();
    pivot -= joint.within + t.transpose() * joint.force_per_angle + a.transpose() * (later_load * t);
    joint.pivot.compute(pivot);
    // A cheap singularity guard (rcond's estimate costs two more solves): the LU's pivots' spread.
    const Eigen::Vector3d pivots = joint.pivot.matrixLU().diagonal().cwiseAbs();
    if (!(pivots.minCoeff() > kMinPivotRatio * pivots.maxCoeff())) return false;
    joint.gain = joint.pivot.solve(t.transpose() * (phi + joint.to_previous) +
                                   a.transpose() * (joint.load.transpose() * angular + later_load));
    transmitted = phi + joint.force_per_angle * joint.gain;
    joint.load_per_angle = later_load * t + joint.load * a;
    later_load += joint.load_per_angle * joint.gain;
  }
  return true;
}

Eigen::VectorXd ChainTangentSolver::solve(const Eigen::VectorXd& rhs) const {
  const int links = static_cast<int>(joints_.size());
  Eigen::VectorXd x(3 * links);
  // Backward: the offsets e_i, with p (force) and c (load) carried toward the base.
  Eigen::Matrix<double, 6, 1> transmitted = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Vector3d later_load = Eigen::Vector3d::Zero();
  for (int i = links - 1; i >= 0; --i) {
    const Joint& joint = joints_[i];
    Eigen::Matrix<double, 6, 1> phi = transmitted;
    if (i + 1 < links) phi.noalias() += joint.next_force_per_angle * x.segment<3>(3 * (i + 1));
    const Eigen::Vector3d offset = joint.pivot.solve(rhs.segment<3>(3 * i) + joint.twists.transpose() * phi +
                                                     joint.twists.topRows<3>().transpose() * later_load);
    x.segment<3>(3 * i) = offset;  // the offset for now, the angles after the forward sweep
    transmitted = joint.force_per_angle * offset + phi;
    later_load += joint.load_per_angle * offset;
  }
  // Forward: x_i = E_i v_{i-1} + e_i.
  Eigen::Matrix<double, 6, 1> twist = Eigen::Matrix<double, 6, 1>::Zero();
  for (int i = 0; i < links; ++i) {
    const Joint& joint = joints_[i];
    x.segment<3>(3 * i) += joint.gain * twist;
    twist.noalias() += joint.twists * x.segment<3>(3 * i);
  }
  return x;
}

Eigen::VectorXd ChainTangentSolver::multiply(const Eigen::VectorXd& x) const {
  const int links = static_cast<int>(joints_.size());
  std::vector<Eigen::Matrix<double, 6, 1>> twist(links + 1, Eigen::Matrix<double, 6, 1>::Zero());
  for (int i = 0; i < links; ++i) twist[i + 1] = twist[i] + joints_[i].twists * x.segment<3>(3 * i);
  Eigen::VectorXd y(x.size());
  Eigen::Matrix<double, 6, 1> transmitted = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Vector3d later_load = Eigen::Vector3d::Zero();
  for (int i = links - 1; i >= 0; --i) {
    const Joint& joint = joints_[i];
    const Eigen::Vector3d xi = x.segment<3>(3 * i);
    transmitted += joint.own * twist[i + 1];
    if (i + 1 < links) transmitted += joint.to_next * (twist[i + 2] - twist[i + 1]);
    const Eigen::Matrix3d a = joint.twists.topRows<3>();
    y.segment<3>(3 * i) = joint.stiffness.cwiseProduct(xi) - joint.within * xi -
                          joint.twists.transpose() * (transmitted + joint.to_previous * twist[i]) -
                          a.transpose() * (joint.load.transpose() * twist[i].head<3>() + later_load);
    later_load += joint.load * (a * xi);
  }
  return y;
}

}  // namespace stylet
