#pragma once
/// @file
/// The bilinear MPC of the paper (eqs. 8-9) and its tension-aware variant.
///
/// Over a horizon of N stages the predicted tip positions p_{k+i} are compared with the reference:
///   J = sum_{i=0..N} e_i' Q e_i + sum_{i=0..N-1} effort(z_i),   e_i = p_{k+i} - p_ref_i,
/// where z_i are the decision variables of stage i (u_{k+N} affects nothing and is zero). The gradient is
/// computed exactly by a discrete adjoint, and the problem is solved with NLopt under box bounds.
///   virtual space: z_i = (u_s, u_x, u_y), effort = z' R z (the paper).
///   tension space: z_i = (u_s, tau_1, tau_2, tau_3), u = (u_s, u_s kappa(tau)),
///                  effort = r_s u_s^2 + r_tau |tau|^2 + r_dtau |tau_i - tau_{i-1}|^2 (tau_{-1}: the tensions
///                  applied now), so that every planned input is realisable (0 <= tau <= tau_max) and, with a
///                  tension rate limit, reachable: stage i lies within (T_c + i Ts) x rate of the applied
///                  tensions (T_c the command period), so the first stage, the one applied, keeps the rate.

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "controller/clearance_constraint.hpp"
#include "controller/geometric_model.hpp"
#include "controller/tension_mapping.hpp"
#include "controller/tension_space_ilqr.hpp"

namespace stylet {

/// Which reference each horizon stage sees.
enum class ReferenceMode {
  preview,  ///< stage i sees p_ref(t_{k+i})
  held,     ///< every stage sees p_ref(t_k)
};
std::optional<ReferenceMode> parseReferenceMode(std::string_view name);
std::string_view referenceModeName(ReferenceMode mode);

enum class InputSpace {
  virtual_rates,    ///< decide (u_s, u_x, u_y), map to tensions afterwards (the paper)
  tendon_tensions,  ///< decide (u_s, tau_1..3) directly
};
std::optional<InputSpace> parseInputSpace(std::string_view name);
std::string_view inputSpaceName(InputSpace space);

/// MpcSolverSettings::algorithm of the tension space's own solver (tension_space_ilqr.hpp).
inline constexpr const char* kBoxIlqrAlgorithm = "box_ilqr";

struct MpcSolverSettings {
  std::string algorithm = "LD_LBFGS";  ///< an NLopt gradient-based algorithm name, or kBoxIlqrAlgorithm
  /// With clearance constraints: an NLopt algorithm that takes inequality constraints.
  std::string constrained_algorithm = "LD_SLSQP";
  /// Relative x and cost tolerance of the constrained solve (its cost scaled to ~1): SLSQP converges
  /// superlinearly, 1e-5 takes ~6 evaluations where 1e-8 takes ~28 (bench/anatomy_benchmarks.cpp).
  double constrained_tolerance = 1e-5;
  double relative_x_tolerance = 1e-8;
  double relative_cost_tolerance = 1e-12;
  int max_evaluations = 400;
  double max_time_s = 0.0;  ///< 0 = no limit
};

struct MpcSettings {
  int horizon = 5;              ///< N stages
  double sample_time_s = 0.05;  ///< prediction step Ts
  Discretization prediction_model = Discretization::euler_normalized;
  ReferenceMode reference_mode = ReferenceMode::preview;
  InputSpace input_space = InputSpace::virtual_rates;
  Eigen::Vector3d position_weight{100.0, 100.0, 200.0};  ///< diag Q [1/mm^2]
  Eigen::Vector3d virtual_input_weight{1.0, 1.0, 1.0};   ///< diag R for (u_s, u_x, u_y)
  double tension_space_speed_weight = 1.0;               ///< r_s [s^2/mm^2]
  double tension_space_tension_weight = 1e-3;            ///< r_tau [1/N^2]
  double tension_change_weight = 0.0;                    ///< r_dtau [1/N^2] on each stage's change
  /// Largest change of a tension per second (tension space); +inf for none.
  double max_tension_rate_N_per_s = std::numeric_limits<double>::infinity();
  double command_period_s = 0.0;  ///< how often the first stage is applied; 0 = sample_time_s
  /// Virtual space: the mapped tensions also keep the tension rate limit (the plan itself is unchanged).
  bool limit_mapped_tension_rate = false;
  double min_insertion_speed_mm_per_s = -1.0;
  double max_insertion_speed_mm_per_s = 24.0;
  double max_bend_rate_rad_per_s = 5.0;  ///< |u_x|, |u_y| bound (virtual space)
  MpcSolverSettings solver{};
};

enum class MpcStatus {
  converged,         ///< NLopt met a tolerance
  max_evaluations,   ///< stopped at the evaluation budget; best point used
  max_time,          ///< stopped at the time budget; best point used
  roundoff_limited,  ///< NLopt stopped on roundoff; best point used
  solver_failure,    ///< NLopt failed; best point used
  invalid_input,     ///< non-finite measurement or reference; zero command
  infeasible,        ///< no plan found keeps every clearance; best point used (MpcStepResult says which)
};
std::string_view mpcStatusName(MpcStatus status);
inline bool mpcStatusIsFailure(MpcStatus status) {
  return status == MpcStatus::solver_failure || status == MpcStatus::invalid_input ||
         status == MpcStatus::infeasible;
}
/// NLopt algorithms that take inequality constraints (the constrained solve's choices).
bool takesInequalityConstraints(std::string_view nlopt_algorithm_name);

struct MpcStepResult {
  VirtualInput virtual_input = VirtualInput::Zero();  ///< first stage, to apply now
  TensionRequest tensions{};                          ///< tensions for the first stage
  double cost = 0.0;
  int evaluations = 0;
  MpcStatus status = MpcStatus::converged;
  /// With clearance constraints: how far the plan falls short of the tightest one [mm] (<= 0: kept), which
  /// constraint and at which stage (1..N).
  double clearance_shortfall_mm = 0.0;
  int limiting_constraint = -1, limiting_stage = -1;
  bool constrained_solve = false;  ///< solved with the constraints (the unconstrained optimum came too close)
};

class BilinearMpc final {
 public:
  /// Throws std::invalid_argument on inconsistent settings (bounds, weights, horizon, unknown algorithm).
  BilinearMpc(const MpcSettings& settings, TensionMapping mapping);
  ~BilinearMpc();
  BilinearMpc(const BilinearMpc&) = delete;
  BilinearMpc& operator=(const BilinearMpc&) = delete;

  const MpcSettings& settings() const { return settings_; }
  const TensionMapping& mapping() const { return mapping_; }
  int horizon() const { return settings_.horizon; }
  /// Number of reference points solve() reads: N + 1 (stages 0..N).
  int previewLength() const { return settings_.horizon + 1; }
  int decisionSize() const { return stage_size_ * settings_.horizon; }

  /// Forget the warm start; the applied tensions are zero again.
  void reset();

  /// The tensions applied now [N] (tension space: the reference of the change penalty and the rate bound).
  /// solve() assumes its own first stage is applied; a host that sent something else (clamped, held) says
  /// so here. Non-finite values are ignored; the rest is clamped to [0, max tension].
  void setAppliedTensions(const Eigen::Vector3d& tensions_N);
  const Eigen::Vector3d& appliedTensions() const { return applied_tensions_N_; }
  /// Tightens the tension rate limit to rate_N_per_s if that is lower (the device's or the host's limit).
  /// Throws std::invalid_argument unless rate_N_per_s > 0.
  void limitTensionRate(double rate_N_per_s);
  double tensionRateLimit() const { return tension_rate_limit_N_per_s_; }

  /// Every predicted tip position (stages 1..N) keeps each constraint's required distance; the solve then
  /// uses settings().solver.constrained_algorithm. An empty list removes them. Throws std::invalid_argument
  /// for an algorithm that takes no inequality constraints or a constraint without a distance.
  void setClearanceConstraints(std::vector<ClearanceConstraint> constraints);
  const std::vector<ClearanceConstraint>& clearanceConstraints() const { return constraints_; }
  /// c_k = required - distance of each constraint k = (stage - 1) * constraints + constraint, and (if
  /// jacobian is non-null, row-major constraints x decisionSize()) its gradient, for decision z (problem data
  /// of the last solve or evaluateCost).
  void evaluateClearance(const double* z, double* values, double* jacobian);

  /// One receding-horizon step from the measured state. reference_preview_mm has previewLength() columns,
  /// column i = p_ref(t_k + i Ts). Allocates nothing.
  MpcStepResult solve(const TipState& measured_state,
                      const Eigen::Ref<const Eigen::Matrix3Xd>& reference_preview_mm);

  /// J and (if gradient is non-null) dJ/dz for decision vector z, for the given problem data.
  double evaluateCost(const TipState& initial_state,
                      const Eigen::Ref<const Eigen::Matrix3Xd>& reference_preview_mm,
                      const Eigen::Ref<const Eigen::VectorXd>& decision, Eigen::Ref<Eigen::VectorXd> gradient,
                      bool want_gradient);

  /// The last solution (decision vector), e.g. for plotting the plan.
  const Eigen::VectorXd& lastDecision() const { return decision_; }
  /// The virtual input that decision stage `stage` stands for.
  VirtualInput stageVirtualInput(const Eigen::Ref<const Eigen::VectorXd>& decision, int stage) const;

 private:
  struct NloptHandle;
  std::unique_ptr<NloptHandle> makeNlopt(const std::string& algorithm_name, double x_tolerance,
                                         double cost_tolerance);
  MpcStatus solveWithNlopt(NloptHandle& handle, double& cost);
  static void nloptClearance(unsigned m, double* values, unsigned n, const double* z, double* jacobian,
                             void* self);
  /// The tightest clearance of the plan in decision_ into result.
  void measureClearance(MpcStepResult& result);
  MpcStatus solveWithIlqr(double& cost);
  /// Largest free projected-gradient entry allowed, relative to 1 + |J|, to accept a stalled solve.
  static constexpr double kStationaryGradientTolerance = 1e-6;
  /// A clearance kept to within this [mm] is kept (NLopt's constraint tolerance and the feasibility check).
  static constexpr double kClearanceToleranceMm = 1e-4;
  /// rho of the stages' smooth maximum per obstacle [1/mm]: at most log(N) / rho (0.08 mm at N = 5) more
  /// conservative than the exact maximum.
  static constexpr double kClearanceSmoothingPerMm = 20.0;
  /// A constrained plan farther than this inside every required clearance [mm] lets the next step try the
  /// unconstrained solver first again.
  static constexpr double kClearanceReleaseMm = 0.05;
  bool isStationary(double cost);
  /// Bounds of this solve: the static box, tensions narrowed to what the rate limit can reach.
  void updateBounds();
  double commandPeriodS() const;
  /// Virtual space: the mapped tensions moved no further from the applied ones than the rate allows.
  void keepTensionRate(TensionRequest& request) const;
  /// r_dtau sum |tau_i - tau_{i-1}|^2 and (if gradient is non-null) its gradient added in.
  double tensionChangeCost(const double* z, double* gradient) const;
  double costAndGradient(const double* z, double* gradient);
  static double nloptObjective(unsigned n, const double* z, double* gradient, void* self);
  void stageInputAndJacobian(const double* z, VirtualInput& input,
                             Eigen::Matrix<double, 3, 4>& jacobian) const;

  MpcSettings settings_;
  TensionMapping mapping_;
  int stage_size_;
  std::unique_ptr<NloptHandle> nlopt_;
  std::unique_ptr<NloptHandle> constrained_nlopt_;  ///< with clearance constraints, instead of the others
  std::unique_ptr<TensionSpaceIlqr> ilqr_;          ///< with kBoxIlqrAlgorithm, instead of NLopt
  std::vector<ClearanceConstraint> constraints_;
  Eigen::Matrix<double, 6, Eigen::Dynamic> sensitivity_, sensitivity_next_;  ///< d state / d z
  Eigen::VectorXd clearance_values_;                                         ///< one per stage and constraint
  Eigen::VectorXd warm_start_;
  bool last_solve_constrained_ = false;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> clearance_jacobian_;
  double objective_scale_ = 1.0;  ///< what NLopt's objective is multiplied by (constrained solves)

  // Problem data and workspace, sized once.
  TipState initial_state_;
  Eigen::Matrix3Xd reference_;
  Eigen::VectorXd decision_, box_lower_, box_upper_, lower_bounds_, upper_bounds_, best_decision_,
      gradient_workspace_;
  Eigen::Vector3d applied_tensions_N_ = Eigen::Vector3d::Zero();
  double tension_rate_limit_N_per_s_;
  double best_cost_ = 0.0;
  int evaluations_ = 0;
  std::vector<TipStepLinearization> steps_;
  std::vector<Eigen::Matrix<double, 3, 4>> input_jacobians_;
  std::vector<VirtualInput> stage_inputs_;
  bool warm_ = false;
};

}  // namespace stylet
