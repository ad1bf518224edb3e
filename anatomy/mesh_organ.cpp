// A closed triangle surface as an organ: FCL's bounding-volume tree finds the nearest triangle; the sign
// comes from the angle-weighted pseudo-normal (Baerentzen and Aanaes) of the face, edge or vertex the nearest
// point lies on, which is exact for a closed surface where the face normal alone is not.

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/detail/gjk_solver_indep.h>
#include <fcl/narrowphase/distance.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

#include "anatomy/organ_geometry.hpp"

namespace stylet {

namespace {

using EdgeKey = std::pair<std::uint32_t, std::uint32_t>;

// The point of triangle abc nearest to p (by the region of the triangle's plane p projects into).
Eigen::Vector3d closestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                  const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + d1 / (d1 - d3) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denominator = 1.0 / (va + vb + vc);
  return a + ab * (vb * denominator) + ac * (vc * denominator);
}
EdgeKey edgeKey(std::uint32_t u, std::uint32_t v) { return {std::min(u, v), std::max(u, v)}; }

class MeshOrgan final : public OrganGeometry {
 public:
  explicit MeshOrgan(const TriangleMesh& mesh) : mesh_(mesh) {
    std::vector<fcl::Vector3d> points(mesh.vertices_mm.begin(), mesh.vertices_mm.end());
    std::vector<fcl::Triangle> triangles;
    triangles.reserve(mesh.triangles.size());
    for (const auto& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
    tree_.beginModel(static_cast<int>(triangles.size()), static_cast<int>(points.size()));
    tree_.addSubModel(points, triangles);
    tree_.endModel();
    tree_.computeLocalAABB();
    computePseudoNormals();
    Eigen::AlignedBox3d box;
    for (const Eigen::Vector3d& v : mesh.vertices_mm) box.extend(v);
    ball_ = {box.center(), 0.5 * box.diagonal().norm()};
  }

  BoundingBall boundingBall() const override { return ball_; }

  SignedDistance toPoint(const Eigen::Vector3d& p) const override {
    fcl::DistanceRequestd request(true, true);
    request.gjk_solver_type = fcl::GST_INDEP;
    fcl::DistanceResultd result;
    // The triangle nearest to the last query point bounds this one's distance: FCL then prunes every
    // volume farther than that (queries along a path or within one solve are close to each other).
    const std::uint32_t hint = last_triangle_.load(std::memory_order_relaxed);
    const auto& tri = mesh_.triangles[hint];
    const Eigen::Vector3d on_hint =
        closestOnTriangle(p, mesh_.vertices_mm[tri[0]], mesh_.vertices_mm[tri[1]], mesh_.vertices_mm[tri[2]]);
    result.update((p - on_hint).norm() - kProbeRadiusMm, &tree_, &probe_, static_cast<int>(hint), 0, on_hint,
                  p);
    fcl::distance<fcl::detail::GJKSolver_indep<double>>(&tree_, fcl::Transform3d::Identity(), &probe_,
                                                        fcl::Transform3d(fcl::Translation3d(p)), &solver_,
                                                        request, result);
    last_triangle_.store(static_cast<std::uint32_t>(result.b1), std::memory_order_relaxed);
    const Eigen::Vector3d nearest = result.nearest_points[0];
    const Eigen::Vector3d offset = p - nearest;
    const double norm = offset.norm();
    const Eigen::Vector3d normal = pseudoNormalAt(static_cast<std::size_t>(result.b1), nearest);
    const bool inside = offset.dot(normal) < 0.0;
    SignedDistance d;
    d.distance_mm = inside ? -norm : norm;
    d.gradient = norm > 1e-12 ? Eigen::Vector3d((inside ? -1.0 : 1.0) / norm * offset) : normal;
    return d;
  }

  double toSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const override {
    const double length = (b - a).norm();
    if (length < 1e-9) return toPoint(a).distance_mm;
    const double end_distance = std::min(toPoint(a).distance_mm, toPoint(b).distance_mm);
    if (end_distance < 0.0) return end_distance;  // an end inside: the segment crosses the surface there
    const fcl::Capsuled segment(kProbeRadiusMm, length);  // along its z, centred
    fcl::Transform3d pose = fcl::Transform3d::Identity();
    pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), b - a).toRotationMatrix();
    pose.translation() = 0.5 * (a + b);
    fcl::DistanceRequestd request(false);
    request.gjk_solver_type = fcl::GST_LIBCCD;
    fcl::DistanceResultd result;
    const double distance =
        fcl::distance(&tree_, fcl::Transform3d::Identity(), &segment, pose, request, result);
    if (distance > 0.0) return std::min(end_distance, distance + kProbeRadiusMm);
    // Both ends outside and the segment through the surface: inside somewhere between; the sampled depth.
    double deepest = -1e-9;
    for (int i = 1; i < 64; ++i) deepest = std::min(deepest, toPoint(a + (b - a) * (i / 64.0)).distance_mm);
    return deepest;
  }

 private:
  static constexpr double kProbeRadiusMm = 1e-6;

  void computePseudoNormals() {
    const auto& v = mesh_.vertices_mm;
    face_normals_.resize(mesh_.triangles.size());
    vertex_normals_.assign(v.size(), Eigen::Vector3d::Zero());
    for (std::size_t t = 0; t < mesh_.triangles.size(); ++t) {
      const auto& tri = mesh_.triangles[t];
      const Eigen::Vector3d n = (v[tri[1]] - v[tri[0]]).cross(v[tri[2]] - v[tri[0]]).normalized();
      face_normals_[t] = n;
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d e1 = (v[tri[(k + 1) % 3]] - v[tri[k]]).normalized();
        const Eigen::Vector3d e2 = (v[tri[(k + 2) % 3]] - v[tri[k]]).normalized();
        vertex_normals_[tri[k]] += std::acos(std::clamp(e1.dot(e2), -1.0, 1.0)) * n;
        edge_normals_.try_emplace(edgeKey(tri[k], tri[(k + 1) % 3]), Eigen::Vector3d::Zero()).first->second +=
            n;
      }
    }
  }

  // The pseudo-normal of the feature of triangle t that `q` (its nearest point) lies on.
  Eigen::Vector3d pseudoNormalAt(std::size_t t, const Eigen::Vector3d& q) const {
    const auto& tri = mesh_.triangles[t];
    const Eigen::Vector3d& a = mesh_.vertices_mm[tri[0]];
    const Eigen::Vector3d ab = mesh_.vertices_mm[tri[1]] - a, ac = mesh_.vertices_mm[tri[2]] - a, aq = q - a;
    const double d00 = ab.dot(ab), d01 = ab.dot(ac), d11 = ac.dot(ac), d20 = aq.dot(ab), d21 = aq.dot(ac);
    const double denominator = d00 * d11 - d01 * d01;
    const double w1 = (d11 * d20 - d01 * d21) / denominator, w2 = (d00 * d21 - d01 * d20) / denominator;
    const double barycentric[3] = {1.0 - w1 - w2, w1, w2};
    constexpr double kOnFeature = 1e-7;
    int zeros = 0;
    for (double w : barycentric) zeros += w < kOnFeature ? 1 : 0;
    if (zeros == 2) {  // a vertex
      for (int k = 0; k < 3; ++k)
        if (barycentric[k] >= kOnFeature) return vertex_normals_[tri[k]];
    }
    if (zeros == 1) {  // an edge: the two vertices with weight
      for (int k = 0; k < 3; ++k)
        if (barycentric[k] < kOnFeature) return edge_normals_.at(edgeKey(tri[(k + 1) % 3], tri[(k + 2) % 3]));
    }
    return face_normals_[t];
  }

  TriangleMesh mesh_;
  BoundingBall ball_;
  fcl::BVHModel<fcl::kIOSd> tree_;
  fcl::Sphered probe_{kProbeRadiusMm};
  fcl::detail::GJKSolver_indep<double> solver_;
  mutable std::atomic<std::uint32_t> last_triangle_{0};  ///< a hint only: any value gives the right answer
  std::vector<Eigen::Vector3d> face_normals_, vertex_normals_;
  std::map<EdgeKey, Eigen::Vector3d> edge_normals_;
};

}  // namespace

std::unique_ptr<OrganGeometry> makeMeshOrgan(const TriangleMesh& mesh) {
  if (const std::string problem = meshProblem(mesh); !problem.empty())
    throw std::invalid_argument("the mesh cannot bound an organ: " + problem);
  return std::make_unique<MeshOrgan>(mesh);
}

}  // namespace stylet
