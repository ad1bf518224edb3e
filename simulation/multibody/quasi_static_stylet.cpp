#include "simulation/multibody/quasi_static_stylet.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace stylet {
namespace {

constexpr double kTipHoldLengthMm = 1.0;  // about the stylet's diameter

void require(bool condition, const char* what) {
  if (!condition) throw std::invalid_argument(what);
}

void validate(const StyletGeometry& g, const TissueParameters& t, const QuasiStaticSettings& s) {
  require(g.shaft_link_count >= 1 && g.articulated_link_count >= 1, "link counts must be >= 1");
  require(g.shaft_link_length_mm > 0 && g.articulated_pitch_mm > 0, "link lengths must be > 0 mm");
  require(g.shaft_bending_stiffness_N_mm2 > 0 && g.shaft_torsion_stiffness_N_mm2 > 0 &&
              g.articulated_bending_stiffness_N_mm2 > 0 && g.articulated_torsion_stiffness_N_mm2 > 0,
          "bending and torsion stiffnesses must be > 0 N mm^2");
  require(g.shaft_tendon_radius_mm >= 0 && (g.tendon_radius_mm.array() >= 0).all(),
          "tendon radii must be >= 0 mm");
  require((g.tendon_friction_coefficient.array() >= 0).all(), "tendon friction coefficients must be >= 0");
  require(g.via_point_setback_fraction >= 0 && g.via_point_setback_fraction < 0.5,
          "via point setback fraction must be in [0, 0.5)");
  require(std::isfinite(g.tendon_angle_offset_rad), "tendon angle offset must be finite");
  require(t.young_modulus_N_mm2 > 0 && t.lateral_stiffness_factor > 0, "tissue stiffness must be > 0");
  require(t.lateral_damping_N_s_per_mm2 >= 0 && t.axial_friction_N_per_mm >= 0 && t.cutting_force_N >= 0,
          "tissue damping, friction and cutting force must be >= 0");
  require(t.tip_lateral_stiffness_N_per_mm > 0 && t.guide_stiffness_N_per_mm2 > 0,
          "tip and guide stiffnesses must be > 0");
  require(t.pre_inserted_depth_mm >= 0 && t.pre_inserted_depth_mm < g.totalLengthMm(),
          "pre-inserted depth must be >= 0 mm and shorter than the stylet");
  require(
      s.max_increment_mm > 0 && s.samples_per_link >= 1 && s.angle_tolerance_rad > 0 && s.max_iterations >= 1,
      "solver settings: increment > 0 mm, samples per link >= 1, tolerance > 0, iterations >= 1");
}

// Gauss-Legendre nodes and weights on [-1, 1]. The tissue springs integrate k/2 dist^2 along each rigid link;
// dist is about quadratic along a link in a curved channel, which this rule integrates to O(h^(2n)).
std::vector<std::pair<double, double>> gaussLegendreRule(int n) {
  std::vector<std::pair<double, double>> rule;
  for (int i = 0; i < n; ++i) {
    double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));  // then Newton on P_n
    double derivative = 1.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1, p1 = p2;
      }
      const double pn = n == 0 ? 1.0 : p1, pn_1 = n == 1 ? 1.0 : p0;
      derivative = n * (x * pn - pn_1) / (x * x - 1.0);
      const double step = pn / derivative;
      x -= step;
      if (std::abs(step) < 1e-15) break;
    }
    rule.emplace_back(x, 2.0 / ((1.0 - x * x) * derivative * derivative));
  }
  return rule;
}

}  // namespace

QuasiStaticStylet::QuasiStaticStylet(const StyletGeometry& geometry, const TissueParameters& tissue,
                                     const QuasiStaticSettings& settings)
    : geometry_((validate(geometry, tissue, settings), geometry)),
      tissue_(tissue),
      settings_(settings),
      chain_(geometry),
      channel_(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()) {
  const int links = chain_.linkCount();
  joint_stiffness_.resize(chain_.angleCount());
  for (int i = 0; i < links; ++i) {
    const bool shaft = i < geometry_.shaft_link_count;
    // A joint stands for the beam between link centres; the first articulated joint is a ceramic joint of
    // the articulated section, so its stiffness must not depend on how finely the shaft is cut.
    const double spacing = shaft ? geometry_.shaft_link_length_mm : geometry_.articulated_pitch_mm;
    const double ei =
        shaft ? geometry_.shaft_bending_stiffness_N_mm2 : geometry_.articulated_bending_stiffness_N_mm2;
    const double gj =
        shaft ? geometry_.shaft_torsion_stiffness_N_mm2 : geometry_.articulated_torsion_stiffness_N_mm2;
    joint_stiffness_.segment<3>(3 * i) << ei / spacing, ei / spacing, gj / spacing;
  }
  const double total = geometry_.totalLengthMm();
  for (int i = 0; i < links; ++i) {
    const double length = chain_.linkLengthMm(i);
    for (const auto& [node, weight] : gaussLegendreRule(settings_.samples_per_link)) {
      const double along = 0.5 * (node + 1.0) * length;
      samples_.push_back(
          {i, Eigen::Vector3d(0, 0, along), total - chain_.linkStartMm(i) - along, 0.5 * weight * length});
    }
  }
  for (int j = 0; j < 3; ++j) {
    const double angle =
        2.0 * std::numbers::pi * j / 3.0 - geometry_.tendon_angle_offset_rad + std::numbers::pi / 2;
    const Eigen::Vector3d radial(std::cos(angle), std::sin(angle), 0.0);
    tendon_routes_[j].push_back({-1, geometry_.shaft_tendon_radius_mm * radial});
    for (int i = 0; i < links; ++i) {
      const double length = chain_.linkLengthMm(i);
      const double radius =
          i < geometry_.shaft_link_count ? geometry_.shaft_tendon_radius_mm : geometry_.tendon_radius_mm(j);
      // Shaft tendons run in a continuous channel: via points at the joints, so the polyline follows the
      // shaft's bend without cutting corners (a setback there would add a link-length-dependent stiffness).
      // The articulated section's routing holes sit on disks either side of each ceramic joint.
      const double setback =
          i < geometry_.shaft_link_count ? 0.0 : geometry_.via_point_setback_fraction * length;
      tendon_routes_[j].push_back({i, radius * radial + Eigen::Vector3d(0, 0, setback)});
      tendon_routes_[j].push_back({i, radius * radial + Eigen::Vector3d(0, 0, length - setback)});
    }
  }
  wrenches_.resize(links);
  reset();
}

void QuasiStaticStylet::reset() {
  q_ = Eigen::VectorXd::Zero(chain_.angleCount());
  matrix_is_fresh_ = false;
  stage_travel_mm_ = 0.0;
  tensions_N_.setZero();
  equilibrium_tensions_N_.setZero();
  statistics_ = {};
  channel_ = TissueChannel(Eigen::Vector3d(0, 0, -tissue_.pre_inserted_depth_mm), Eigen::Vector3d::Zero());
  chain_.setConfiguration(baseZ(0.0), q_);
  previous_sample_positions_.clear();
  for (const Sample& s : samples_)
    previous_sample_positions_.push_back(chain_.stationPosition(s.link, s.station));
}

void QuasiStaticStylet::setTensions(const Eigen::Vector3d& tensions_N) {
  if (!tensions_N.allFinite() || (tensions_N.array() < 0).any())
    throw std::invalid_argument("tendon tensions must be finite and >= 0 N");
  tensions_N_ = tensions_N;
}

Eigen::Vector3d QuasiStaticStylet::tipPosition() const {
  const int last = chain_.linkCount() - 1;
  return chain_.stationPosition(last, Eigen::Vector3d(0, 0, chain_.linkLengthMm(last)));
}

Eigen::Vector3d QuasiStaticStylet::tipDirection() const {
  return chain_.linkRotation(chain_.linkCount() - 1).col(2);
}

Eigen::Vector3d QuasiStaticStylet::pathDirection() const {
  const auto& points = channel_.points();
  if (points.size() < 2) return tipDirection();
  return (points[points.size() - 1] - points[points.size() - 2]).normalized();
}

std::vector<Eigen::Vector3d> QuasiStaticStylet::centerline() const {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < chain_.linkCount(); ++i) points.push_back(chain_.linkOrigin(i));
  points.push_back(tipPosition());
  return points;
}

std::vector<Eigen::Vector3d> QuasiStaticStylet::tendonRoute(int tendon) const {
  std::vector<Eigen::Vector3d> points;
  const double base_z = baseZ(stage_travel_mm_);
  for (const ViaPoint& via : tendon_routes_.at(static_cast<std::size_t>(tendon))) {
    points.push_back(via.link < 0 ? Eigen::Vector3d(0, 0, base_z) + via.station
                                  : chain_.stationPosition(via.link, via.station));
  }
  return points;
}

std::vector<double> QuasiStaticStylet::articulatedTwist() const {
  std::vector<double> twist;
  const Eigen::Matrix3d& shaft_end = chain_.linkRotation(geometry_.shaft_link_count - 1);
  for (int i = geometry_.shaft_link_count; i < chain_.linkCount(); ++i) {
    const Eigen::Quaterniond relative(shaft_end.transpose() * chain_.linkRotation(i));
    // Swing-twist decomposition about the link axis.
    double angle = 2.0 * std::atan2(relative.z(), relative.w());
    if (angle > std::numbers::pi) angle -= 2.0 * std::numbers::pi;
    if (angle < -std::numbers::pi) angle += 2.0 * std::numbers::pi;
    twist.push_back(angle);
  }
  return twist;
}

double QuasiStaticStylet::insertionForce() const { return -tissue_force_N_.z(); }

void QuasiStaticStylet::advance(double travel_mm, double duration_s) {
  if (!std::isfinite(travel_mm) || !(std::isfinite(duration_s) && duration_s >= 0))
    throw std::invalid_argument("stage travel and duration must be finite, duration >= 0 s");
  const double remaining = geometry_.totalLengthMm() - insertedLengthMm() - travel_mm;
  if (remaining < geometry_.shaft_link_length_mm)  // the base clamp would reach the template
    throw std::runtime_error("multibody stylet: inserted to its full length (" +
                             std::to_string(insertedLengthMm() + travel_mm) + " mm of " +
                             std::to_string(geometry_.totalLengthMm()) + " mm)");
  if (insertedLengthMm() + travel_mm < 0)
    throw std::runtime_error("multibody stylet: retracted out of the tissue");
  const int increments =
      std::max(1, static_cast<int>(std::ceil(std::abs(travel_mm) / settings_.max_increment_mm - 1e-9)));
  const double start = stage_travel_mm_;
  for (int k = 1; k <= increments; ++k) {
    solveSubdividing(start + travel_mm * k / increments, duration_s / increments, equilibrium_tensions_N_,
                     tensions_N_, 0);
  }
}

void QuasiStaticStylet::solveSubdividing(double new_travel_mm, double duration_s,
                                         const Eigen::Vector3d& from_N, const Eigen::Vector3d& to_N,
                                         int depth) {
  const Eigen::VectorXd q_start = q_;
  const Eigen::Vector3d commanded = tensions_N_;
  const double start_travel_mm = stage_travel_mm_;
  tensions_N_ = to_N;
  try {
    solveIncrement(new_travel_mm, duration_s);
    equilibrium_tensions_N_ = to_N;
    tensions_N_ = commanded;
    return;
  } catch (const std::runtime_error&) {
    q_ = q_start;
    tensions_N_ = commanded;
    // Out of Newton's reach (a large tension step from rest, a tight turn): take the step in halves, both the
    // stage travel and the tension change. Nothing else has changed: the channel grows only on success.
    constexpr int kMaxHalvings = 6;
    if (depth >= kMaxHalvings) throw;
  }
  const double middle_travel_mm = 0.5 * (start_travel_mm + new_travel_mm);
  const Eigen::Vector3d middle_N = 0.5 * (from_N + to_N);
  solveSubdividing(middle_travel_mm, 0.5 * duration_s, from_N, middle_N, depth + 1);
  solveSubdividing(new_travel_mm, 0.5 * duration_s, middle_N, to_N, depth + 1);
}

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

void QuasiStaticStylet::factorGaussNewtonMatrix() {
  chain_.stationJacobians(station_links_, station_points_, jacobian_);
  hessian_ = joint_stiffness_.asDiagonal();
  for (std::size_t k = 0; k < station_links_.size(); ++k) {
    // A station on link i moves with joints 0..i only.
    const Eigen::Index columns = 3 * (station_links_[k] + 1);
    const auto block = jacobian_.block(3 * static_cast<Eigen::Index>(k), 0, 3, columns);
    hessian_.topLeftCorner(columns, columns).noalias() += block.transpose() * station_stiffness_[k] * block;
  }
  if (has_cutting_line_coupling_) {
    // Stations: ..., tip, start of the tip link. d(penalty force)/dq gains C (J_tip - J_start); the
    // residual's matrix gains -J_tip^T C (J_tip - J_start). Not symmetric: the cutting line is not a
    // potential.
    const Eigen::Index rows = jacobian_.rows();
    const Eigen::MatrixXd tip = jacobian_.middleRows(rows - 6, 3), start = jacobian_.bottomRows(3);
    hessian_.noalias() -= tip.transpose() * cutting_line_coupling_ * (tip - start);
  }
  gauss_newton_.compute(hessian_);
}

void QuasiStaticStylet::factorFiniteDifferenceJacobian(const Increment& inc) {
  const Eigen::VectorXd base_residual = residual_;
  Eigen::MatrixXd jacobian(q_.size(), q_.size());
  constexpr double kStepRad = 1e-7;
  for (Eigen::Index j = 0; j < q_.size(); ++j) {
    q_(j) += kStepRad;
    evaluateResidual(inc, false);
    jacobian.col(j) = (residual_ - base_residual) / kStepRad;
    q_(j) -= kStepRad;
  }
  residual_ = base_residual;
  exact_newton_.compute(jacobian);
}

void QuasiStaticStylet::solveIncrement(double new_travel_mm, double duration_s) {
  const Increment inc = prepareIncrement(new_travel_mm, duration_s);
  bool use_exact = false;
  double last_step = 0.0;
  int iteration = 0;
  // Modified Newton: the Gauss-Newton matrix of the increment's first iteration, refreshed while steps are
  // large (far from the solution the tendon forces' own stiffness, left out of it, matters) or slow. A step
  // that makes the residual worse is halved (backtracking). If that fails, or convergence stays slow (strong
  // tendon and cutting-direction coupling), exact Newton with a finite-difference Jacobian of the residual.
  constexpr int kExactNewtonAfter = 12;
  constexpr double kMaxStepRad = 0.05;  // a trust region: joint angles change little per increment
  Eigen::VectorXd q_before = q_, direction = Eigen::VectorXd::Zero(q_.size());
  double norm_before = std::numeric_limits<double>::infinity(), alpha = 1.0, first_norm = 0.0;
  // The previous increment's matrix is reused while it keeps converging fast (DESIGN.md section 4).
  bool need_matrix = !matrix_is_fresh_, refresh_exact = false;
  for (; iteration < settings_.max_iterations; ++iteration) {
    const bool build =
        !use_exact && (need_matrix || last_step > 1e-3 || (iteration > 0 && iteration % 8 == 0));
    evaluateResidual(inc, build);
    double norm = residual_.norm();
    if (iteration == 0) first_norm = norm;
    if (norm > norm_before) {
      if (alpha > 1.0 / 256) {
        alpha *= 0.5;
        q_ = q_before + alpha * direction;
        need_matrix = need_matrix || build;
        continue;
      }
      // Backtracking failed: the matrix is too poor. Back to the best point, with the exact Jacobian.
      q_ = q_before;
      evaluateResidual(inc, false);
      norm = norm_before;
      refresh_exact = true;
    }
    if (iteration == kExactNewtonAfter && !use_exact) refresh_exact = true;
    if (refresh_exact) {
      use_exact = true;
      refresh_exact = false;
      factorFiniteDifferenceJacobian(inc);
    } else if (build) {
      factorGaussNewtonMatrix();
    }
    need_matrix = false;
    if (build) matrix_is_fresh_ = true;
    direction = use_exact ? Eigen::VectorXd(exact_newton_.solve(-residual_))
                          : Eigen::VectorXd(gauss_newton_.solve(-residual_));
    last_step = direction.lpNorm<Eigen::Infinity>();
    if (!std::isfinite(last_step)) break;
    if (last_step > kMaxStepRad) direction *= kMaxStepRad / last_step;
    q_before = q_;
    norm_before = norm;
    alpha = 1.0;
    q_ += direction;
    if (last_step < settings_.angle_tolerance_rad) break;
  }
  constexpr int kReuseWhileIterationsAtMost = 3;
  if (iteration + 1 > kReuseWhileIterationsAtMost || use_exact) matrix_is_fresh_ = false;
  ++statistics_.increments;
  statistics_.newton_iterations += iteration + 1;
  if (!(last_step < settings_.angle_tolerance_rad) || !q_.allFinite()) {
    throw std::runtime_error(
        "multibody stylet: no equilibrium at stage travel " + std::to_string(new_travel_mm) + " mm after " +
        std::to_string(iteration) + " Newton iterations (last step " + std::to_string(last_step) +
        " rad, residual " + std::to_string(norm_before) + " of " + std::to_string(first_norm) + " N mm)");
  }
  stage_travel_mm_ = new_travel_mm;
  chain_.setConfiguration(inc.base_z, q_);
  if (inc.cutting) {
    // The cut follows the cutting line; the tip's small sideways offset from it is elastic deformation
    // of uncut tissue, not cut (appending it would let the offset accumulate once per increment).
    const Eigen::Vector3d cut_direction = (inc.start_direction + tipDirection()).normalized();
    const Eigen::Vector3d front = channel_.front();
    channel_.append(front + std::max(0.0, (tipPosition() - front).dot(cut_direction)) * cut_direction);
  }
  for (std::size_t i = 0; i < samples_.size(); ++i)
    previous_sample_positions_[i] = chain_.stationPosition(samples_[i].link, samples_[i].station);
}

}  // namespace stylet
