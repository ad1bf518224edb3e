// A minimal controller plugin, written against the installed stylet SDK only: pursuit of the reference point
// at a constant insertion speed. It turns the tip toward the reference with a rate proportional to the
// heading error and stops inserting when the reference is no longer ahead.

#include <algorithm>
#include <cmath>
#include <stylet/plugin_sdk.hpp>

namespace {

class PursuitController final : public stylet::sdk::Controller {
 public:
  static void declareKeys(stylet::sdk::KeyTable& keys) {
    keys.number("insertion_speed_mm_per_s", "mm/s", "20", "Insertion speed while the reference lies ahead.")
        .above(0.0)
        .atMost(100.0);
    keys.number("steering_gain_per_s", "1/s", "2",
                "Turn rate per unit of heading error toward the reference.")
        .above(0.0)
        .atMost(100.0);
    keys.number("max_bend_rate_rad_per_s", "rad/s", "0.5", "Bound on |u_x| and |u_y|.")
        .above(0.0)
        .atMost(10.0);
  }

  explicit PursuitController(const stylet::sdk::Config& config)
      : speed_(config.number("insertion_speed_mm_per_s")),
        gain_(config.number("steering_gain_per_s")),
        max_rate_(config.number("max_bend_rate_rad_per_s")),
        period_s_(config.loopPeriodS()) {}

  stylet::sdk::ControllerTiming timing() const override { return {1, 0.0}; }  // one point, at the loop period

  void update(const stylet_measurement& m, const double* preview_mm, uint32_t, stylet_command& command,
              stylet_controller_report& report) override {
    const double* p = m.tip_position_mm;
    const double* d = m.tip_direction;
    double to[3] = {preview_mm[0] - p[0], preview_mm[1] - p[1], preview_mm[2] - p[2]};
    const double distance = std::sqrt(to[0] * to[0] + to[1] * to[1] + to[2] * to[2]);
    const double ahead = to[0] * d[0] + to[1] * d[1] + to[2] * d[2];
    report.cost = distance;
    if (ahead <= 0.0 || distance == 0.0) return;  // the reference is behind: hold still
    // Heading error: the part of the unit vector to the reference across the tip direction.
    double error[3];
    for (int i = 0; i < 3; ++i) error[i] = to[i] / distance - (ahead / distance) * d[i];
    // The tip turns as d' = d x (u_x, u_y, 0); for d near +z that is (-u_y, u_x, 0) d_z.
    const double dz = std::max(d[2], 0.1);
    const double ux = std::clamp(gain_ * error[1] / dz, -max_rate_, max_rate_);
    const double uy = std::clamp(-gain_ * error[0] / dz, -max_rate_, max_rate_);
    command.insertion_speed_mm_per_s = std::min(speed_, ahead / period_s_);  // do not pass it
    command.bend_rate_rad_per_s[0] = ux;
    command.bend_rate_rad_per_s[1] = uy;
  }

 private:
  double speed_, gain_, max_rate_, period_s_;
};

}  // namespace

STYLET_CONTROLLER_PLUGIN(PursuitController, "minimal_controller",
                         "Example: pursuit of the reference at constant speed (virtual inputs only)", "1.0.0")
