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
  require(t.lateral_damping_N_s_per_mm2 >= 0 && t.axial_friction_N_per_mm >= 0 && t.cutting_force_N >= 0 &&
              t.coulomb_friction_coefficient >= 0,
          "tissue damping, friction and cutting force must be >= 0");
  require(t.tip_lateral_stiffness_N_per_mm > 0 && t.guide_stiffness_N_per_mm2 > 0 &&
              t.tip_off_axis_stiffness_factor_mm2 > 0,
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

std::vector<double> linkLengths(const StyletGeometry& g) {
  std::vector<double> lengths(g.shaft_link_count, g.shaft_link_length_mm);
  lengths.insert(lengths.end(), g.articulated_link_count, g.articulated_pitch_mm);
  return lengths;
}

}  // namespace

QuasiStaticStylet::QuasiStaticStylet(const StyletGeometry& geometry, const TissueParameters& tissue,
                                     const QuasiStaticSettings& settings)
    : geometry_((validate(geometry, tissue, settings), geometry)),
      tissue_(tissue),
      settings_(settings),
      chain_(linkLengths(geometry)),
      channel_(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()) {
  const int links = chain_.linkCount();
  joint_stiffness_.resize(chain_.angleCount());
  const StyletGeometry& g = geometry_;
  const double h = g.shaft_link_length_mm, pitch = g.articulated_pitch_mm;
  for (int i = 0; i < links; ++i) {
    // A joint stands for the beam between the centres of its two links: its compliance is the sum of the
    // half links' (length / EI). The base joint has only the first link's half (the clamp is rigid). The
    // first articulated joint is a ceramic joint of the articulated section, one pitch of it, in series with
    // the last shaft link's half; without that half the shaft would miss h/2 of its bending at the
    // junction, an error of the order of the link length.
    double bending_compliance = 0.0, torsion_compliance = 0.0;  // [1/(N mm)]
    const auto add = [&](double length_mm, bool shaft) {
      bending_compliance +=
          length_mm / (shaft ? g.shaft_bending_stiffness_N_mm2 : g.articulated_bending_stiffness_N_mm2);
      torsion_compliance +=
          length_mm / (shaft ? g.shaft_torsion_stiffness_N_mm2 : g.articulated_torsion_stiffness_N_mm2);
    };
    if (i < g.shaft_link_count) {
      add(i == 0 ? 0.5 * h : h, true);
    } else if (i == g.shaft_link_count) {
      add(0.5 * h, true);
      add(pitch, false);
    } else {
      add(pitch, false);
    }
    joint_stiffness_.segment<3>(3 * i) << 1.0 / bending_compliance, 1.0 / bending_compliance,
        1.0 / torsion_compliance;
  }
  gauss_rule_ = gaussLegendreRule(settings_.samples_per_link);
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
      if (geometry_.junction_disk && i == geometry_.shaft_link_count - 1) {
        // A routing disk at the shaft's end: the tendon reaches the articulated channel's radius before the
        // first articulated joint, which then takes the tendon's moment like the others.
        const double disk_setback = geometry_.via_point_setback_fraction * geometry_.articulated_pitch_mm;
        tendon_routes_[j].push_back(
            {i, geometry_.tendon_radius_mm(j) * radial + Eigen::Vector3d(0, 0, length - disk_setback)});
        continue;
      }
      tendon_routes_[j].push_back({i, radius * radial + Eigen::Vector3d(0, 0, length - setback)});
    }
  }
  loads_.resize(links);
  force_derivatives_.resize(links);
  reset();
}

void QuasiStaticStylet::reset() {
  q_ = Eigen::VectorXd::Zero(chain_.angleCount());
  matrix_is_fresh_ = false;
  stage_travel_mm_ = 0.0;
  last_increment_change_ = Eigen::VectorXd::Zero(chain_.angleCount());
  last_increment_travel_mm_ = 0.0;
  tensions_N_.setZero();
  equilibrium_tensions_N_.setZero();
  tendon_sliding_.setOnes();
  statistics_ = {};
  channel_ = TissueChannel(Eigen::Vector3d(0, 0, -tissue_.pre_inserted_depth_mm), Eigen::Vector3d::Zero());
  chain_.setConfiguration(baseZ(0.0), q_);
  rememberLinkPoses();
  placeSamples(insertedLengthMm());
}

void QuasiStaticStylet::rememberLinkPoses() {
  previous_link_origin_.resize(chain_.linkCount());
  previous_link_rotation_.resize(chain_.linkCount());
  for (int i = 0; i < chain_.linkCount(); ++i) {
    previous_link_origin_[i] = chain_.linkOrigin(i);
    previous_link_rotation_[i] = chain_.linkRotation(i);
  }
}

void QuasiStaticStylet::placeSamples(double inserted_mm) {
  // Gauss points on each link, and on each side of the tissue surface separately where a link crosses it:
  // the springs jump there (guide to tissue), and a rule across the jump would be first order in the spacing.
  samples_.clear();
  const double total = geometry_.totalLengthMm();
  const auto place = [&](int link, double from_mm, double to_mm) {
    for (const auto& [node, weight] : gauss_rule_) {
      const double along = from_mm + 0.5 * (node + 1.0) * (to_mm - from_mm);
      samples_.push_back({link, Eigen::Vector3d(0, 0, along), total - chain_.linkStartMm(link) - along,
                          0.5 * weight * (to_mm - from_mm)});
    }
  };
  for (int i = 0; i < chain_.linkCount(); ++i) {
    const double length = chain_.linkLengthMm(i);
    const double surface_mm = total - chain_.linkStartMm(i) - inserted_mm;  // along the link
    if (surface_mm > 1e-9 && surface_mm < length - 1e-9) {
      place(i, 0.0, surface_mm);
      place(i, surface_mm, length);
    } else {
      place(i, 0.0, length);
    }
  }
}

void QuasiStaticStylet::setTipLoad(const Eigen::Vector3d& force_N) {
  if (!force_N.allFinite()) throw std::invalid_argument("the tip load must be finite");
  tip_load_N_ = force_N;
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
  const double start = stage_travel_mm_;
  if (geometry_.tendon_friction_hysteresis) {
    // A tendon slides the way its tension last changed; at a constant tension it stays as it was.
    for (int j = 0; j < 3; ++j) {
      if (tensions_N_(j) != equilibrium_tensions_N_(j))
        tendon_sliding_(j) = tensions_N_(j) > equilibrium_tensions_N_(j) ? 1.0 : -1.0;
    }
  }
  if (travel_mm != 0.0 && tensions_N_ != equilibrium_tensions_N_) {
    // The tensions change at the start of the step (a zero-order hold, as the host commands them): the
    // stylet bends in place against the uncut tissue first, then cuts at constant tensions. Bending
    // within the first increment instead would cut that increment along a half-bent heading, an error of
    // the order of the increment in the whole path.
    solveSubdividing(start, 0.0, equilibrium_tensions_N_, tensions_N_, 0);
  }
  const int increments =
      std::max(1, static_cast<int>(std::ceil(std::abs(travel_mm) / settings_.max_increment_mm - 1e-9)));
  for (int k = 1; k <= increments; ++k) {
    solveSubdividing(start + travel_mm * k / increments, duration_s / increments, equilibrium_tensions_N_,
                     tensions_N_, 0);
  }
}

}  // namespace stylet
