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

enum class ReferenceType { fixed, line, helix, sinusoid, polyline, waypoints_csv, arc };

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
