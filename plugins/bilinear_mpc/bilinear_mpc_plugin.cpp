// The controller plugin: the bilinear MPC and the tension mapping behind the stylet controller ABI.

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "controller/bilinear_mpc.hpp"
#include "plugins/plugin_config.hpp"

namespace stylet {
namespace {

// The plugin's tension-space defaults keep the commands within what a tendon drive follows: 1 N per 50 ms
// step at most, and a change penalty that makes the optimum move smoothly instead of between the box's
// corners (docs/tension_aware_mpc.md). The library's own defaults (none) leave the paper's problem as it is.
constexpr double kShippedTensionChangeWeight = 20.0;  // 1/N^2
constexpr double kShippedTensionRateNPerS = 20.0;

MpcSettings readMpcSettings(const sdk::Config& config) {
  MpcSettings s;
  s.horizon = static_cast<int>(config.integer("horizon"));
  // Without its own step the MPC predicts at the host's loop period.
  s.sample_time_s = config.has("sample_time_s") ? config.number("sample_time_s") : config.loopPeriodS();
  s.prediction_model = *parseDiscretization(config.text("prediction_model"));
  s.reference_mode = *parseReferenceMode(config.text("reference_mode"));
  s.input_space = *parseInputSpace(config.text("input_space"));
  s.position_weight = toVector3(config.vector3("position_weight"));
  s.virtual_input_weight = toVector3(config.vector3("virtual_input_weight"));
  s.tension_space_speed_weight = config.number("tension_space_speed_weight");
  s.tension_space_tension_weight = config.number("tension_space_tension_weight");
  s.tension_change_weight = config.number("tension_change_weight");
  s.max_tension_rate_N_per_s = config.number("max_tension_rate_N_per_s");
  s.command_period_s = config.loopPeriodS();
  s.limit_mapped_tension_rate = config.boolean("limit_mapped_tension_rate");
  s.min_insertion_speed_mm_per_s = config.number("min_insertion_speed_mm_per_s");
  s.max_insertion_speed_mm_per_s = config.number("max_insertion_speed_mm_per_s");
  if (!(s.min_insertion_speed_mm_per_s < s.max_insertion_speed_mm_per_s))
    throw ConfigError("min_insertion_speed_mm_per_s: must be below max_insertion_speed_mm_per_s");
  s.max_bend_rate_rad_per_s = config.number("max_bend_rate_rad_per_s");
  s.solver.algorithm = config.text("solver.algorithm");
  // LD_MMA gives the paper's figures; the tension-space problem has its own solver, which reaches NLopt's
  // optimum in 3-4 rollouts where LD_LBFGS needs ~33 evaluations and LD_MMA ~210 (docs/tension_aware_mpc.md).
  if (s.solver.algorithm == "auto")
    s.solver.algorithm = s.input_space == InputSpace::virtual_rates ? "LD_MMA" : kBoxIlqrAlgorithm;
  s.solver.constrained_algorithm = config.text("solver.constrained_algorithm");
  s.solver.constrained_tolerance = config.number("solver.constrained_tolerance");
  s.solver.relative_x_tolerance = config.number("solver.relative_x_tolerance");
  s.solver.relative_cost_tolerance = config.number("solver.relative_cost_tolerance");
  s.solver.max_evaluations = static_cast<int>(config.integer("solver.max_evaluations"));
  s.solver.max_time_s = config.number("solver.max_time_s");
  return s;
}

class MpcController final : public sdk::Controller {
 public:
  explicit MpcController(const sdk::Config& config)
      : mpc_(makeMpc(config)),
        keep_clearance_(config.boolean("keep_clearance")),
        clearance_buffer_mm_(config.number("clearance_buffer_mm")) {}

  static void declareKeys(sdk::KeyTable& keys);
  static const char* statusName(uint32_t status) {
    if (status > static_cast<uint32_t>(MpcStatus::invalid_input)) return "unknown";
    return mpcStatusName(static_cast<MpcStatus>(status)).data();
  }

  sdk::ControllerTiming timing() const override {
    return {static_cast<uint32_t>(mpc_.previewLength()), mpc_.settings().sample_time_s};
  }
  void setLimits(const stylet_actuation_limits& limits) override {
    if (limits.max_tension_rate_N_per_s > 0.0 && std::isfinite(limits.max_tension_rate_N_per_s))
      mpc_.limitTensionRate(limits.max_tension_rate_N_per_s);
  }
  void setObstacles(const std::vector<sdk::Obstacle>& obstacles) override;
  void reset() override { mpc_.reset(); }
  void commandSent(const stylet_command& command) override {
    mpc_.setAppliedTensions(Eigen::Vector3d(command.tendon_tension_N));
  }
  void update(const stylet_measurement& measurement, const double* preview_mm, uint32_t preview_count,
              stylet_command& command, stylet_controller_report& report) override;

 private:
  static BilinearMpc makeMpc(const sdk::Config& config) {
    const MpcSettings settings = readMpcSettings(config);  // in key order, so errors come in that order
    try {
      return BilinearMpc(settings,
                         TensionMapping(readTensionMapping(config, "mapping.", "controller.mapping")));
    } catch (const std::invalid_argument& e) {
      throw ConfigError(std::string("controller: ") + e.what());
    }
  }
  BilinearMpc mpc_;
  bool keep_clearance_;
  double clearance_buffer_mm_;
};

void MpcController::setObstacles(const std::vector<sdk::Obstacle>& obstacles) {
  if (!keep_clearance_)
    throw sdk::Error(STYLET_NOT_SUPPORTED, "controller.keep_clearance is false: the plan ignores the organs");
  std::vector<ClearanceConstraint> constraints;
  for (const sdk::Obstacle& obstacle : obstacles) {
    ClearanceConstraint c;
    c.name = obstacle.name;
    c.required_mm = obstacle.required_clearance_mm + clearance_buffer_mm_;
    c.signed_distance = [obstacle](const Eigen::Vector3d& p, Eigen::Vector3d& gradient) {
      const double point[3] = {p.x(), p.y(), p.z()};
      double g[3] = {0.0, 0.0, 0.0};
      const double d = obstacle.distance(point, g);
      gradient = Eigen::Vector3d(g[0], g[1], g[2]);
      return d;
    };
    constraints.push_back(std::move(c));
  }
  try {
    mpc_.setClearanceConstraints(std::move(constraints));
  } catch (const std::invalid_argument& e) {
    throw sdk::Error(STYLET_INVALID_CONFIG, std::string("set_obstacles: ") + e.what());
  }
}

void MpcController::update(const stylet_measurement& measurement, const double* preview_mm,
                           uint32_t preview_count, stylet_command& command,
                           stylet_controller_report& report) {
  if (preview_count != static_cast<uint32_t>(mpc_.previewLength()))
    throw sdk::Error(STYLET_INVALID_INPUT, "update: reference preview must have " +
                                               std::to_string(mpc_.previewLength()) + " points");
  const uint32_t needed = STYLET_MEASURED_TIP_POSITION | STYLET_MEASURED_TIP_DIRECTION;
  if ((measurement.valid_fields & needed) != needed)
    throw sdk::Error(STYLET_INVALID_INPUT, "update: the measurement has no tip position and direction");
  const TipState state =
      makeTipState(Eigen::Vector3d(measurement.tip_position_mm), Eigen::Vector3d(measurement.tip_direction));
  const Eigen::Map<const Eigen::Matrix3Xd> preview(preview_mm, 3, preview_count);
  const MpcStepResult result = mpc_.solve(state, preview);
  report.solver_status = static_cast<uint32_t>(result.status);
  report.iterations = static_cast<uint32_t>(result.evaluations);
  report.cost = result.cost;
  if (mpcStatusIsFailure(result.status)) report.flags |= STYLET_REPORT_SOLVER_FAILED;
  if (result.status == MpcStatus::invalid_input)
    throw sdk::Error(STYLET_INVALID_INPUT, "update: non-finite measurement or reference");
  if (result.status == MpcStatus::solver_failure && !std::isfinite(result.cost))
    throw sdk::Error(STYLET_SOLVER_FAILURE, "update: the solver found no finite solution");
  if (result.status == MpcStatus::infeasible) {
    const ClearanceConstraint& c =
        mpc_.clearanceConstraints()[static_cast<std::size_t>(result.limiting_constraint)];
    char text[256];
    std::snprintf(
        text, sizeof(text),
        "update: no plan keeps the tip %.3f mm from %s (margin, needle radius and clearance_buffer_mm); "
        "the best comes to %.3f mm at stage %d",
        c.required_mm, c.name.c_str(), c.required_mm - result.clearance_shortfall_mm, result.limiting_stage);
    throw sdk::Error(STYLET_SOLVER_FAILURE, text);
  }
  command.insertion_speed_mm_per_s = result.virtual_input(0);
  command.bend_rate_rad_per_s[0] = result.virtual_input(1);
  command.bend_rate_rad_per_s[1] = result.virtual_input(2);
  for (int j = 0; j < 3; ++j) {
    command.tendon_tension_N[j] = result.tensions.tensions_N(j);
    if (result.tensions.saturated[static_cast<std::size_t>(j)])
      report.flags |= STYLET_REPORT_TENSION_SATURATED;
  }
  if (!result.tensions.reachable) report.flags |= STYLET_REPORT_TENSIONS_UNREACHABLE;
}

std::string yamlList(const Eigen::Vector3d& v) { return sdk::yamlList({v(0), v(1), v(2)}); }

void MpcController::declareKeys(sdk::KeyTable& k) {
  const MpcSettings d;
  k.choice("input_space", {"virtual", "tensions"}, std::string(inputSpaceName(d.input_space)),
           "virtual: the paper's MPC over (u_s, u_x, u_y), tensions mapped afterwards; tensions: the "
           "tension-aware MPC over (u_s, tau_1..3) with 0 <= tau <= max_tension_N.");
  k.integer("horizon", std::to_string(d.horizon), "Prediction horizon N (stages).").atLeast(1).atMost(200);
  k.number("sample_time_s", "s", "",
           "Prediction step; defaults to the loop period (the scenario's sample_time_s). A whole multiple of "
           "the loop period: the host samples the reference preview at this step.")
      .above(0.0)
      .atMost(3600.0);
  k.choice("prediction_model", {"euler", "euler_normalized", "exact"}, "euler_normalized",
           "Discretization the MPC predicts with.");
  k.choice("reference_mode", {"preview", "held"}, std::string(referenceModeName(d.reference_mode)),
           "preview: stage i sees p_ref(t_k + i Ts); held: every stage sees p_ref(t_k).");
  k.vector3("position_weight", "1/mm^2", yamlList(d.position_weight), "diag Q of eq. 8.").atLeast(0.0);
  k.vector3("virtual_input_weight", "", yamlList(d.virtual_input_weight),
            "diag R of eq. 8 for (u_s [mm/s], u_x, u_y [rad/s]) (virtual input space).")
      .atLeast(0.0);
  k.number("tension_space_speed_weight", "s^2/mm^2", sdk::yamlNumber(d.tension_space_speed_weight),
           "Weight on u_s^2 (tension input space).")
      .atLeast(0.0);
  k.number("tension_space_tension_weight", "1/N^2", sdk::yamlNumber(d.tension_space_tension_weight),
           "Weight on |tau|^2 (tension input space); picks the least common-mode tension.")
      .atLeast(0.0);
  k.number("tension_change_weight", "1/N^2", sdk::yamlNumber(kShippedTensionChangeWeight),
           "Weight on each stage's change of tension, the first from the tensions applied now (tension input "
           "space); keeps the plan off the box corners.")
      .atLeast(0.0);
  k.number(
       "max_tension_rate_N_per_s", "N/s", sdk::yamlNumber(kShippedTensionRateNPerS),
       "Fastest change of a tension the plan may ask for (tension input space); the host's "
       "safety.max_tension_rate_N_per_s or the device's own rate limit, if lower, tighten it. .inf: none.")
      .above(0.0)
      .allowInfinity();
  k.boolean("limit_mapped_tension_rate", "false",
            "Virtual input space: the tensions mapped from the plan also keep max_tension_rate_N_per_s (the "
            "plan, and a plant that applies virtual inputs, are unchanged).");
  k.number("min_insertion_speed_mm_per_s", "mm/s", sdk::yamlNumber(d.min_insertion_speed_mm_per_s),
           "Lower bound on u_s.")
      .atLeast(-1000.0)
      .atMost(1000.0);
  k.number("max_insertion_speed_mm_per_s", "mm/s", sdk::yamlNumber(d.max_insertion_speed_mm_per_s),
           "Upper bound on u_s.")
      .atLeast(-1000.0)
      .atMost(1000.0);
  k.number("max_bend_rate_rad_per_s", "rad/s", sdk::yamlNumber(d.max_bend_rate_rad_per_s),
           "Bound on |u_x| and |u_y| (virtual input space).")
      .atLeast(0.0)
      .atMost(1000.0);
  k.boolean("keep_clearance", "true",
            "With organs at risk (the scenario's anatomy): every predicted tip position keeps each organ's "
            "margin plus the needle's radius plus clearance_buffer_mm (inequality constraints, exact "
            "gradients); false: the plan ignores them and only the host's guard stops a run at a margin.");
  k.number("clearance_buffer_mm", "mm", "0.25",
           "Added to each organ's required clearance in the plan: room for the plant's departure from the "
           "model and for the host's guard, which stops the run at the margin itself.")
      .atLeast(0.0)
      .atMost(100.0);
  declareMappingKeys(k, "mapping.", "controller");
  // The plugin's solver defaults are the ones the paper's figures were measured with (LD_MMA reports
  // convergence at every step of the virtual-space problem); the library's own defaults favour speed.
  k.text(
      "solver.algorithm", "auto",
      "NLopt local algorithm, e.g. LD_MMA, LD_LBFGS, LD_SLSQP, LD_CCSAQ, or box_ilqr (the tension space's "
      "box-constrained Gauss-Newton DDP); auto: LD_MMA in the virtual input space, box_ilqr in the tension "
      "space.");
  k.text(
      "solver.constrained_algorithm", d.solver.constrained_algorithm,
      "NLopt algorithm used instead of solver.algorithm when the run has organs at risk and keep_clearance "
      "is on: one that takes inequality constraints (LD_SLSQP, LD_MMA, LD_CCSAQ, LN_COBYLA).");
  k.number("solver.constrained_tolerance", "", sdk::yamlNumber(d.solver.constrained_tolerance),
           "NLopt xtol_rel and ftol_rel of the constrained solve (its cost scaled to about 1 at the start).")
      .above(0.0)
      .atMost(1.0);
  k.number("solver.relative_x_tolerance", "", "1e-8", "NLopt xtol_rel.").atLeast(0.0).atMost(1.0);
  k.number("solver.relative_cost_tolerance", "", "1e-10",
           "NLopt ftol_rel; box_ilqr stops when an iteration gains less than this share of the cost.")
      .atLeast(0.0)
      .atMost(1.0);
  k.integer("solver.max_evaluations", "500",
            "Objective evaluations per solve; the best point so far is used when reached.")
      .atLeast(1)
      .atMost(1e7);
  k.number("solver.max_time_s", "s", sdk::yamlNumber(d.solver.max_time_s), "Wall time per solve; 0 = none.")
      .atLeast(0.0)
      .atMost(3600.0);
}

}  // namespace
}  // namespace stylet

STYLET_CONTROLLER_PLUGIN(stylet::MpcController, "bilinear_mpc",
                         "Bilinear MPC of the OncoReach stylet (virtual or tension input space), NLopt, with "
                         "tendon mapping",
                         "4.2.0")
