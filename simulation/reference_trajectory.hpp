#pragma once
/// @file
/// Reference tip paths p_ref(t) [mm] over time [s]. Every parametric path starts at its start point tangent
/// to +z (the helix's axis is tilted to make it so); after end_time_s the reference holds its last point.

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace stylet {

/// anatomy_target: a fixed target the loader takes from anatomy.target_mm, seen from the entry hole.
enum class ReferenceType { fixed, line, helix, sinusoid, polyline, waypoints_csv, arc, anatomy_target };

struct ReferenceSpec {
  ReferenceType type = ReferenceType::fixed;
  Eigen::Vector3d target_mm = Eigen::Vector3d::Zero();         ///< fixed, arc (its end)
  Eigen::Vector3d start_mm = Eigen::Vector3d::Zero();          ///< line, helix, sinusoid, arc
  Eigen::Vector3d start_direction = Eigen::Vector3d::UnitZ();  ///< arc: tangent at the start
  Eigen::Vector3d velocity_mm_per_s{0.0, 0.0, 20.0};           ///< line
  double axial_speed_mm_per_s = 20.0;                          ///< sinusoid: speed along z
  double radius_mm = 2.5;                                      ///< helix
  double pitch_mm = 250.0;                                     ///< helix: advance along its axis per turn
  Eigen::Vector2d amplitude_mm{2.0, 0.8};                      ///< sinusoid (x, y)
  Eigen::Vector2d wavelength_mm{240.0, 160.0};                 ///< sinusoid (x, y)
  double straight_depth_mm = 0.0;                              ///< sinusoid: straight before it starts
  std::vector<Eigen::Vector3d> waypoints_mm;                   ///< polyline corners
  double speed_mm_per_s = 20.0;                                ///< helix, polyline, arc: speed along the path
  std::vector<double> times_s;                                 ///< waypoints_csv
  std::vector<Eigen::Vector3d> points_mm;                      ///< waypoints_csv
  double end_time_s = std::numeric_limits<double>::infinity();  ///< hold after this
  double tolerance_mm = 0.0;  ///< fixed targets: a run ending farther from it failed; 0: not judged
  std::string file;           ///< waypoints_csv: the CSV times_s and points_mm are read from

  /// Its `reference` keys (apps/scenario/settings_keys.hpp); defaults are the initialisers above.
  template <typename Keys>
  static void declareKeys(Keys& k) {
    using S = ReferenceSpec;
    using T = ReferenceType;
    const std::string type = "reference.type";
    k.enumChoice("type", &S::type,
                 {{"fixed", T::fixed},
                  {"line", T::line},
                  {"helix", T::helix},
                  {"sinusoid", T::sinusoid},
                  {"polyline", T::polyline},
                  {"csv", T::waypoints_csv},
                  {"arc", T::arc},
                  {"anatomy_target", T::anatomy_target}},
                 "Kind of reference path; anatomy_target: the fixed target anatomy.target_mm (patient frame) "
                 "as seen from the entry hole anatomy.template.hole.")
        .required();
    k.vector3(
         "target_mm", &S::target_mm, "mm",
         "The fixed target (fixed), or where the arc ends (arc: the constant-curvature arc from start_mm "
         "tangent to start_direction, travelled at speed_mm_per_s, then held).")
        .required()
        .when(type, {"fixed", "arc"});
    k.vector3("start_mm", &S::start_mm, "mm", "Where the path starts (t = 0).")
        .when(type, {"line", "helix", "sinusoid", "arc"});
    k.vector3("start_direction", &S::start_direction, "", "Tangent at the start.").when(type, {"arc"});
    k.vector3("velocity_mm_per_s", &S::velocity_mm_per_s, "mm/s", "p_ref(t) = start + t velocity.")
        .when(type, {"line"});
    k.number("axial_speed_mm_per_s", &S::axial_speed_mm_per_s, "mm/s", "Speed along z.")
        .when(type, {"sinusoid"});
    k.number(
         "radius_mm", &S::radius_mm, "mm",
         "Helix radius; curvature r/(r^2 + (pitch/2 pi)^2). The helix axis is tilted by atan(2 pi r / pitch) "
         "from z so that the path starts tangent to z.")
        .atLeast(0)
        .when(type, {"helix"});
    k.number("pitch_mm", &S::pitch_mm, "mm", "Advance along the axis per turn.")
        .above(0)
        .when(type, {"helix"});
    k.vector2("amplitude_mm", &S::amplitude_mm, "mm",
              "x and y amplitudes A of A (1 - cos(2 pi w / wavelength)), w = depth past straight_depth_mm.")
        .when(type, {"sinusoid"});
    k.vector2("wavelength_mm", &S::wavelength_mm, "mm", "x and y wavelengths.")
        .above(0)
        .when(type, {"sinusoid"});
    k.number("straight_depth_mm", &S::straight_depth_mm, "mm", "Straight run before the waves.")
        .atLeast(0)
        .when(type, {"sinusoid"});
    k.rows("waypoints_mm", &S::waypoints_mm, 3, "mm",
           "Corners of the polyline, travelled at speed_mm_per_s from the first.",
           [](const double* row, std::vector<Eigen::Vector3d>& points) {
             points.emplace_back(row[0], row[1], row[2]);
           })
        .required()
        .rowMeaning("[x, y, z] points")
        .when(type, {"polyline"});
    k.number("speed_mm_per_s", &S::speed_mm_per_s, "mm/s", "Speed along the path.")
        .above(0)
        .when(type, {"helix", "polyline", "arc"});
    k.file("file", &S::file, "CSV of timed waypoints: rows time_s,x_mm,y_mm,z_mm, linearly interpolated.")
        .required()
        .when(type, {"csv"});
    k.number("end_time_s", &S::end_time_s, "s", "After this the reference holds still.").atLeast(0);
    k.number("tolerance_mm", &S::tolerance_mm, "mm",
             "How close to the fixed target the tip must end: a run ending farther is failed (exit 1), "
             "whatever else went well; 0: the end is not judged.")
        .atLeast(0)
        .when(type, {"fixed", "anatomy_target"});
  }
};

class ReferenceTrajectory final {
 public:
  /// Throws std::invalid_argument on a spec that cannot define a path (too few waypoints, times not
  /// increasing).
  explicit ReferenceTrajectory(const ReferenceSpec& spec);

  Eigen::Vector3d positionAt(double time_s) const;
  /// Columns p_ref(t0 + i step) for i = 0..count-1.
  void sample(double start_time_s, double step_s, Eigen::Matrix3Xd& out) const;
  const ReferenceSpec& spec() const { return spec_; }

 private:
  ReferenceSpec spec_;
  std::function<Eigen::Vector3d(double)> path_;
};

/// Reads "time_s,x_mm,y_mm,z_mm" rows (one header line allowed). Throws std::runtime_error naming the file
/// and line on a malformed row, a non-finite value or times that do not increase.
void readWaypointsCsv(const std::string& path, std::vector<double>& times_s,
                      std::vector<Eigen::Vector3d>& points_mm);

}  // namespace stylet
