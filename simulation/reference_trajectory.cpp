#include "simulation/reference_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace stylet {
namespace {

// Interpolates linearly between knots (increasing), clamping outside.
Eigen::Vector3d interpolate(const std::vector<double>& knots, const std::vector<Eigen::Vector3d>& values,
                            double at) {
  if (at <= knots.front()) return values.front();
  if (at >= knots.back()) return values.back();
  const auto upper = std::upper_bound(knots.begin(), knots.end(), at);
  const std::size_t i = static_cast<std::size_t>(upper - knots.begin());
  const double w = (at - knots[i - 1]) / (knots[i] - knots[i - 1]);
  return (1.0 - w) * values[i - 1] + w * values[i];
}

}  // namespace

ReferenceTrajectory::ReferenceTrajectory(const ReferenceSpec& spec) : spec_(spec) {
  const double two_pi = 2.0 * std::numbers::pi;
  switch (spec_.type) {
    case ReferenceType::fixed:
    case ReferenceType::anatomy_target:
      path_ = [target = spec_.target_mm](double) { return target; };
      break;
    case ReferenceType::line:
      path_ = [s = spec_](double t) -> Eigen::Vector3d { return s.start_mm + t * s.velocity_mm_per_s; };
      break;
    case ReferenceType::helix: {
      if (!(spec_.pitch_mm > 0.0 && spec_.radius_mm >= 0.0 && spec_.speed_mm_per_s > 0.0)) {
        throw std::invalid_argument("helix needs pitch > 0 mm, radius >= 0 mm and speed > 0 mm/s");
      }
      // A circular helix q(phi) = (r cos phi, r sin phi, c phi), c = pitch / 2 pi, tilted about x by
      // beta = atan(r / c) so that its tangent at the start is +z: constant curvature r / (r^2 + c^2) from t
      // = 0.
      const double c = spec_.pitch_mm / two_pi;
      const double length_per_rad = std::hypot(spec_.radius_mm, c);
      const double beta = std::atan2(spec_.radius_mm, c);
      path_ = [s = spec_, c, length_per_rad, beta](double t) -> Eigen::Vector3d {
        const double phi = s.speed_mm_per_s * t / length_per_rad;
        const Eigen::Vector3d q(s.radius_mm * (std::cos(phi) - 1.0), s.radius_mm * std::sin(phi), c * phi);
        return s.start_mm + Eigen::Vector3d(q.x(), q.y() * std::cos(beta) - q.z() * std::sin(beta),
                                            q.y() * std::sin(beta) + q.z() * std::cos(beta));
      };
      break;
    }
    case ReferenceType::arc: {
      // The constant-curvature arc from the start, tangent to start_direction, that ends at the target: the
      // path a fixed target needs under the paper's constant-curvature assumption. It holds at the target.
      if (!(spec_.speed_mm_per_s > 0.0) || spec_.start_direction.norm() < 1e-9)
        throw std::invalid_argument("arc needs speed > 0 mm/s and a non-zero start direction");
      const Eigen::Vector3d d = spec_.start_direction.normalized(), w = spec_.target_mm - spec_.start_mm;
      const double axial = w.dot(d);
      const Eigen::Vector3d lateral_vector = w - axial * d;
      const double lateral = lateral_vector.norm();
      if (!(axial > 0.0)) throw std::invalid_argument("arc target must lie ahead of the start");
      if (lateral < 1e-9) {
        const double length = axial;
        path_ = [s = spec_, d, length](double t) -> Eigen::Vector3d {
          return s.start_mm + std::min(s.speed_mm_per_s * t, length) * d;
        };
        break;
      }
      const Eigen::Vector3d n = lateral_vector / lateral;
      const double radius = (axial * axial + lateral * lateral) / (2.0 * lateral);
      const double length = radius * 2.0 * std::atan2(lateral, axial);
      path_ = [s = spec_, d, n, radius, length](double t) -> Eigen::Vector3d {
        const double angle = std::min(s.speed_mm_per_s * t, length) / radius;
        return s.start_mm + radius * std::sin(angle) * d + radius * (1.0 - std::cos(angle)) * n;
      };
      break;
    }
    case ReferenceType::sinusoid:
      if (!(spec_.wavelength_mm.array() > 0.0).all())
        throw std::invalid_argument("sinusoid wavelengths must be > 0 mm");
      path_ = [s = spec_, two_pi](double t) -> Eigen::Vector3d {
        const double z = s.axial_speed_mm_per_s * t;
        const double w = std::max(z - s.straight_depth_mm, 0.0);
        return s.start_mm +
               Eigen::Vector3d(s.amplitude_mm.x() * (1.0 - std::cos(two_pi * w / s.wavelength_mm.x())),
                               s.amplitude_mm.y() * (1.0 - std::cos(two_pi * w / s.wavelength_mm.y())), z);
      };
      break;
    case ReferenceType::polyline: {
      if (spec_.waypoints_mm.size() < 2) throw std::invalid_argument("polyline needs at least 2 waypoints");
      if (!(spec_.speed_mm_per_s > 0.0)) throw std::invalid_argument("polyline speed must be > 0 mm/s");
      std::vector<double> cumulative_length_mm{0.0};  // arc length at each waypoint
      for (std::size_t i = 1; i < spec_.waypoints_mm.size(); ++i) {
        const double length = (spec_.waypoints_mm[i] - spec_.waypoints_mm[i - 1]).norm();
        if (length <= 0.0) throw std::invalid_argument("polyline waypoints must be distinct");
        cumulative_length_mm.push_back(cumulative_length_mm.back() + length);
      }
      path_ = [lengths = std::move(cumulative_length_mm), points = spec_.waypoints_mm,
               speed = spec_.speed_mm_per_s](double t) { return interpolate(lengths, points, speed * t); };
      break;
    }
    case ReferenceType::waypoints_csv:
      if (spec_.times_s.empty() || spec_.times_s.size() != spec_.points_mm.size()) {
        throw std::invalid_argument("waypoint table needs at least one row");
      }
      for (std::size_t i = 1; i < spec_.times_s.size(); ++i) {
        if (!(spec_.times_s[i] > spec_.times_s[i - 1]))
          throw std::invalid_argument("waypoint times must increase");
      }
      path_ = [times = spec_.times_s, points = spec_.points_mm](double t) {
        return interpolate(times, points, t);
      };
      break;
  }
}

Eigen::Vector3d ReferenceTrajectory::positionAt(double time_s) const {
  return path_(std::min(time_s, spec_.end_time_s));
}

void ReferenceTrajectory::sample(double start_time_s, double step_s, Eigen::Matrix3Xd& out) const {
  for (Eigen::Index i = 0; i < out.cols(); ++i)
    out.col(i) = positionAt(start_time_s + static_cast<double>(i) * step_s);
}

void readWaypointsCsv(const std::string& path, std::vector<double>& times_s,
                      std::vector<Eigen::Vector3d>& points_mm) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open waypoint file");
  times_s.clear();
  points_mm.clear();
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty() || line[0] == '#') continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    double v[4];
    int count = 0;
    while (count < 4 && fields >> v[count]) ++count;
    std::string rest;
    if (count != 4 || (fields >> rest)) {
      if (line_number == 1 && times_s.empty()) continue;  // header
      throw std::runtime_error(path + ":" + std::to_string(line_number) +
                               ": expected 4 numbers time_s,x_mm,y_mm,z_mm");
    }
    for (double x : v) {
      if (!std::isfinite(x))
        throw std::runtime_error(path + ":" + std::to_string(line_number) + ": non-finite value");
      if (std::abs(x) > 1e7)
        throw std::runtime_error(path + ":" + std::to_string(line_number) + ": a value beyond 1e7 (s or mm)");
    }
    if (!times_s.empty() && !(v[0] > times_s.back())) {
      throw std::runtime_error(path + ":" + std::to_string(line_number) + ": time_s must increase");
    }
    times_s.push_back(v[0]);
    points_mm.emplace_back(v[1], v[2], v[3]);
  }
  if (times_s.empty()) throw std::runtime_error(path + ": no waypoints");
}

}  // namespace stylet
