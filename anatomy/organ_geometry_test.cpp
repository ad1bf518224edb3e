#include "anatomy/organ_geometry.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

#include "anatomy/anatomy_scene.hpp"

namespace stylet {
namespace {

// A closed axis-aligned box as 12 triangles, counter-clockwise from outside.
TriangleMesh boxMesh(const Eigen::Vector3d& half) {
  TriangleMesh mesh;
  for (int i = 0; i < 8; ++i)
    mesh.vertices_mm.emplace_back((i & 1 ? 1 : -1) * half.x(), (i & 2 ? 1 : -1) * half.y(),
                                  (i & 4 ? 1 : -1) * half.z());
  mesh.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                    {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return mesh;
}

double boxSignedDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& half) {
  const Eigen::Vector3d q = p.cwiseAbs() - half;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

// The distance to an ellipsoid's surface by brute force: a fine grid of surface points, refined around the
// best.
double ellipsoidDistanceByGrid(const Eigen::Vector3d& y, const Eigen::Vector3d& e) {
  const double pi = 3.14159265358979323846;
  double best = 1e300, best_polar = 0, best_azimuth = 0, step = pi / 200;
  for (double polar = 0; polar <= pi; polar += step)
    for (double azimuth = 0; azimuth < 2 * pi; azimuth += step) {
      const Eigen::Vector3d x(e.x() * std::sin(polar) * std::cos(azimuth),
                              e.y() * std::sin(polar) * std::sin(azimuth), e.z() * std::cos(polar));
      if ((x - y).norm() < best) best = (x - y).norm(), best_polar = polar, best_azimuth = azimuth;
    }
  for (int round = 0; round < 30; ++round) {
    const double c_polar = best_polar, c_azimuth = best_azimuth;
    for (int i = -10; i <= 10; ++i)
      for (int j = -10; j <= 10; ++j) {
        const double polar = c_polar + i * step / 10, azimuth = c_azimuth + j * step / 10;
        const Eigen::Vector3d x(e.x() * std::sin(polar) * std::cos(azimuth),
                                e.y() * std::sin(polar) * std::sin(azimuth), e.z() * std::cos(polar));
        if ((x - y).norm() < best) best = (x - y).norm(), best_polar = polar, best_azimuth = azimuth;
      }
    step /= 5;
  }
  return best;
}

// The gradient against central differences of the distance itself.
void expectGradientMatches(const OrganGeometry& organ, const Eigen::Vector3d& p) {
  const SignedDistance d = organ.toPoint(p);
  const double h = 1e-6;
  for (int i = 0; i < 3; ++i) {
    Eigen::Vector3d step = Eigen::Vector3d::Zero();
    step[i] = h;
    const double numeric =
        (organ.toPoint(p + step).distance_mm - organ.toPoint(p - step).distance_mm) / (2 * h);
    EXPECT_NEAR(d.gradient[i], numeric, 1e-5) << "component " << i << " at " << p.transpose();
  }
  EXPECT_NEAR(d.gradient.norm(), 1.0, 1e-9);
}

TEST(OrganGeometry, ASphereGivesItsDistanceAndGradientInsideAndOut) {
  const auto sphere = makeSphereOrgan({1, 2, 3}, 4.0);
  EXPECT_NEAR(sphere->toPoint({1, 2, 10}).distance_mm, 3.0, 1e-12);
  EXPECT_NEAR(sphere->toPoint({1, 3, 3}).distance_mm, -3.0, 1e-12);
  expectGradientMatches(*sphere, {4, -1, 7});
  expectGradientMatches(*sphere, {1.5, 2.5, 2});
  EXPECT_NEAR(sphere->toSegment({-10, 2, 3 + 5}, {10, 2, 3 + 5}), 1.0, 1e-12);
}

TEST(OrganGeometry, ACapsuleMeasuresFromItsAxisSegment) {
  const auto capsule = makeCapsuleOrgan({0, 0, 0}, {0, 0, 10}, 2.0);
  EXPECT_NEAR(capsule->toPoint({5, 0, 4}).distance_mm, 3.0, 1e-12);
  EXPECT_NEAR(capsule->toPoint({0, 0, 15}).distance_mm, 3.0, 1e-12);  // beyond an end: a ball
  EXPECT_NEAR(capsule->toPoint({1, 0, 5}).distance_mm, -1.0, 1e-12);
  expectGradientMatches(*capsule, {3, 4, 12});
  // A segment crossing the capsule's end cap and one passing beside it.
  EXPECT_NEAR(capsule->toSegment({-6, 3, 5}, {6, 3, 5}), 1.0, 1e-9);
  EXPECT_NEAR(capsule->toSegment({-6, 0, 5}, {6, 0, 5}), -2.0, 1e-9);
}

TEST(OrganGeometry, AnEllipsoidsDistanceEqualsTheClosestSurfacePointFoundByBruteForce) {
  const Eigen::Vector3d radii(6, 3, 2);
  const Eigen::Matrix3d axes =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Vector3d center(10, -5, 40);
  const auto ellipsoid = makeEllipsoidOrgan(center, axes, radii);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-9, 9);
  for (int i = 0; i < 12; ++i) {
    const Eigen::Vector3d local(coordinate(random), coordinate(random) / 2, coordinate(random) / 3);
    const double inside = local.cwiseQuotient(radii).squaredNorm() < 1 ? -1.0 : 1.0;
    const double expected = inside * ellipsoidDistanceByGrid(local, radii);
    const Eigen::Vector3d p = center + axes * local;
    EXPECT_NEAR(ellipsoid->toPoint(p).distance_mm, expected, 1e-6) << local.transpose();
    expectGradientMatches(*ellipsoid, p);
  }
  // The centre and a point on the smallest axis' plane: the degenerate cases of the root.
  EXPECT_NEAR(ellipsoid->toPoint(center).distance_mm, -2.0, 1e-6);
  EXPECT_NEAR(ellipsoid->toPoint(center + axes * Eigen::Vector3d(1, 0.5, 0)).distance_mm,
              -ellipsoidDistanceByGrid({1, 0.5, 0}, radii), 1e-6);
}

TEST(OrganGeometry, AMeshGivesTheSignedDistanceOfTheSolidItBoundsAtFacesEdgesAndVertices) {
  const Eigen::Vector3d half(2, 3, 4);
  const auto box = makeMeshOrgan(boxMesh(half));
  std::mt19937 random(3);
  std::uniform_real_distribution<double> coordinate(-7, 7);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d p(coordinate(random), coordinate(random), coordinate(random));
    EXPECT_NEAR(box->toPoint(p).distance_mm, boxSignedDistance(p, half), 1e-9) << p.transpose();
  }
  // Nearest to a vertex and to an edge from outside (the face normal alone would give the wrong sign).
  EXPECT_NEAR(box->toPoint({3, 4, 5}).distance_mm, std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(box->toPoint({3, 4, 0}).distance_mm, std::sqrt(2.0), 1e-9);
  expectGradientMatches(*box, {3, 4, 5});
  expectGradientMatches(*box, {0.5, 0.2, 3.5});
}

// The distance from p to triangle abc by another route than the organ's: inside the triangle's prism the
// distance to its plane, else the nearest of its three edges.
double triangleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
  const Eigen::Vector3d q = p - n.dot(p - a) * n;
  const bool inside = (b - a).cross(q - a).dot(n) >= 0 && (c - b).cross(q - b).dot(n) >= 0 &&
                      (a - c).cross(q - c).dot(n) >= 0;
  if (inside) return std::abs(n.dot(p - a));
  const auto toEdge = [&p](const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
    const double t = std::clamp((p - u).dot(v - u) / (v - u).squaredNorm(), 0.0, 1.0);
    return (p - (u + t * (v - u))).norm();
  };
  return std::min({toEdge(a, b), toEdge(b, c), toEdge(c, a)});
}

// The tree's pruning (its own bounds on each volume, the guesses it starts from) never loses the nearest
// triangle: a 10^4-triangle mesh against every triangle, for points along a path and scattered.
TEST(OrganGeometry, AFineMeshsDistanceIsTheNearestOfAllItsTriangles) {
  const TriangleMesh surface = ellipsoidMesh({0, 0, 0}, {30, 18, 25}, 71, 71);
  const auto organ = makeMeshOrgan(surface);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> coordinate(-45, 45);
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d p =
        i < 150 ? Eigen::Vector3d(8.0 + 3.0 * std::sin(0.1 * i), -25.0, -40.0 + 0.5 * i)
                : Eigen::Vector3d(coordinate(random), coordinate(random), coordinate(random));
    double nearest = 1e300;
    for (const auto& t : surface.triangles)
      nearest = std::min(nearest, triangleDistance(p, surface.vertices_mm[t[0]], surface.vertices_mm[t[1]],
                                                   surface.vertices_mm[t[2]]));
    EXPECT_NEAR(std::abs(organ->toPoint(p).distance_mm), nearest, 1e-9) << p.transpose();
  }
}

TEST(OrganGeometry, SegmentsAreMeasuredWholeNotAtTheirEnds) {
  const auto ellipsoid = makeEllipsoidOrgan({0, 0, 0}, Eigen::Matrix3d::Identity(), {5, 3, 2});
  const auto mesh = makeMeshOrgan(boxMesh({2, 3, 4}));
  for (const OrganGeometry* organ : {ellipsoid.get(), mesh.get()}) {
    const Eigen::Vector3d a(-10, 4, 1), b(10, 3.5, 1.5);
    double sampled = 1e300;
    for (int i = 0; i <= 100000; ++i)
      sampled = std::min(sampled, organ->toPoint(a + (b - a) * (i / 1e5)).distance_mm);
    EXPECT_NEAR(organ->toSegment(a, b), sampled, 1e-6);
    EXPECT_LT(organ->toSegment(a, b), organ->toPoint(a).distance_mm - 1.0);
    EXPECT_LT(organ->toSegment({-10, 0, 0.5}, {10, 0, 0.5}), 0.0);  // straight through
  }
}

TEST(OrganGeometry, AMeshThatBoundsNoSolidIsRefusedWithWhy) {
  TriangleMesh open = boxMesh({1, 1, 1});
  open.triangles.pop_back();
  EXPECT_NE(meshProblem(open).find("not a closed surface"), std::string::npos);
  EXPECT_THROW(makeMeshOrgan(open), std::invalid_argument);
  TriangleMesh broken = boxMesh({1, 1, 1});
  broken.vertices_mm[3].x() = std::nan("");
  EXPECT_EQ(meshProblem(broken), "vertex 3 is not finite");
  EXPECT_EQ(meshProblem(TriangleMesh{}), "it has no triangles");
  EXPECT_EQ(meshProblem(ellipsoidMesh({0, 0, 0}, {1, 2, 3}, 12, 16)), "");
}

TEST(OrganGeometry, AnInsideOutOrPartlyFlippedMeshIsRefusedSayingWhich) {
  TriangleMesh inside_out = ellipsoidMesh({5, 0, 0}, {1, 2, 3}, 12, 16);
  for (auto& triangle : inside_out.triangles) std::swap(triangle[1], triangle[2]);
  EXPECT_NE(meshProblem(inside_out).find("inside out"), std::string::npos) << meshProblem(inside_out);
  EXPECT_THROW(makeMeshOrgan(inside_out), std::invalid_argument);
  TriangleMesh partly = boxMesh({1, 1, 1});
  std::swap(partly.triangles[2][1], partly.triangles[2][2]);
  EXPECT_NE(meshProblem(partly).find("not wound consistently"), std::string::npos) << meshProblem(partly);
  EXPECT_EQ(meshProblem(boxMesh({1, 1, 1})), "");
}

TEST(AnatomyScene, TheNeedlesClearanceIsItsSurfacesDistanceAlongTheWholeCenterline) {
  std::vector<OrganAtRisk> organs;
  OrganShape sphere;
  sphere.center_mm = {0, 10, 50};
  sphere.radius_mm = 5.0;
  organs.push_back(makeOrganAtRisk("bladder", sphere, 2.0));
  const AnatomyScene scene(std::move(organs), 0.5);
  // A needle that passed 3 mm from the sphere's surface at z = 50 and went on: its tip is far, its shaft not.
  const std::vector<Eigen::Vector3d> centerline = {{0, 0, 0}, {0, 2, 50}, {0, -10, 100}};
  EXPECT_NEAR(scene.needleClearance(0, centerline), 3.0 - 0.5, 1e-9);
  EXPECT_GT(scene.tipClearance(0, centerline.back()), 40.0);
}

}  // namespace
}  // namespace stylet
