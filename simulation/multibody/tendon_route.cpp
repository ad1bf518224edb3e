#include "simulation/multibody/tendon_route.hpp"

#include <algorithm>
#include <cmath>

namespace stylet {

void computeTendonRouteForces(const std::vector<Eigen::Vector3d>& via, double proximal_tension_N,
                              double friction_coefficient, TendonRouteForces& out, double sliding) {
  out.force_N.assign(via.size(), Eigen::Vector3d::Zero());
  out.segments.clear();
  out.length_mm = 0.0;
  double tension = proximal_tension_N;
  Eigen::Vector3d previous_direction = Eigen::Vector3d::Zero();
  std::size_t previous_point = 0;
  for (std::size_t k = 1; k < via.size(); ++k) {
    const Eigen::Vector3d segment = via[k] - via[previous_point];
    const double length = segment.norm();
    if (length < 1e-12) continue;
    const Eigen::Vector3d direction = segment / length;
    if (previous_direction.squaredNorm() > 0.0 && friction_coefficient > 0.0) {
      const double turn = std::acos(std::clamp(previous_direction.dot(direction), -1.0, 1.0));
      tension *= std::exp(-sliding * friction_coefficient * turn);
    }
    // The segment pulls its two ends toward each other.
    out.force_N[previous_point] += tension * direction;
    out.force_N[k] -= tension * direction;
    out.segments.push_back({previous_point, k, tension, length, direction});
    out.length_mm += length;
    previous_direction = direction;
    previous_point = k;
  }
  out.distal_tension_N = tension;
}

}  // namespace stylet
