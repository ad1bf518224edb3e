// The forces on the stylet at one configuration and the residual of its equilibrium: joint stiffness,
// tendons, tissue springs toward the cut channel, the template guide, axial friction, the cutting force and
// the uncut tissue that holds the tip on its cutting line (docs/multibody.md, the model).

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "simulation/multibody/quasi_static_stylet.hpp"

namespace stylet {
namespace {

constexpr double kTipHoldLengthMm = 1.0;  // about the stylet's diameter

}  // namespace

QuasiStaticStylet::Increment QuasiStaticStylet::prepareIncrement(double new_travel_mm,
                                                                 double duration_s) const {
  Increment inc;
  inc.start_direction = tipDirection();
  inc.base_z = baseZ(new_travel_mm);
  inc.inserted_mm = tissue_.pre_inserted_depth_mm + new_travel_mm;
  inc.cut_mm = channel_.lengthMm();
  inc.cutting = inc.inserted_mm > inc.cut_mm + 1e-9;
  inc.motion = new_travel_mm > stage_travel_mm_ ? 1.0 : (new_travel_mm < stage_travel_mm_ ? -1.0 : 0.0);
  inc.damping_per_length = duration_s > 0 ? tissue_.lateral_damping_N_s_per_mm2 / duration_s : 0.0;
  return inc;
}

void QuasiStaticStylet::addTissueForce(int link, const Eigen::Vector3d& point, const Eigen::Vector3d& force) {
  tissue_force_N_ += force;
  addForce(link, point, force);
}

void QuasiStaticStylet::addForce(int link, const Eigen::Vector3d& point, const Eigen::Vector3d& force) {
  if (link < 0) return;  // the base is prescribed; it takes the reaction
  wrenches_.force_N[link] += force;
  wrenches_.moment_N_mm[link] += (point - chain_.linkOrigin(link)).cross(force);
}

void QuasiStaticStylet::evaluateResidual(const Increment& inc, bool collect_stations) {
  chain_.setConfiguration(inc.base_z, q_);
  wrenches_.clear();
  tissue_force_N_.setZero();
  for (int j = 0; j < 3; ++j) {
    const auto& route = tendon_routes_[j];
    via_world_.resize(route.size());
    for (std::size_t k = 0; k < route.size(); ++k) {
      via_world_[k] = route[k].link < 0 ? Eigen::Vector3d(0, 0, inc.base_z) + route[k].station
                                        : chain_.stationPosition(route[k].link, route[k].station);
    }
    computeTendonRouteForces(via_world_, tensions_N_(j), geometry_.tendon_friction_coefficient(j),
                             tendon_forces_);
    for (std::size_t k = 0; k < route.size(); ++k)
      addForce(route[k].link, via_world_[k], tendon_forces_.force_N[k]);
  }
  const int tip_link = chain_.linkCount() - 1;
  const Eigen::Vector3d tip_station(0, 0, chain_.linkLengthMm(tip_link));
  const Eigen::Vector3d tip = chain_.stationPosition(tip_link, tip_station);
  const Eigen::Vector3d tip_direction = chain_.linkRotation(tip_link).col(2);
  const Eigen::Vector3d cut_direction = (inc.start_direction + tip_direction).normalized();
  const double tissue_k = tissue_.lateralStiffnessPerLength();
  const double window_mm = 5.0 + 2.0 * settings_.max_increment_mm;
  if (collect_stations) station_links_.clear(), station_points_.clear(), station_stiffness_.clear();
  for (std::size_t i = 0; i < samples_.size(); ++i) {
    const Sample& s = samples_[i];
    const Eigen::Vector3d p = chain_.stationPosition(s.link, s.station);
    Eigen::Matrix3d stiffness;
    if (s.arc_from_tip_mm < inc.inserted_mm) {
      const double arc = inc.inserted_mm - s.arc_from_tip_mm;
      Eigen::Vector3d closest, tangent;
      if (inc.cutting && arc > inc.cut_mm) {  // in the part cut during this increment
        closest = channel_.front() + std::max(0.0, (p - channel_.front()).dot(cut_direction)) * cut_direction;
        tangent = cut_direction;
      } else {
        const auto projection = channel_.project(p, arc, window_mm);
        closest = projection.point_mm;
        tangent = projection.tangent;
      }
      const double k = tissue_k * s.weight_mm;
      // -k (p - closest) is minus the gradient of k/2 dist(p, channel)^2, continuous across the channel's
      // vertices (a projector built from one segment's tangent would jump there and stall Newton).
      // Damping and friction act across and along the stylet's own axis, which is smooth in q.
      const Eigen::Vector3d axis = chain_.linkRotation(s.link).col(2);
      const Eigen::Matrix3d across = Eigen::Matrix3d::Identity() - axis * axis.transpose();
      Eigen::Vector3d force = -k * (p - closest);
      force -= inc.damping_per_length * s.weight_mm * (across * (p - previous_sample_positions_[i]));
      force -= inc.motion * tissue_.axial_friction_N_per_mm * s.weight_mm * axis;
      addTissueForce(s.link, p, force);
      stiffness = (k + inc.damping_per_length * s.weight_mm) *
                  (Eigen::Matrix3d::Identity() - tangent * tangent.transpose());
    } else {  // behind the tissue surface: template and guide hold it on the z axis
      const double k = tissue_.guide_stiffness_N_per_mm2 * s.weight_mm;
      addTissueForce(s.link, p, -k * Eigen::Vector3d(p.x(), p.y(), 0.0));
      stiffness = k * Eigen::Vector3d(1, 1, 0).asDiagonal().toDenseMatrix();
    }
    if (collect_stations) {
      station_links_.push_back(s.link);
      station_points_.push_back(s.station);
      station_stiffness_.push_back(stiffness);
    }
  }
  if (inc.cutting) {
    const Eigen::Matrix3d lateral = Eigen::Matrix3d::Identity() - cut_direction * cut_direction.transpose();
    addTissueForce(tip_link, tip,
                   -tissue_.tip_lateral_stiffness_N_per_mm * (lateral * (tip - channel_.front())));
    addTissueForce(tip_link, tip, -tissue_.cutting_force_N * tip_direction);
    if (collect_stations) {
      station_links_.push_back(tip_link);
      station_points_.push_back(tip_station);
      station_stiffness_.push_back(tissue_.tip_lateral_stiffness_N_per_mm * lateral);
      // The cutting line turns with the tip: d(cut direction)/dq = P (J_tip - J_tip_link_start) / (|n| l),
      // n = start heading + tip heading. Its effect on the penalty force couples strongly (k times the lever
      // of the articulated section), so the matrix carries it (the last two stations, see
      // factorGaussNewtonMatrix).
      station_links_.push_back(tip_link);
      station_points_.push_back(Eigen::Vector3d::Zero());
      station_stiffness_.push_back(Eigen::Matrix3d::Zero());
      const Eigen::Vector3d r = tip - channel_.front();
      const double n = (inc.start_direction + tip_direction).norm();
      cutting_line_coupling_ =
          tissue_.tip_lateral_stiffness_N_per_mm / (n * chain_.linkLengthMm(tip_link)) *
          (cut_direction.dot(r) * Eigen::Matrix3d::Identity() + cut_direction * r.transpose()) * lateral;
      has_cutting_line_coupling_ = true;
    }
  } else {
    // At rest or retracting the tip sits in its own channel. Within a tip diameter of the front the uncut
    // tissue around the tip end still holds it, fading to the channel walls' springs further back (a
    // stiffness that switched off the moment the stage stopped would let a tensioned tip jump sideways).
    const double behind_front_mm = inc.cut_mm - inc.inserted_mm;
    const double hold = std::clamp(1.0 - behind_front_mm / kTipHoldLengthMm, 0.0, 1.0);
    if (hold > 0.0) {
      // Lateral only, about the channel's last segment continued (within a millimetre of the front the
      // channel's own bend is negligible, and an axial pull here would fight the stage).
      const Eigen::Vector3d axis = pathDirection(), front = channel_.front();
      const Eigen::Matrix3d lateral = Eigen::Matrix3d::Identity() - axis * axis.transpose();
      const double k = hold * tissue_.tip_lateral_stiffness_N_per_mm;
      addTissueForce(tip_link, tip, -k * (lateral * (tip - front)));
      if (collect_stations) {
        station_links_.push_back(tip_link);
        station_points_.push_back(tip_station);
        station_stiffness_.push_back(k * lateral);
      }
    }
    if (collect_stations) has_cutting_line_coupling_ = false;
  }
  chain_.generalizedForces(wrenches_, generalized_);
  residual_ = joint_stiffness_.cwiseProduct(q_) - generalized_;
}

}  // namespace stylet
