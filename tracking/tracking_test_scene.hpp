#pragma once
// Test helper: the bench seen by the webcam, with a needle along an arc, rendered for the tracker tests.

#include <cmath>
#include <vector>

#include "render/bench_cameras.hpp"
#include "render/osmesa_renderer.hpp"
#include "tracking/tip_tracker.hpp"

namespace stylet::testing {

// A needle that leaves the template at the origin along +z and bends in the y-z plane with curvature
// kappa (1/mm, signed toward +y), inserted `length_mm` past the template; 120 mm of straight shaft behind.
inline std::vector<Eigen::Vector3d> arcNeedle(double kappa, double length_mm, double out_of_plane_mm = 0.0) {
  std::vector<Eigen::Vector3d> points{{0, 0, -120}};
  for (int i = 0; i <= 100; ++i) {
    const double s = length_mm * i / 100.0;
    const double y = std::abs(kappa) < 1e-12 ? 0.0 : (1.0 - std::cos(kappa * s)) / kappa;
    const double z = std::abs(kappa) < 1e-12 ? s : std::sin(kappa * s) / kappa;
    points.emplace_back(out_of_plane_mm * s / std::max(length_mm, 1e-9), y, z);
  }
  return points;
}

inline Scene benchScene(const std::vector<std::vector<Eigen::Vector3d>>& needles) {
  Scene scene;
  scene.background = {0.78f, 0.8f, 0.82f, 1.0f};
  scene.rectangles.push_back({{-45, 0, 110}, {0, 0, 1}, {0, 1, 0}, 200, 150, {0.82f, 0.82f, 0.8f, 1.0f}});
  for (const auto& points : needles)
    scene.tubes.push_back({points, 0.65, {0.16f, 0.16f, 0.18f, 1.0f}, true, true});
  scene.boxes.push_back(
      {{0, 0, 120}, {40, 70, 120}, Eigen::Quaterniond::Identity(), {0.93f, 0.9f, 0.8f, 0.3f}});
  return scene;
}

}  // namespace stylet::testing
