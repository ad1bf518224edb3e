#include "render/bench_scene.hpp"

namespace stylet {
namespace {

const Rgba kNeedleColour{0.16f, 0.16f, 0.18f, 1.0f};

}  // namespace

void addBenchFixtures(Scene& scene) {
  scene.background = {0.78f, 0.8f, 0.82f, 1.0f};
  scene.rectangles.push_back({{-45, 0, 110}, {0, 0, 1}, {0, 1, 0}, 220, 160, {0.82f, 0.82f, 0.8f, 1.0f}});
  scene.boxes.push_back(
      {{0, 0, 120}, {40, 70, 120}, Eigen::Quaterniond::Identity(), {0.93f, 0.9f, 0.8f, 0.3f}});
  scene.boxes.push_back(
      {{0, 0, -6}, {44, 74, 4}, Eigen::Quaterniond::Identity(), {0.97f, 0.97f, 0.97f, 0.35f}});
}

void addCameraNeedle(Scene& scene, const std::vector<Eigen::Vector3d>& centerline_mm, double radius_mm) {
  scene.tubes.push_back({centerline_mm, radius_mm > 0.0 ? radius_mm : 0.65, kNeedleColour, true, true});
}

void addDetailedStylet(Scene& scene, const PlantShape& shape) {
  if (shape.bodies.empty()) {
    scene.tubes.push_back({shape.centerline_mm,
                           shape.centerline_radius_mm > 0.0 ? shape.centerline_radius_mm : 0.65,
                           kNeedleColour, true, false});
  } else {
    for (const ShapeBody& body : shape.bodies) {
      const Eigen::Vector3d axis = body.orientation * Eigen::Vector3d::UnitZ();
      const bool disk = body.kind == ShapeBody::Kind::disk;
      const Rgba colour = disk ? Rgba{0.9f, 0.75f, 0.3f, 1.0f} : Rgba{0.55f, 0.57f, 0.6f, 1.0f};
      scene.tubes.push_back(
          {{body.position_mm, body.position_mm + body.length_mm * axis}, body.radius_mm, colour, true});
    }
  }
  const Rgba tendon_colours[3] = {
      {0.85f, 0.15f, 0.1f, 1.0f}, {0.1f, 0.6f, 0.15f, 1.0f}, {0.15f, 0.3f, 0.85f, 1.0f}};
  for (std::size_t j = 0; j < shape.tendons_mm.size(); ++j)
    scene.tubes.push_back({shape.tendons_mm[j], 0.12, tendon_colours[j % 3], false});
}

}  // namespace stylet
