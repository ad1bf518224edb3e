#pragma once
/// @file
/// The bench as the renderer sees it: a table, the translucent phantom block (z from 0 to 240 mm, the gel
/// of the paper's experiments), the template plate in front of it, and the stylet from its shape: for the
/// camera the needle as one dark tube along the centerline (the stylet inside its plastic needle), for
/// videos each link, routing disk and tendon.

#include "render/scene.hpp"
#include "simulation/plant_shape.hpp"

namespace stylet {

/// Table, phantom and template.
void addBenchFixtures(Scene& scene);
/// The needle as the camera sees it: a dark tube along `centerline_mm`.
void addCameraNeedle(Scene& scene, const std::vector<Eigen::Vector3d>& centerline_mm, double radius_mm);
/// Every body and tendon of the shape (the centerline when the plant has no bodies).
void addDetailedStylet(Scene& scene, const PlantShape& shape);

}  // namespace stylet
