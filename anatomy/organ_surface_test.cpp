#include "anatomy/organ_surface.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace stylet {
namespace {

// The volume a closed surface bounds, positive when its triangles turn counter-clockwise seen from outside.
double enclosedVolume(const TriangleMesh& mesh) {
  double volume = 0.0;
  for (const auto& t : mesh.triangles)
    volume += mesh.vertices_mm[t[0]].dot(mesh.vertices_mm[t[1]].cross(mesh.vertices_mm[t[2]])) / 6.0;
  return volume;
}

// The shape's surface is closed, turns outward (its volume positive, within 1 % of `volume_mm3`) and has
// every vertex on the shape's own surface.
void expectTheSurfaceOf(const OrganShape& shape, double volume_mm3) {
  const TriangleMesh surface = organSurface(shape);
  EXPECT_EQ(meshProblem(surface), "");
  const OrganAtRisk organ = makeOrganAtRisk("organ", shape, 1.0);
  for (const Eigen::Vector3d& v : surface.vertices_mm)
    ASSERT_NEAR(organ.geometry->toPoint(v).distance_mm, 0.0, 1e-6);
  EXPECT_NEAR(enclosedVolume(surface), volume_mm3, 0.01 * volume_mm3);
}

TEST(OrganSurface, ASphereIsAClosedOutwardSurfaceOnItsSphere) {
  OrganShape sphere;
  sphere.center_mm = {1.0, -2.0, 30.0};
  sphere.radius_mm = 6.0;
  expectTheSurfaceOf(sphere, 4.0 / 3.0 * std::numbers::pi * 216.0);
}

TEST(OrganSurface, ARotatedEllipsoidKeepsItsAxes) {
  OrganShape ellipsoid;
  ellipsoid.kind = OrganShapeKind::ellipsoid;
  ellipsoid.center_mm = {5.0, 0.0, 80.0};
  ellipsoid.radii_mm = {20.0, 8.0, 5.0};
  ellipsoid.axes = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  expectTheSurfaceOf(ellipsoid, 4.0 / 3.0 * std::numbers::pi * 800.0);
}

TEST(OrganSurface, ACapsuleIsACylinderBetweenTwoHemispheres) {
  OrganShape capsule;
  capsule.kind = OrganShapeKind::capsule;
  capsule.start_mm = {0.0, 10.0, 20.0};
  capsule.end_mm = {30.0, 10.0, 60.0};  // 50 mm long, oblique
  capsule.radius_mm = 4.0;
  expectTheSurfaceOf(capsule, std::numbers::pi * 16.0 * 50.0 + 4.0 / 3.0 * std::numbers::pi * 64.0);
}

TEST(OrganSurface, AMeshOrganIsDrawnWithItsOwnTriangles) {
  OrganShape shape;
  shape.kind = OrganShapeKind::mesh;
  shape.mesh = std::make_shared<TriangleMesh>(ellipsoidMesh({0, 0, 50}, {10, 5, 5}, 6, 8));
  const TriangleMesh surface = organSurface(shape);
  EXPECT_EQ(surface.vertices_mm, shape.mesh->vertices_mm);
  EXPECT_EQ(surface.triangles, shape.mesh->triangles);
}

}  // namespace
}  // namespace stylet
