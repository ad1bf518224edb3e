// The forces on the stylet at one configuration and the residual of its equilibrium: joint stiffness,
// tendons, tissue springs toward the cut channel, the template guide, axial friction, the cutting force and
// the uncut tissue that holds the tip on its cutting line or balances its off-axis cut (docs/multibody.md).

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

constexpr double kTipHoldLengthMm = 1.0;     // about the stylet's diameter
constexpr double kStickSlipTravelMm = 0.01;  // below this travel per increment Coulomb friction fades
constexpr double kNormalForceFloorN = 1e-3;  // smooths |F| within 1 mN of 0 (the Coulomb friction is C1)

}  // namespace

QuasiStaticStylet::Increment QuasiStaticStylet::prepareIncrement(double new_travel_mm, double duration_s) {
  Increment inc;
  inc.start_direction = tipDirection();
  inc.base_z = baseZ(new_travel_mm);
  inc.inserted_mm = tissue_.pre_inserted_depth_mm + new_travel_mm;
  inc.cut_mm = channel_.lengthMm();
  inc.cutting = inc.inserted_mm > inc.cut_mm + 1e-9;
  inc.motion = new_travel_mm > stage_travel_mm_ ? 1.0 : (new_travel_mm < stage_travel_mm_ ? -1.0 : 0.0);
  inc.sliding = std::tanh((new_travel_mm - stage_travel_mm_) / kStickSlipTravelMm);
  inc.damping_per_length = duration_s > 0 ? tissue_.lateral_damping_N_s_per_mm2 / duration_s : 0.0;
  placeSamples(inc.inserted_mm);
  return inc;
}

bool QuasiStaticStylet::cutsByForceBalance(double along_mm) const {
  return tissue_.tip_model == TipCutModel::force_balance &&
         along_mm * tissue_.tip_lateral_stiffness_N_per_mm > tissue_.tipOffAxisStiffnessNPerRad();
}

void QuasiStaticStylet::addTissueForce(int link, const Eigen::Vector3d& point, const Eigen::Vector3d& force) {
  tissue_force_N_ += force;
  loads_.add(link, point, force);
}

void QuasiStaticStylet::addTendonForces(const Increment& inc, bool with_tangent) {
  for (int j = 0; j < 3; ++j) {
    const auto& route = tendon_routes_[j];
    via_world_.resize(route.size());
    for (std::size_t k = 0; k < route.size(); ++k) {
      via_world_[k] = route[k].link < 0 ? Eigen::Vector3d(0, 0, inc.base_z) + route[k].station
                                        : chain_.stationPosition(route[k].link, route[k].station);
    }
    computeTendonRouteForces(via_world_, tensions_N_(j), geometry_.tendon_friction_coefficient(j),
                             tendon_forces_, tendon_sliding_(j));
    for (const TendonSegment& segment : tendon_forces_.segments) {
      // A segment between two holes of one link pulls that rigid link on itself: no net force or moment.
      const int a = route[segment.from].link, b = route[segment.to].link;
      if (a == b) continue;
      const Eigen::Vector3d &pa = via_world_[segment.from], &pb = via_world_[segment.to];
      const Eigen::Vector3d pull = segment.tension_N * segment.direction;
      loads_.add(a, pa, pull);
      loads_.add(b, pb, -pull);
      if (!with_tangent) continue;
      // T e turns with the segment: d(T e)/d(pb - pa) = T/L (I - e e^T) (the capstan losses' own change with
      // the route is left out; it is zero without friction).
      const Eigen::Matrix3d turn =
          segment.tension_N / segment.length_mm *
          (Eigen::Matrix3d::Identity() - segment.direction * segment.direction.transpose());
      force_derivatives_.addPositionDependence(a, pa, b, pb, turn);
      force_derivatives_.addPositionDependence(a, pa, a, pa, -turn);
      force_derivatives_.addPositionDependence(b, pb, b, pb, -turn);
      force_derivatives_.addPositionDependence(b, pb, a, pa, turn);
    }
  }
}

void QuasiStaticStylet::evaluateResidual(const Increment& inc, bool with_tangent) {
  chain_.setConfiguration(inc.base_z, q_);
  loads_.clear();
  if (with_tangent) force_derivatives_.clear();
  tissue_force_N_.setZero();
  addTendonForces(inc, with_tangent);
  const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
  const int tip_link = chain_.linkCount() - 1;
  const Eigen::Vector3d tip_station(0, 0, chain_.linkLengthMm(tip_link));
  const Eigen::Vector3d tip = chain_.stationPosition(tip_link, tip_station);
  const Eigen::Vector3d tip_direction = chain_.linkRotation(tip_link).col(2);
  const Eigen::Vector3d heading_sum = inc.start_direction + tip_direction;
  const Eigen::Vector3d cut_direction = heading_sum.normalized();
  // d(cut direction)/d(tip direction).
  const Eigen::Matrix3d cut_lateral = identity - cut_direction * cut_direction.transpose();
  const Eigen::Matrix3d cut_turn = cut_lateral / heading_sum.norm();
  const double tissue_k = tissue_.lateralStiffnessPerLength();
  const double window_mm = 5.0 + 2.0 * settings_.max_increment_mm;
  for (std::size_t i = 0; i < samples_.size(); ++i) {
    const Sample& s = samples_[i];
    const Eigen::Vector3d p = chain_.stationPosition(s.link, s.station);
    if (!(s.arc_from_tip_mm < inc.inserted_mm)) {  // behind the tissue surface: template and guide hold it
      const Eigen::Matrix3d guide = tissue_.guide_stiffness_N_per_mm2 * s.weight_mm *
                                    Eigen::Vector3d(1, 1, 0).asDiagonal().toDenseMatrix();
      addTissueForce(s.link, p, -guide * p);
      if (with_tangent) force_derivatives_.addPositionDependence(s.link, p, s.link, p, -guide);
      continue;
    }
    const double arc = inc.inserted_mm - s.arc_from_tip_mm;
    const double k = tissue_k * s.weight_mm;
    // -k (p - closest) is minus the gradient of k/2 dist(p, channel)^2, continuous across the channel's
    // vertices (a projector built from one segment's tangent would jump there and stall Newton).
    Eigen::Vector3d closest;
    Eigen::Matrix3d spring;                                    // d(force)/dp
    Eigen::Matrix3d spring_turning = Eigen::Matrix3d::Zero();  // d(force)/d(tip direction)
    if (inc.cutting && arc > inc.cut_mm) {  // in the part cut during this increment: the cutting line
      const double along = (p - channel_.front()).dot(cut_direction);
      closest = channel_.front() + std::max(0.0, along) * cut_direction;
      spring = along > 0 ? Eigen::Matrix3d(-k * cut_lateral) : Eigen::Matrix3d(-k * identity);
      if (with_tangent && along > 0) {
        spring_turning =
            k * (along * identity + cut_direction * (p - channel_.front()).transpose()) * cut_turn;
        force_derivatives_.addDirectionDependence(s.link, p, tip_link, tip_direction, spring_turning);
      }
    } else {
      const auto projection = channel_.project(p, arc, window_mm);
      closest = projection.point_mm;
      // Lateral to the nearest segment even where a vertex is nearest: the polyline's kinks are its own, not
      // the channel's, and a sample flipping in and out of a vertex's thin wedge would stall Newton.
      spring = -k * (identity - projection.tangent * projection.tangent.transpose());
    }
    // Damping and friction act across and along the stylet's own axis, which is smooth in q.
    const Eigen::Vector3d axis = chain_.linkRotation(s.link).col(2);
    const Eigen::Matrix3d across = identity - axis * axis.transpose();
    const double damping = inc.damping_per_length * s.weight_mm;
    const double friction = inc.motion * tissue_.axial_friction_N_per_mm * s.weight_mm;
    const Eigen::Vector3d moved =
        p - (previous_link_origin_[s.link] + previous_link_rotation_[s.link] * s.station);
    const Eigen::Vector3d normal_force = -k * (p - closest);
    // Coulomb: mu |normal force| along the axis against the sliding, |F| smoothed at 0.
    const double coulomb = inc.sliding * tissue_.coulomb_friction_coefficient;
    const double normal_norm =
        std::sqrt(normal_force.squaredNorm() + kNormalForceFloorN * kNormalForceFloorN);
    const double normal_N = normal_norm - kNormalForceFloorN;
    addTissueForce(s.link, p,
                   normal_force - damping * (across * moved) - (friction + coulomb * normal_N) * axis);
    if (!with_tangent) continue;
    Eigen::Matrix3d position = spring - damping * across;
    if (coulomb != 0.0) {
      const Eigen::RowVector3d along_normal = normal_force.transpose() / normal_norm;  // d|F|/dF
      position -= coulomb * axis * (along_normal * spring);
      if (!spring_turning.isZero(0.0))
        force_derivatives_.addDirectionDependence(s.link, p, tip_link, tip_direction,
                                                  -coulomb * axis * (along_normal * spring_turning));
    }
    force_derivatives_.addPositionDependence(s.link, p, s.link, p, position);
    const Eigen::Matrix3d turning = damping * (axis.dot(moved) * identity + axis * moved.transpose()) -
                                    (friction + coulomb * normal_N) * identity;
    force_derivatives_.addDirectionDependence(s.link, p, s.link, axis, turning);
  }
  if (inc.cutting) {
    const Eigen::Vector3d r = tip - channel_.front();
    const Eigen::Vector3d lateral = cut_lateral * r;
    const double along = cut_direction.dot(r);
    // The cutting line's penalty, or the force balance's off-axis stiffness over the length cut so far in
    // this increment: the force is then k_phi times the angle the tip cuts at, whatever the increment. The
    // penalty stays the rigid limit where the tip has cut too little for that angle to mean anything.
    double k = tissue_.tip_lateral_stiffness_N_per_mm;
    const bool balance = cutsByForceBalance(along);
    if (balance) k = tissue_.tipOffAxisStiffnessNPerRad() / along;
    addTissueForce(tip_link, tip, -k * lateral);
    addTissueForce(tip_link, tip, -tissue_.cutting_force_N * tip_direction);
    if (with_tangent) {
      Eigen::Matrix3d position = -k * cut_lateral;
      // The cutting line turns with the tip; its pull on the tip couples strongly (k times the lever of the
      // articulated section). Not symmetric: the cutting line is not a potential.
      Eigen::Matrix3d turning = k * (along * identity + cut_direction * r.transpose());
      if (balance) {  // k itself falls as the tip cuts further along
        position += (k / along) * lateral * cut_direction.transpose();
        turning += (k / along) * lateral * r.transpose();
      }
      force_derivatives_.addPositionDependence(tip_link, tip, tip_link, tip, position);
      force_derivatives_.addDirectionDependence(tip_link, tip, tip_link, tip_direction,
                                                turning * cut_turn - tissue_.cutting_force_N * identity);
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
      const Eigen::Matrix3d lateral =
          hold * tissue_.tip_lateral_stiffness_N_per_mm * (identity - axis * axis.transpose());
      addTissueForce(tip_link, tip, -(lateral * (tip - front)));
      if (with_tangent) force_derivatives_.addPositionDependence(tip_link, tip, tip_link, tip, -lateral);
    }
  }
  loads_.add(tip_link, tip, tip_load_N_);  // constant: its stiffness is the loads' geometric one
  loads_.generalizedForces(chain_, generalized_);
  residual_ = joint_stiffness_.cwiseProduct(q_) - generalized_;
}

}  // namespace stylet
