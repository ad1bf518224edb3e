#include "simulation/multibody/chain_loads.hpp"

#include <Eigen/Geometry>

namespace stylet {
namespace {

// sum of p x F from sum of p F^T.
Eigen::Vector3d momentOf(const Eigen::Matrix3d& first_moment) {
  const Eigen::Matrix3d& p = first_moment;
  return {p(1, 2) - p(2, 1), p(2, 0) - p(0, 2), p(0, 1) - p(1, 0)};
}

}  // namespace

void ChainLoads::resize(int link_count) {
  force_N_.assign(link_count, Eigen::Vector3d::Zero());
  first_moment_.assign(link_count, Eigen::Matrix3d::Zero());
}

void ChainLoads::clear() {
  for (auto& f : force_N_) f.setZero();
  for (auto& m : first_moment_) m.setZero();
}

void ChainLoads::add(int link, const Eigen::Vector3d& point_mm, const Eigen::Vector3d& force_N) {
  if (link < 0) return;
  force_N_[link] += force_N;
  first_moment_[link].noalias() += point_mm * force_N.transpose();
}

void ChainLoads::generalizedForces(const ChainKinematics& chain, Eigen::VectorXd& forces) const {
  forces.resize(chain.angleCount());
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  for (int link = chain.linkCount() - 1; link >= 0; --link) {
    force += force_N_[link];
    moment += momentOf(first_moment_[link]);
    // Everything distal to joint `link`, about the joint.
    const Eigen::Vector3d about_joint = moment - chain.linkOrigin(link).cross(force);
    for (int k = 0; k < 3; ++k) forces(3 * link + k) = chain.axis(3 * link + k).dot(about_joint);
  }
}

void ChainLoads::jointLoadStiffness(const ChainKinematics& chain,
                                    std::vector<Eigen::Matrix3d>& per_joint) const {
  // The later rotation q_m moves the points distal to its joint about a_m; a_j and o_j stay.
  per_joint.resize(chain.linkCount());
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Matrix3d moment = Eigen::Matrix3d::Zero();
  for (int link = chain.linkCount() - 1; link >= 0; --link) {
    force += force_N_[link];
    moment += first_moment_[link];
    Eigen::Matrix3d& g = per_joint[link];
    g = moment - chain.linkOrigin(link) * force.transpose();
    g.diagonal().array() -= g.trace();
  }
}

}  // namespace stylet
