#include "render/scene_mesh.hpp"

#include <cmath>
#include <numbers>

namespace stylet {
namespace {

struct Pattern {
  float u = 0.0f, v = 0.0f, w = 0.0f;
  Rgba second;
};

// Appends triangles to one of the two vertex lists.
class TriangleSink {
 public:
  explicit TriangleSink(std::vector<float>& out) : out_(out) {}
  void vertex(const Eigen::Vector3d& p, const Eigen::Vector3d& n, const Rgba& c,
              const Pattern& pattern = {}) {
    const float values[kSceneVertexFloats] = {float(p.x()),
                                              float(p.y()),
                                              float(p.z()),
                                              float(n.x()),
                                              float(n.y()),
                                              float(n.z()),
                                              c.r,
                                              c.g,
                                              c.b,
                                              c.a,
                                              pattern.u,
                                              pattern.v,
                                              pattern.w,
                                              pattern.second.r,
                                              pattern.second.g,
                                              pattern.second.b,
                                              pattern.second.a};
    out_.insert(out_.end(), values, values + kSceneVertexFloats);
  }
  void triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                const Eigen::Vector3d& na, const Eigen::Vector3d& nb, const Eigen::Vector3d& nc,
                const Rgba& colour) {
    vertex(a, na, colour);
    vertex(b, nb, colour);
    vertex(c, nc, colour);
  }

 private:
  std::vector<float>& out_;
};

Eigen::Vector3d anyPerpendicular(const Eigen::Vector3d& axis) {
  const Eigen::Vector3d helper =
      std::abs(axis.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return axis.cross(helper).normalized();
}

void addDisc(TriangleSink& sink, const Eigen::Vector3d& center, const Eigen::Vector3d& normal,
             const Eigen::Vector3d& e1, const Eigen::Vector3d& e2, double radius, int sides,
             const Rgba& colour) {
  for (int s = 0; s < sides; ++s) {
    const double a0 = 2.0 * std::numbers::pi * s / sides, a1 = 2.0 * std::numbers::pi * (s + 1) / sides;
    const Eigen::Vector3d p0 = center + radius * (std::cos(a0) * e1 + std::sin(a0) * e2);
    const Eigen::Vector3d p1 = center + radius * (std::cos(a1) * e1 + std::sin(a1) * e2);
    sink.triangle(center, p0, p1, normal, normal, normal, colour);
  }
}

void addTube(TriangleSink& sink, const SceneTube& tube, int sides) {
  const auto& p = tube.points_mm;
  Eigen::Vector3d axis = Eigen::Vector3d::Zero(), e1 = Eigen::Vector3d::Zero(), e2 = Eigen::Vector3d::Zero();
  bool started = false;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const Eigen::Vector3d segment = p[i + 1] - p[i];
    if (segment.norm() < 1e-9) continue;  // a repeated point has no direction
    axis = segment.normalized();
    // Parallel transport of the ring's reference direction keeps the tube from twisting.
    e1 = started ? Eigen::Vector3d((e1 - e1.dot(axis) * axis).normalized()) : anyPerpendicular(axis);
    e2 = axis.cross(e1);
    const auto radial = [&](int s) {
      const double angle = 2.0 * std::numbers::pi * s / sides;
      return Eigen::Vector3d(std::cos(angle) * e1 + std::sin(angle) * e2);
    };
    for (int s = 0; s < sides; ++s) {
      const Eigen::Vector3d n0 = radial(s), n1 = radial(s + 1);
      const Eigen::Vector3d a0 = p[i] + tube.radius_mm * n0, a1 = p[i] + tube.radius_mm * n1;
      const Eigen::Vector3d b0 = p[i + 1] + tube.radius_mm * n0, b1 = p[i + 1] + tube.radius_mm * n1;
      sink.triangle(a0, b0, b1, n0, n0, n1, tube.colour);
      sink.triangle(a0, b1, a1, n0, n1, n1, tube.colour);
    }
    if (tube.capped && !started) addDisc(sink, p[i], -axis, e1, e2, tube.radius_mm, sides, tube.colour);
    started = true;
  }
  if (tube.capped && started) addDisc(sink, p.back(), axis, e1, e2, tube.radius_mm, sides, tube.colour);
}

void addSphere(TriangleSink& sink, const SceneSphere& sphere, int slices, int stacks) {
  const auto point = [&](int stack, int slice) {
    const double theta = std::numbers::pi * stack / stacks, phi = 2.0 * std::numbers::pi * slice / slices;
    return Eigen::Vector3d(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
  };
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const Eigen::Vector3d n00 = point(i, j), n01 = point(i, j + 1), n10 = point(i + 1, j),
                            n11 = point(i + 1, j + 1);
      const auto at = [&](const Eigen::Vector3d& n) -> Eigen::Vector3d {
        return sphere.center_mm + sphere.radius_mm * n;
      };
      if (i > 0) sink.triangle(at(n00), at(n10), at(n11), n00, n10, n11, sphere.colour);
      if (i + 1 < stacks) sink.triangle(at(n00), at(n11), at(n01), n00, n11, n01, sphere.colour);
    }
  }
}

void addQuad(TriangleSink& sink, const Eigen::Vector3d corners[4], const Eigen::Vector3d& normal,
             const Rgba& colour, const Pattern patterns[4]) {
  for (const int index : {0, 1, 2, 0, 2, 3}) sink.vertex(corners[index], normal, colour, patterns[index]);
}

void addBox(TriangleSink& sink, const SceneBox& box, const MeshViewpoint& view) {
  const Eigen::Matrix3d rotation = box.orientation.normalized().toRotationMatrix();
  const Pattern none[4];
  for (int axis = 0; axis < 3; ++axis) {
    for (const double side : {-1.0, 1.0}) {
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;
      const Eigen::Vector3d n = side * rotation.col(axis);
      const Eigen::Vector3d center = box.center_mm + side * box.half_extents_mm[axis] * rotation.col(axis);
      if (box.colour.a < 1.0f && n.dot(view.eye_mm - center) <= 0.0) continue;  // a back face
      const Eigen::Vector3d ea = box.half_extents_mm[a] * rotation.col(a),
                            eb = box.half_extents_mm[b] * rotation.col(b);
      const Eigen::Vector3d corners[4] = {center - ea - eb, center + ea - eb, center + ea + eb,
                                          center - ea + eb};
      addQuad(sink, corners, n, box.colour, none);
    }
  }
}

void addRectangle(TriangleSink& sink, const SceneRectangle& r) {
  const Eigen::Vector3d eu = r.half_u_mm * r.u_axis, ev = r.half_v_mm * r.v_axis;
  const Eigen::Vector3d corners[4] = {r.center_mm - eu - ev, r.center_mm + eu - ev, r.center_mm + eu + ev,
                                      r.center_mm - eu + ev};
  Pattern patterns[4];
  if (r.checker_square_mm > 0.0) {
    const float u_squares = float(2.0 * r.half_u_mm / r.checker_square_mm);
    const float v_squares = float(2.0 * r.half_v_mm / r.checker_square_mm);
    const float us[4] = {0.0f, u_squares, u_squares, 0.0f}, vs[4] = {0.0f, 0.0f, v_squares, v_squares};
    for (int i = 0; i < 4; ++i) patterns[i] = {us[i], vs[i], 0.0f, r.second_colour};
  }
  addQuad(sink, corners, r.u_axis.cross(r.v_axis).normalized(), r.colour, patterns);
}

void addSurface(TriangleSink& sink, const SceneSurface& surface, const MeshViewpoint& view) {
  const auto& c = surface.corners_mm;
  for (std::size_t i = 0; i + 2 < c.size(); i += 3) {
    const Eigen::Vector3d normal = (c[i + 1] - c[i]).cross(c[i + 2] - c[i]);
    if (!(normal.norm() > 0.0)) continue;                                            // no area, no direction
    if (surface.colour.a < 1.0f && normal.dot(view.eye_mm - c[i]) <= 0.0) continue;  // facing away
    const Eigen::Vector3d n = normal.normalized();
    sink.triangle(c[i], c[i + 1], c[i + 2], n, n, n, surface.colour);
  }
}

// A strip through the tube's axis facing the eye, one pixel wider than the tube each side (and past its far
// end) so that the fragment shader can fade its edges by their distance from the axis.
void addRibbon(TriangleSink& sink, const SceneTube& tube, const MeshViewpoint& view) {
  const auto& p = tube.points_mm;
  if (p.size() < 2) return;
  double remaining = 0.0;  // length from a point to the far end
  for (std::size_t i = 0; i + 1 < p.size(); ++i) remaining += (p[i + 1] - p[i]).norm();
  const float r = float(tube.radius_mm);
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const Eigen::Vector3d segment = p[i + 1] - p[i];
    const double length = segment.norm();
    if (length < 1e-9) continue;
    const Eigen::Vector3d axis = segment / length;
    const Eigen::Vector3d middle = 0.5 * (p[i] + p[i + 1]);
    const Eigen::Vector3d to_eye = view.eye_mm - middle;
    Eigen::Vector3d across = axis.cross(to_eye);
    if (across.norm() < 1e-9) continue;  // seen end-on
    across.normalize();
    const double pixel_mm = to_eye.norm() * view.mm_per_pixel_per_depth;
    const double half = tube.radius_mm + 1.5 * pixel_mm;
    const bool last = i + 2 == p.size();
    // The silhouette of the tube's end rim reaches r |d.v| / sqrt(1 - (d.v)^2) along the axis past the end's
    // centre as the eye sees it (d the axis, v the viewing ray): the ribbon ends there, as the tube would.
    double rim = 0.0;
    if (last) {
      const double dv = std::abs(axis.dot((p[i + 1] - view.eye_mm).normalized()));
      rim = std::min(5.0 * tube.radius_mm, tube.radius_mm * dv / std::sqrt(std::max(1e-6, 1.0 - dv * dv)));
    }
    const Eigen::Vector3d a = p[i],
                          b = last ? Eigen::Vector3d(p[i + 1] + (rim + 1.5 * pixel_mm) * axis) : p[i + 1];
    const float ta = float(-remaining - rim), tb = float(last ? 1.5 * pixel_mm : -(remaining - length) - rim);
    const Eigen::Vector3d normal = to_eye.normalized();
    const Eigen::Vector3d corners[4] = {a - half * across, b - half * across, b + half * across,
                                        a + half * across};
    const Pattern patterns[4] = {{float(-half), ta, r, {}},
                                 {float(-half), tb, r, {}},
                                 {float(half), tb, r, {}},
                                 {float(half), ta, r, {}}};
    addQuad(sink, corners, normal, tube.colour, patterns);
    remaining -= length;
  }
}

enum class Pass { plain, checker, ribbon, translucent };

Pass passOf(const Rgba& colour, bool checker, bool ribbon = false) {
  if (colour.a < 1.0f) return Pass::translucent;
  if (ribbon) return Pass::ribbon;
  return checker ? Pass::checker : Pass::plain;
}

}  // namespace

void buildSceneMesh(const Scene& scene, const MeshDetail& detail, const MeshViewpoint& view,
                    SceneMesh& mesh) {
  mesh.vertices.clear();
  TriangleSink sink(mesh.vertices);
  for (const Pass pass : {Pass::plain, Pass::checker, Pass::ribbon, Pass::translucent}) {
    const std::size_t first = mesh.vertexCount();
    for (const auto& r : scene.rectangles)
      if (passOf(r.colour, r.checker_square_mm > 0.0) == pass) addRectangle(sink, r);
    for (const auto& b : scene.boxes)
      if (passOf(b.colour, false) == pass) addBox(sink, b, view);
    for (const auto& t : scene.tubes) {
      if (passOf(t.colour, false, t.ribbon) != pass) continue;
      if (t.ribbon)
        addRibbon(sink, t, view);
      else
        addTube(sink, t, detail.tube_sides);
    }
    for (const auto& s : scene.spheres)
      if (passOf(s.colour, false) == pass) addSphere(sink, s, detail.sphere_slices, detail.sphere_stacks);
    for (const auto& s : scene.surfaces)
      if (passOf(s.colour, false) == pass) addSurface(sink, s, view);
    if (pass == Pass::plain) mesh.plain_vertex_count = mesh.vertexCount() - first;
    if (pass == Pass::checker) mesh.checker_vertex_count = mesh.vertexCount() - first;
    if (pass == Pass::ribbon) mesh.ribbon_vertex_count = mesh.vertexCount() - first;
  }
}

}  // namespace stylet
