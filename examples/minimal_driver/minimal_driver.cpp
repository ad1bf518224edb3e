// A minimal driver plugin, written against the installed stylet SDK only: a needle tip that follows the
// commanded virtual inputs (insertion speed, bend rates) through an actuator that delivers only a fraction of
// the commanded bend rate. The SDK glue supplies the lifecycle, command sequence and expiry checks and turns
// exceptions into the fault state.

#include <array>
#include <cmath>
#include <stylet/plugin_sdk.hpp>
#include <vector>

namespace {

using Vec = std::array<double, 3>;

class UnderactuatedNeedle final : public stylet::sdk::Driver {
 public:
  static void declareKeys(stylet::sdk::KeyTable& keys) {
    keys.number("actuator_gain", "", "0.8", "Fraction of the commanded bend rate the actuator delivers.")
        .above(0.0)
        .atMost(2.0);
    keys.vector3("initial_position_mm", "mm", "[0, 0, 0]",
                 "Tip position at t = 0 (the tip points along +z).");
  }

  explicit UnderactuatedNeedle(const stylet::sdk::Config& config)
      : gain_(config.number("actuator_gain")), start_(config.vector3("initial_position_mm")) {
    reset();
  }

  void reset() override {
    p_ = start_;
    d_ = {0.0, 0.0, 1.0};
    time_s_ = 0.0;
    speed_ = rate_x_ = rate_y_ = 0.0;
    path_.assign(1, p_);
  }
  double clockS() const override { return time_s_; }
  void read(stylet_measurement& m) override {
    m.valid_fields = STYLET_MEASURED_TIP_POSITION | STYLET_MEASURED_TIP_DIRECTION;
    m.time_s = time_s_;
    for (int i = 0; i < 3; ++i) {
      m.tip_position_mm[i] = p_[i];
      m.tip_direction[i] = d_[i];
    }
  }
  void write(const stylet_command& c) override {
    if (!std::isfinite(c.insertion_speed_mm_per_s) || !std::isfinite(c.bend_rate_rad_per_s[0]) ||
        !std::isfinite(c.bend_rate_rad_per_s[1]))
      throw stylet::sdk::Error(STYLET_INVALID_INPUT, "non-finite command");
    speed_ = c.insertion_speed_mm_per_s;
    rate_x_ = gain_ * c.bend_rate_rad_per_s[0];
    rate_y_ = gain_ * c.bend_rate_rad_per_s[1];
  }
  void advance(double duration_s) override {
    const int steps = 20;
    const double dt = duration_s / steps;
    for (int k = 0; k < steps; ++k) {
      // p' = u_s d, d' = d x (u_x, u_y, 0), renormalised.
      const Vec turn = {-d_[2] * rate_y_, d_[2] * rate_x_, d_[0] * rate_y_ - d_[1] * rate_x_};
      double norm = 0.0;
      for (int i = 0; i < 3; ++i) {
        p_[i] += dt * speed_ * d_[i];
        d_[i] += dt * turn[i];
        norm += d_[i] * d_[i];
      }
      for (double& v : d_) v /= std::sqrt(norm);
    }
    time_s_ += duration_s;
    path_.push_back(p_);
  }
  void release() override { speed_ = rate_x_ = rate_y_ = 0.0; }
  stylet_status shape(stylet_shape& shape) override {
    stylet::sdk::ShapeWriter writer(shape);
    writer.centerlineRadius(0.9);
    for (const Vec& q : path_) writer.centerlinePoint(q[0], q[1], q[2]);
    return writer.finish();
  }

 private:
  double gain_;
  Vec start_, p_{}, d_{};
  double time_s_ = 0.0, speed_ = 0.0, rate_x_ = 0.0, rate_y_ = 0.0;
  std::vector<Vec> path_;
};

}  // namespace

STYLET_DRIVER_PLUGIN(UnderactuatedNeedle, "minimal_driver",
                     "Example: a needle tip whose actuator delivers a fraction of the commanded bend rate",
                     "1.0.0", STYLET_DRIVER_SIMULATED | STYLET_DRIVER_CAN_RESET)
