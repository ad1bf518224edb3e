// Eigen before Simbody, and no `using namespace SimTK` (their operator!= overloads clash).
#include "simulation/multibody/stylet_chain.hpp"

#include <Simbody.h>

#include <cmath>
#include <stdexcept>

namespace stylet {

void LinkWrenches::resize(int links) {
  moment_N_mm.assign(links, Eigen::Vector3d::Zero());
  force_N.assign(links, Eigen::Vector3d::Zero());
}

void LinkWrenches::clear() {
  for (auto& m : moment_N_mm) m.setZero();
  for (auto& f : force_N) f.setZero();
}

struct StyletChain::Simbody {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::MobilizedBody::Slider base;
  std::vector<SimTK::MobilizedBody::Gimbal> links;
  SimTK::State state;
  int base_q = 0, base_u = 0;
  std::vector<int> link_q, link_u;  // first Q and U index of each link's Gimbal
};

namespace {

// A nitinol-like cylinder; masses and inertias play no part in the quasi-static solution but Simbody
// needs valid ones.
SimTK::Body::Rigid linkBody(double length_mm, double radius_mm) {
  constexpr double kDensity_kg_per_mm3 = 6.45e-6;
  const double mass = kDensity_kg_per_mm3 * M_PI * radius_mm * radius_mm * length_mm;
  const SimTK::Vec3 center(0, 0, length_mm / 2);
  const SimTK::UnitInertia about_center = SimTK::UnitInertia::cylinderAlongZ(radius_mm, length_mm / 2);
  return SimTK::Body::Rigid(
      SimTK::MassProperties(mass, center, mass * about_center.shiftFromCentroid(-center)));
}

Eigen::Vector3d toEigen(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }

}  // namespace

StyletChain::StyletChain(const StyletGeometry& g) : simbody_(std::make_unique<Simbody>()) {
  if (g.shaft_link_count < 1 || g.articulated_link_count < 1)
    throw std::invalid_argument("the stylet needs at least one shaft and one articulated link");
  link_count_ = g.linkCount();
  Simbody& s = *simbody_;
  // The slider moves along its frames' x axis; turning both frames by -90 deg about y makes that world z.
  const SimTK::Transform along_z(SimTK::Rotation(-M_PI / 2, SimTK::YAxis));
  s.base = SimTK::MobilizedBody::Slider(s.matter.Ground(), along_z, linkBody(10.0, 2.0), along_z);
  SimTK::MobilizedBody parent = s.base;
  double parent_length = 0.0, start = 0.0;
  for (int i = 0; i < link_count_; ++i) {
    const bool shaft = i < g.shaft_link_count;
    const double length = shaft ? g.shaft_link_length_mm : g.articulated_pitch_mm;
    SimTK::MobilizedBody::Gimbal link(parent, SimTK::Transform(SimTK::Vec3(0, 0, parent_length)),
                                      linkBody(length, shaft ? 0.65 : 0.75), SimTK::Transform());
    s.links.push_back(link);
    link_length_mm_.push_back(length);
    link_start_mm_.push_back(start);
    start += length;
    parent = link;
    parent_length = length;
  }
  s.state = s.system.realizeTopology();
  s.system.realizeModel(s.state);
  s.base_q = s.base.getFirstQIndex(s.state);
  s.base_u = s.base.getFirstUIndex(s.state);
  for (const auto& link : s.links) {
    s.link_q.push_back(link.getFirstQIndex(s.state));
    s.link_u.push_back(link.getFirstUIndex(s.state));
  }
  rotation_.assign(link_count_, Eigen::Matrix3d::Identity());
  origin_.assign(link_count_, Eigen::Vector3d::Zero());
}

StyletChain::~StyletChain() = default;

void StyletChain::setConfiguration(double base_z_mm, const Eigen::VectorXd& q) {
  if (q.size() != angleCount()) throw std::invalid_argument("joint angle vector has the wrong size");
  Simbody& s = *simbody_;
  SimTK::Vector& state_q = s.state.updQ();
  state_q[s.base_q] = base_z_mm;
  for (int i = 0; i < link_count_; ++i) {
    for (int k = 0; k < 3; ++k) state_q[s.link_q[i] + k] = q(3 * i + k);
  }
  s.system.realize(s.state, SimTK::Stage::Position);
  for (int i = 0; i < link_count_; ++i) {
    const SimTK::Transform& X = s.links[i].getBodyTransform(s.state);
    origin_[i] = toEigen(X.p());
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) rotation_[i](r, c) = X.R()[r][c];
  }
}

void StyletChain::stationJacobians(const std::vector<int>& links,
                                   const std::vector<Eigen::Vector3d>& stations,
                                   Eigen::MatrixXd& jacobian) const {
  const Simbody& s = *simbody_;
  SimTK::Array_<SimTK::MobilizedBodyIndex> bodies;
  SimTK::Array_<SimTK::Vec3> points;
  for (std::size_t k = 0; k < links.size(); ++k) {
    bodies.push_back(s.links[links[k]].getMobilizedBodyIndex());
    points.push_back(SimTK::Vec3(stations[k].x(), stations[k].y(), stations[k].z()));
  }
  SimTK::Matrix full;
  s.matter.calcStationJacobian(s.state, bodies, points, full);
  jacobian.resize(3 * static_cast<Eigen::Index>(links.size()), angleCount());
  for (int row = 0; row < jacobian.rows(); ++row) {
    for (int i = 0; i < link_count_; ++i) {
      for (int k = 0; k < 3; ++k) jacobian(row, 3 * i + k) = full(row, s.link_u[i] + k);
    }
  }
}

void StyletChain::generalizedForces(const LinkWrenches& wrenches, Eigen::VectorXd& forces) const {
  const Simbody& s = *simbody_;
  SimTK::Vector_<SimTK::SpatialVec> body_forces(s.matter.getNumBodies(), SimTK::SpatialVec(SimTK::Vec3(0)));
  for (int i = 0; i < link_count_; ++i) {
    const Eigen::Vector3d& m = wrenches.moment_N_mm[i];
    const Eigen::Vector3d& f = wrenches.force_N[i];
    body_forces[s.links[i].getMobilizedBodyIndex()] =
        SimTK::SpatialVec(SimTK::Vec3(m.x(), m.y(), m.z()), SimTK::Vec3(f.x(), f.y(), f.z()));
  }
  SimTK::Vector generalized;
  s.matter.multiplyBySystemJacobianTranspose(s.state, body_forces, generalized);
  forces.resize(angleCount());
  for (int i = 0; i < link_count_; ++i) {
    for (int k = 0; k < 3; ++k) forces(3 * i + k) = generalized[s.link_u[i] + k];
  }
}

}  // namespace stylet
