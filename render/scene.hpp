#pragma once
/// @file
/// A plain scene description for the renderer: tubes along polylines, spheres, boxes, rectangles and
/// triangle surfaces with
/// colours and translucency. It knows no plant and no Simbody; apps/ builds it from a plant's shape. Units:
/// mm.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace stylet {

struct Rgba {
  float r = 1.0f, g = 1.0f, b = 1.0f, a = 1.0f;  ///< 0..1; a < 1 is translucent
};

/// A tube of constant radius along a polyline, closed by flat discs at both ends when `capped`. A `ribbon`
/// tube is drawn as a strip facing the camera whose edges and far end are anti-aliased analytically (coverage
/// from the distance to the axis in pixels): exact sub-pixel edges without multisampling, for thin tubes seen
/// by a tracking camera.
struct SceneTube {
  std::vector<Eigen::Vector3d> points_mm;
  double radius_mm = 0.5;
  Rgba colour;
  bool capped = true;
  bool ribbon = false;
};

struct SceneSphere {
  Eigen::Vector3d center_mm = Eigen::Vector3d::Zero();
  double radius_mm = 1.0;
  Rgba colour;
};

struct SceneBox {
  Eigen::Vector3d center_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d half_extents_mm = Eigen::Vector3d::Ones();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Rgba colour;
};

/// A rectangle spanned by two unit axes; with checker_square_mm > 0 it is a checkerboard of `colour` and
/// `second_colour` squares starting at its (-half_u, -half_v) corner with `colour`.
struct SceneRectangle {
  Eigen::Vector3d center_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d u_axis = Eigen::Vector3d::UnitX(), v_axis = Eigen::Vector3d::UnitY();
  double half_u_mm = 50.0, half_v_mm = 50.0;
  Rgba colour;
  double checker_square_mm = 0.0;
  Rgba second_colour{0.0f, 0.0f, 0.0f, 1.0f};
};

/// A surface given as triangles, three corners each, counter-clockwise seen from outside (an organ), drawn
/// flat; a translucent one shows the eye only the triangles facing it.
struct SceneSurface {
  std::vector<Eigen::Vector3d> corners_mm;
  Rgba colour;
};

struct Scene {
  std::vector<SceneTube> tubes;
  std::vector<SceneSphere> spheres;
  std::vector<SceneBox> boxes;
  std::vector<SceneRectangle> rectangles;
  std::vector<SceneSurface> surfaces;
  Rgba background{0.85f, 0.85f, 0.85f, 1.0f};
  float ambient = 0.45f;  ///< share of the colour lit regardless of the lights
  /// Two lights, each two-sided, the brighter one counts: a headlight at the camera and a room light from
  /// this world direction (the bench is lit from above, +x).
  Eigen::Vector3d room_light_direction = Eigen::Vector3d(1.0, 0.0, 0.3).normalized();

  void clear() {
    tubes.clear();
    spheres.clear();
    boxes.clear();
    rectangles.clear();
    surfaces.clear();
  }
};

}  // namespace stylet
