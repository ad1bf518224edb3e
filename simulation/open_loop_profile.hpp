#pragma once
/// @file
/// An open-loop input profile: insertion speed and three tendon tensions over time, each row held until the
/// next (zero-order hold, as the bench's tendon units and stage would play it). Units: s, mm/s, N. Times are
/// on the run's clock (0 at the run's first step, k Ts at step k), never on a device's: a bench's clock
/// counts from when it powered up.

#include <Eigen/Core>
#include <vector>

#include "simulation/tip_controller.hpp"

namespace stylet {

struct OpenLoopSample {
  double time_s = 0.0;
  double insertion_speed_mm_per_s = 0.0;
  Eigen::Vector3d tensions_N = Eigen::Vector3d::Zero();
};

class OpenLoopProfile {
 public:
  /// Throws std::invalid_argument unless the first row is at 0 s, times increase, values are finite and
  /// tensions are >= 0 N.
  explicit OpenLoopProfile(std::vector<OpenLoopSample> samples);
  /// The row in force at time_s. Only the physical part is set: u_s and tensions (bend rates are zero).
  Command commandAt(double time_s) const;

 private:
  std::vector<OpenLoopSample> samples_;
};

/// Plays a profile as a controller, so open-loop runs share the host loop (limiter, logs, safe stop).
class OpenLoopController final : public TipController {
 public:
  /// sample_time_s: the host loop's period; the k-th update after reset() plays the row in force at k Ts.
  OpenLoopController(OpenLoopProfile profile, double sample_time_s)
      : profile_(std::move(profile)), sample_time_s_(sample_time_s) {}
  ControllerTiming timing() const override { return {}; }
  void reset() override { updates_ = 0; }
  Command update(const Measurement& measurement, const Eigen::Matrix3Xd& reference_preview_mm,
                 ControllerReport& report) override;

 private:
  OpenLoopProfile profile_;
  double sample_time_s_;
  long updates_ = 0;
};

}  // namespace stylet
