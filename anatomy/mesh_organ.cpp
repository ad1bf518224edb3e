// A closed triangle surface as an organ: FCL's bounding-volume tree finds the nearest triangle; the sign
// comes from the angle-weighted pseudo-normal (Baerentzen and Aanaes) of the face, edge or vertex the nearest
// point lies on, which is exact for a closed surface where the face normal alone is not.

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/detail/gjk_solver_indep.h>
#include <fcl/narrowphase/detail/traversal/distance/mesh_shape_distance_traversal_node-inl.h>
#include <fcl/narrowphase/detail/traversal/traversal_recurse.h>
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

using MeshProbeNode = fcl::detail::MeshShapeDistanceTraversalNode<fcl::kIOSd, fcl::Sphered,
                                                                  fcl::detail::GJKSolver_indep<double>>;

// FCL's traversal of a mesh's tree for one point, in the mesh's frame: the bounding volumes tested as they
// are (fcl::distance's kIOS traversal copies and moves each one first, a third of a query's time) by the
// point's distance to their balls, and at the leaves the triangle's exact closest point in place of the
// general sphere-triangle test.
class PointDistanceNode final : public MeshProbeNode {
 public:
  Eigen::Vector3d point = Eigen::Vector3d::Zero();

  // A kIOS volume lies within a few balls and a box: the point is at least as far from it as from the
  // farthest of them (kIOS::distance uses the balls only, through a general pair loop).
  double BVTesting(int b1, int) const override {
    const fcl::kIOSd& bv = model1->getBV(b1).bv;
    double bound = 0.0;
    for (unsigned int i = 0; i < bv.num_spheres; ++i)
      bound = std::max(bound, (bv.spheres[i].o - point).norm() - bv.spheres[i].r);
    const Eigen::Vector3d local = bv.obb.axis.transpose() * (point - bv.obb.To);  // and within its box
    return std::max(bound, (local.cwiseAbs() - bv.obb.extent).cwiseMax(0.0).norm());
  }

  void leafTesting(int b1, int) const override {
    const int t = model1->getBV(b1).primitiveId();
    const fcl::Triangle& tri = tri_indices[t];
    const Eigen::Vector3d q = closestOnTriangle(point, vertices[tri[0]], vertices[tri[1]], vertices[tri[2]]);
    result->update((point - q).norm(), model1, model2, t, fcl::DistanceResultd::NONE, q, point);
  }
};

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
    // Every k-th triangle's centroid, about kSampledTriangles of them.
    const std::size_t stride = std::max<std::size_t>(1, mesh.triangles.size() / kSampledTriangles);
    for (std::size_t t = 0; t < mesh.triangles.size(); t += stride)
      sample_triangles_.push_back(static_cast<std::uint32_t>(t));
    sample_centroids_.resize(3, static_cast<Eigen::Index>(sample_triangles_.size()));
    for (std::size_t i = 0; i < sample_triangles_.size(); ++i) {
      const auto& tri = mesh.triangles[sample_triangles_[i]];
      sample_centroids_.col(static_cast<Eigen::Index>(i)) =
          (mesh.vertices_mm[tri[0]] + mesh.vertices_mm[tri[1]] + mesh.vertices_mm[tri[2]]) / 3.0;
    }
    Eigen::AlignedBox3d box;
    for (const Eigen::Vector3d& v : mesh.vertices_mm) box.extend(v);
    ball_ = {box.center(), 0.5 * box.diagonal().norm()};
  }

  BoundingBall boundingBall() const override { return ball_; }

  SignedDistance toPoint(const Eigen::Vector3d& p) const override {
    const fcl::DistanceRequestd request(true);
    fcl::DistanceResultd result;
    // Two guesses at the nearest triangle bound the distance from above, and FCL prunes every volume
    // farther than the better one: the last query's nearest (queries along a path or within one solve are
    // close to each other) and the nearest of a sparse sample of the triangles (for a query far from the
    // last one).
    std::uint32_t hint = last_triangle_.load(std::memory_order_relaxed);
    Eigen::Vector3d on_hint = closestOn(hint, p);
    Eigen::Index sample = 0;
    (sample_centroids_.colwise() - p).colwise().squaredNorm().minCoeff(&sample);
    if (const std::uint32_t guess = sample_triangles_[static_cast<std::size_t>(sample)]; guess != hint) {
      const Eigen::Vector3d on_guess = closestOn(guess, p);
      if ((p - on_guess).squaredNorm() < (p - on_hint).squaredNorm()) hint = guess, on_hint = on_guess;
    }
    result.update((p - on_hint).norm(), &tree_, &probe_, static_cast<int>(hint), 0, on_hint, p);
    // The node set up as fcl::detail::initialize would for a mesh at the identity (its declaration and
    // definition differ in FCL 0.7's headers, so that it cannot be called); the probe's bounding volume is
    // the point itself (computeBV would fit one to twelve points around it; kIOS distances use its balls).
    PointDistanceNode node;
    node.point = p;
    node.request = request;
    node.result = &result;
    node.model1 = &tree_;
    node.tf1 = fcl::Transform3d::Identity();
    node.model2 = &probe_;
    node.tf2 = fcl::Transform3d(fcl::Translation3d(p));
    node.vertices = tree_.vertices;
    node.tri_indices = tree_.tri_indices;
    node.model2_bv.num_spheres = 1;
    node.model2_bv.spheres[0].o = p;
    node.model2_bv.spheres[0].r = 0.0;
    node.model2_bv.obb.To = p;
    node.model2_bv.obb.extent.setZero();
    fcl::detail::distance(&node, nullptr, 2);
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
  static constexpr std::size_t kSampledTriangles = 128;

  Eigen::Vector3d closestOn(std::uint32_t t, const Eigen::Vector3d& p) const {
    const auto& tri = mesh_.triangles[t];
    return closestOnTriangle(p, mesh_.vertices_mm[tri[0]], mesh_.vertices_mm[tri[1]],
                             mesh_.vertices_mm[tri[2]]);
  }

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
  mutable std::atomic<std::uint32_t> last_triangle_{0};  ///< a hint only: any value gives the right answer
  std::vector<Eigen::Vector3d> face_normals_, vertex_normals_;
  std::map<EdgeKey, Eigen::Vector3d> edge_normals_;
  std::vector<std::uint32_t> sample_triangles_;
  Eigen::Matrix3Xd sample_centroids_;  ///< of sample_triangles_, one a column
};

}  // namespace

std::unique_ptr<OrganGeometry> makeMeshOrgan(const TriangleMesh& mesh) {
  if (const std::string problem = meshProblem(mesh); !problem.empty())
    throw std::invalid_argument("the mesh cannot bound an organ: " + problem);
  return std::make_unique<MeshOrgan>(mesh);
}

}  // namespace stylet
