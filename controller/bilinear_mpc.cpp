#include "controller/bilinear_mpc.hpp"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace stylet {

std::optional<ReferenceMode> parseReferenceMode(std::string_view name) {
  if (name == "preview") return ReferenceMode::preview;
  if (name == "held") return ReferenceMode::held;
  return std::nullopt;
}
std::string_view referenceModeName(ReferenceMode mode) {
  return mode == ReferenceMode::preview ? "preview" : "held";
}

std::optional<InputSpace> parseInputSpace(std::string_view name) {
  if (name == "virtual") return InputSpace::virtual_rates;
  if (name == "tensions") return InputSpace::tendon_tensions;
  return std::nullopt;
}
std::string_view inputSpaceName(InputSpace space) {
  return space == InputSpace::virtual_rates ? "virtual" : "tensions";
}

std::string_view mpcStatusName(MpcStatus status) {
  switch (status) {
    case MpcStatus::converged:
      return "converged";
    case MpcStatus::max_evaluations:
      return "max_evaluations";
    case MpcStatus::max_time:
      return "max_time";
    case MpcStatus::roundoff_limited:
      return "roundoff_limited";
    case MpcStatus::solver_failure:
      return "solver_failure";
    case MpcStatus::invalid_input:
      return "invalid_input";
    case MpcStatus::infeasible:
      return "infeasible";
  }
  return "unknown";
}

bool takesInequalityConstraints(std::string_view name) {
  return name == "LD_SLSQP" || name == "LD_MMA" || name == "LD_CCSAQ" || name == "LN_COBYLA";
}

struct BilinearMpc::NloptHandle {
  nlopt_opt opt = nullptr;
  ~NloptHandle() {
    if (opt) nlopt_destroy(opt);
  }
};

namespace {

void require(bool condition, const char* message) {
  if (!condition) throw std::invalid_argument(message);
}

bool allFinite(const Eigen::Ref<const Eigen::MatrixXd>& m) { return m.allFinite(); }

}  // namespace

BilinearMpc::BilinearMpc(const MpcSettings& settings, TensionMapping mapping)
    : settings_(settings),
      mapping_(std::move(mapping)),
      stage_size_(settings.input_space == InputSpace::virtual_rates ? 3 : 4),
      nlopt_(std::make_unique<NloptHandle>()),
      tension_rate_limit_N_per_s_(settings.max_tension_rate_N_per_s) {
  const MpcSettings& s = settings_;
  require(s.horizon >= 1 && s.horizon <= 200, "horizon must be between 1 and 200 stages");
  require(std::isfinite(s.sample_time_s) && s.sample_time_s > 0.0, "sample time must be > 0 s");
  require(s.position_weight.allFinite() && (s.position_weight.array() >= 0.0).all() &&
              s.position_weight.sum() > 0.0,
          "position weight must be finite, >= 0 and not all zero");
  require(s.virtual_input_weight.allFinite() && (s.virtual_input_weight.array() >= 0.0).all(),
          "virtual input weight must be finite and >= 0");
  require(std::isfinite(s.tension_space_speed_weight) && s.tension_space_speed_weight >= 0.0 &&
              std::isfinite(s.tension_space_tension_weight) && s.tension_space_tension_weight >= 0.0,
          "tension-space weights must be finite and >= 0");
  require(std::isfinite(s.tension_change_weight) && s.tension_change_weight >= 0.0,
          "tension change weight must be finite and >= 0");
  require(s.max_tension_rate_N_per_s > 0.0, "tension rate limit must be > 0 N/s (+inf for none)");
  require(std::isfinite(s.command_period_s) && s.command_period_s >= 0.0, "command period must be >= 0 s");
  require(std::isfinite(s.min_insertion_speed_mm_per_s) && std::isfinite(s.max_insertion_speed_mm_per_s) &&
              s.min_insertion_speed_mm_per_s < s.max_insertion_speed_mm_per_s,
          "insertion speed bounds must be finite with min < max");
  require(std::isfinite(s.max_bend_rate_rad_per_s) && s.max_bend_rate_rad_per_s >= 0.0,
          "bend rate bound must be finite and >= 0 rad/s");
  require(s.solver.max_evaluations >= 1, "solver max evaluations must be >= 1");
  require(std::isfinite(s.solver.relative_x_tolerance) && s.solver.relative_x_tolerance >= 0.0 &&
              std::isfinite(s.solver.relative_cost_tolerance) && s.solver.relative_cost_tolerance >= 0.0,
          "solver tolerances must be finite and >= 0");
  require(std::isfinite(s.solver.max_time_s) && s.solver.max_time_s >= 0.0, "solver max time must be >= 0 s");
  const bool ilqr = s.solver.algorithm == kBoxIlqrAlgorithm;
  require(!ilqr || s.input_space == InputSpace::tendon_tensions,
          "the box_ilqr solver is for the tension input space");
  const nlopt_algorithm algorithm =
      ilqr ? NLOPT_LD_LBFGS : nlopt_algorithm_from_string(s.solver.algorithm.c_str());
  require(static_cast<int>(algorithm) >= 0, "unknown NLopt algorithm name");
  const std::string algorithm_name = nlopt_algorithm_to_string(algorithm);
  require(algorithm_name.rfind("LD_", 0) == 0 || algorithm_name.rfind("LN_", 0) == 0,
          "NLopt algorithm must be a local one (LD_* or LN_*)");
  require(std::isfinite(s.solver.constrained_tolerance) && s.solver.constrained_tolerance > 0.0,
          "solver.constrained_tolerance must be finite and > 0");
  require(takesInequalityConstraints(s.solver.constrained_algorithm),
          "solver.constrained_algorithm must take inequality constraints (LD_SLSQP, LD_MMA, LD_CCSAQ, "
          "LN_COBYLA)");

  const int n = decisionSize();
  decision_ = Eigen::VectorXd::Zero(n);
  best_decision_ = Eigen::VectorXd::Zero(n);
  box_lower_.resize(n);
  box_upper_.resize(n);
  for (int i = 0; i < s.horizon; ++i) {
    const int o = i * stage_size_;
    box_lower_(o) = s.min_insertion_speed_mm_per_s;
    box_upper_(o) = s.max_insertion_speed_mm_per_s;
    for (int j = 1; j < stage_size_; ++j) {
      const bool rates = s.input_space == InputSpace::virtual_rates;
      box_lower_(o + j) = rates ? -s.max_bend_rate_rad_per_s : 0.0;
      box_upper_(o + j) = rates ? s.max_bend_rate_rad_per_s : mapping_.maxTension();
    }
  }
  lower_bounds_ = box_lower_;
  upper_bounds_ = box_upper_;
  gradient_workspace_.resize(n);
  reference_.resize(3, s.horizon + 1);
  steps_.resize(static_cast<std::size_t>(s.horizon));
  input_jacobians_.resize(static_cast<std::size_t>(s.horizon));
  stage_inputs_.resize(static_cast<std::size_t>(s.horizon));

  if (ilqr) {
    ilqr_ = std::make_unique<TensionSpaceIlqr>(
        TensionSpaceProblem{s.horizon, s.sample_time_s, s.prediction_model, s.position_weight,
                            s.tension_space_speed_weight, s.tension_space_tension_weight,
                            s.tension_change_weight},
        mapping_);
    return;
  }
  nlopt_ = makeNlopt(algorithm_name, s.solver.relative_x_tolerance, s.solver.relative_cost_tolerance);
}

BilinearMpc::~BilinearMpc() = default;

std::unique_ptr<BilinearMpc::NloptHandle> BilinearMpc::makeNlopt(const std::string& algorithm_name,
                                                                 double x_tolerance, double cost_tolerance) {
  const MpcSolverSettings& solver = settings_.solver;
  auto handle = std::make_unique<NloptHandle>();
  handle->opt = nlopt_create(nlopt_algorithm_from_string(algorithm_name.c_str()),
                             static_cast<unsigned>(decisionSize()));
  require(handle->opt != nullptr, "NLopt could not create the optimizer");
  nlopt_set_lower_bounds(handle->opt, lower_bounds_.data());
  nlopt_set_upper_bounds(handle->opt, upper_bounds_.data());
  nlopt_set_min_objective(handle->opt, &BilinearMpc::nloptObjective, this);
  nlopt_set_xtol_rel(handle->opt, x_tolerance);
  nlopt_set_ftol_rel(handle->opt, cost_tolerance);
  nlopt_set_maxeval(handle->opt, solver.max_evaluations);
  if (solver.max_time_s > 0.0) nlopt_set_maxtime(handle->opt, solver.max_time_s);
  return handle;
}

void BilinearMpc::setClearanceConstraints(std::vector<ClearanceConstraint> constraints) {
  for (const ClearanceConstraint& c : constraints)
    require(static_cast<bool>(c.signed_distance) && std::isfinite(c.required_mm),
            "a clearance constraint needs a distance function and a finite required clearance");
  constraints_ = std::move(constraints);
  constrained_nlopt_.reset();
  if (constraints_.empty()) return;
  const std::string& name = settings_.solver.constrained_algorithm;
  require(takesInequalityConstraints(name),
          "solver.constrained_algorithm must take inequality constraints (LD_SLSQP, LD_MMA, LD_CCSAQ, "
          "LN_COBYLA)");
  const int n = decisionSize();
  const auto rows = static_cast<Eigen::Index>(settings_.horizon * static_cast<int>(constraints_.size()));
  sensitivity_.setZero(6, n);
  sensitivity_next_.setZero(6, n);
  clearance_values_.setZero(rows);
  warm_start_.setZero(n);
  clearance_jacobian_.setZero(rows, n);
  constrained_nlopt_ =
      makeNlopt(name, settings_.solver.constrained_tolerance, settings_.solver.constrained_tolerance);
  // One constraint per obstacle for NLopt: the smooth maximum over the stages (nloptClearance).
  const auto m = static_cast<unsigned>(constraints_.size());
  const std::vector<double> tolerances(m, kClearanceToleranceMm);
  nlopt_add_inequality_mconstraint(constrained_nlopt_->opt, m, &BilinearMpc::nloptClearance, this,
                                   tolerances.data());
}

void BilinearMpc::evaluateClearance(const double* z, double* values, double* jacobian) {
  const int n = decisionSize();
  const int count = static_cast<int>(constraints_.size());
  TipState state = initial_state_;
  sensitivity_.setZero();
  VirtualInput input;
  Eigen::Matrix<double, 3, 4> input_jacobian;
  Eigen::Vector3d gradient;
  for (int i = 0; i < settings_.horizon; ++i) {
    stageInputAndJacobian(z + i * stage_size_, input, input_jacobian);
    const TipStepLinearization step =
        linearizeTipStep(state, input, settings_.sample_time_s, settings_.prediction_model);
    if (jacobian != nullptr) {
      // Forward sensitivities: S_{i+1} = A_i S_i + B_i dU_i/dz_i on stage i's columns.
      sensitivity_next_.noalias() = step.wrt_state * sensitivity_;
      sensitivity_next_.middleCols(i * stage_size_, stage_size_).noalias() +=
          step.wrt_input * input_jacobian.leftCols(stage_size_);
      sensitivity_.swap(sensitivity_next_);
    }
    state = step.next_state;
    const Eigen::Vector3d tip = tipPosition(state);
    for (int k = 0; k < count; ++k) {
      const ClearanceConstraint& c = constraints_[static_cast<std::size_t>(k)];
      const int row = i * count + k;
      values[row] = c.required_mm - c.signed_distance(tip, gradient);
      if (jacobian == nullptr) continue;
      Eigen::Map<Eigen::RowVectorXd>(jacobian + static_cast<std::ptrdiff_t>(row) * n, n).noalias() =
          -gradient.transpose() * sensitivity_.topRows<3>();
    }
  }
}

// Per obstacle, the stages' constraints c_i aggregated as KS(c) = c_max + log(sum exp(rho (c_i - c_max))) /
// rho, which is >= max c_i (and within log(N) / rho of it): KS <= 0 keeps every stage. SLSQP's subproblem
// grows with the cube of its constraints; one per obstacle instead of one per stage and obstacle is ~2x
// faster.
void BilinearMpc::nloptClearance(unsigned /*m*/, double* values, unsigned n, const double* z,
                                 double* jacobian, void* self) {
  auto* mpc = static_cast<BilinearMpc*>(self);
  mpc->evaluateClearance(z, mpc->clearance_values_.data(),
                         jacobian ? mpc->clearance_jacobian_.data() : nullptr);
  const int count = static_cast<int>(mpc->constraints_.size());
  const int stages = mpc->settings_.horizon;
  for (int k = 0; k < count; ++k) {
    double largest = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < stages; ++i) largest = std::max(largest, mpc->clearance_values_(i * count + k));
    double sum = 0.0;
    for (int i = 0; i < stages; ++i)
      sum += std::exp(kClearanceSmoothingPerMm * (mpc->clearance_values_(i * count + k) - largest));
    values[k] = largest + std::log(sum) / kClearanceSmoothingPerMm;
    if (jacobian == nullptr) continue;
    Eigen::Map<Eigen::RowVectorXd> row(jacobian + static_cast<std::ptrdiff_t>(k) * n, n);
    row.setZero();
    for (int i = 0; i < stages; ++i) {
      const double weight =
          std::exp(kClearanceSmoothingPerMm * (mpc->clearance_values_(i * count + k) - largest)) / sum;
      row += weight * mpc->clearance_jacobian_.row(i * count + k);
    }
  }
}

void BilinearMpc::measureClearance(MpcStepResult& result) {
  if (constraints_.empty()) return;
  evaluateClearance(decision_.data(), clearance_values_.data(), nullptr);
  Eigen::Index worst = 0;
  result.clearance_shortfall_mm = clearance_values_.maxCoeff(&worst);
  const int count = static_cast<int>(constraints_.size());
  result.limiting_constraint = static_cast<int>(worst) % count;
  result.limiting_stage = static_cast<int>(worst) / count + 1;
}

void BilinearMpc::reset() {
  last_solve_constrained_ = false;
  decision_.setZero();
  applied_tensions_N_.setZero();
  warm_ = false;
}

void BilinearMpc::setAppliedTensions(const Eigen::Vector3d& tensions_N) {
  if (!tensions_N.allFinite()) return;
  applied_tensions_N_ = tensions_N.cwiseMax(0.0).cwiseMin(mapping_.maxTension());
}

void BilinearMpc::limitTensionRate(double rate_N_per_s) {
  require(rate_N_per_s > 0.0, "tension rate limit must be > 0 N/s");
  tension_rate_limit_N_per_s_ = std::min(tension_rate_limit_N_per_s_, rate_N_per_s);
}

double BilinearMpc::commandPeriodS() const {
  return settings_.command_period_s > 0.0 ? settings_.command_period_s : settings_.sample_time_s;
}

void BilinearMpc::updateBounds() {
  if (settings_.input_space != InputSpace::tendon_tensions || std::isinf(tension_rate_limit_N_per_s_)) return;
  for (int i = 0; i < settings_.horizon; ++i) {
    // What the rate allows by the time stage i is applied: one command period, then i prediction steps.
    const double reach_N = tension_rate_limit_N_per_s_ * (commandPeriodS() + i * settings_.sample_time_s);
    for (int j = 1; j < 4; ++j) {
      const int index = i * stage_size_ + j;
      const double applied = applied_tensions_N_(j - 1);
      lower_bounds_(index) = std::max(box_lower_(index), applied - reach_N);
      upper_bounds_(index) = std::min(box_upper_(index), applied + reach_N);
    }
  }
  for (NloptHandle* handle : {nlopt_.get(), constrained_nlopt_.get()}) {
    if (handle == nullptr || handle->opt == nullptr) continue;
    nlopt_set_lower_bounds(handle->opt, lower_bounds_.data());
    nlopt_set_upper_bounds(handle->opt, upper_bounds_.data());
  }
}

void BilinearMpc::keepTensionRate(TensionRequest& request) const {
  if (std::isinf(tension_rate_limit_N_per_s_)) return;
  const double step_N = tension_rate_limit_N_per_s_ * commandPeriodS();
  const Eigen::Vector3d limited = request.tensions_N.cwiseMax((applied_tensions_N_.array() - step_N).matrix())
                                      .cwiseMin((applied_tensions_N_.array() + step_N).matrix());
  if (limited == request.tensions_N) return;
  const Eigen::Vector2d wanted =
      request.achieved_curvature_per_mm;  // what the mapping gave, unlimited; the error grows by the limit
  request.tensions_N = limited;
  request.achieved_curvature_per_mm = mapping_.curvatureFromTensions(limited);
  request.curvature_error_per_mm += (request.achieved_curvature_per_mm - wanted).norm();
  for (int j = 0; j < 3; ++j)
    request.saturated[static_cast<std::size_t>(j)] = limited(j) >= mapping_.maxTension() - 1e-9;
}

double BilinearMpc::tensionChangeCost(const double* z, double* gradient) const {
  const double weight = settings_.tension_change_weight;
  if (settings_.input_space != InputSpace::tendon_tensions || weight == 0.0) return 0.0;
  double cost = 0.0;
  for (int i = 0; i < settings_.horizon; ++i) {
    for (int j = 1; j < 4; ++j) {
      const int index = i * stage_size_ + j;
      const double previous = i == 0 ? applied_tensions_N_(j - 1) : z[index - stage_size_];
      const double change = z[index] - previous;
      cost += weight * change * change;
      if (gradient == nullptr) continue;
      gradient[index] += 2.0 * weight * change;
      if (i > 0) gradient[index - stage_size_] -= 2.0 * weight * change;
    }
  }
  return cost;
}

void BilinearMpc::stageInputAndJacobian(const double* z, VirtualInput& input,
                                        Eigen::Matrix<double, 3, 4>& jacobian) const {
  jacobian.setZero();
  if (settings_.input_space == InputSpace::virtual_rates) {
    input << z[0], z[1], z[2];
    jacobian.leftCols<3>().setIdentity();
    return;
  }
  input = mapping_.virtualInputFromTensions(z[0], Eigen::Vector3d(z[1], z[2], z[3]), &jacobian);
}

VirtualInput BilinearMpc::stageVirtualInput(const Eigen::Ref<const Eigen::VectorXd>& decision,
                                            int stage) const {
  VirtualInput input;
  Eigen::Matrix<double, 3, 4> jacobian;
  stageInputAndJacobian(decision.data() + stage * stage_size_, input, jacobian);
  return input;
}

double BilinearMpc::costAndGradient(const double* z, double* gradient) {
  const int N = settings_.horizon;
  const auto& Q = settings_.position_weight;
  const bool rates = settings_.input_space == InputSpace::virtual_rates;
  // Forward pass: predicted states and step Jacobians.
  TipState state = initial_state_;
  Eigen::Vector3d error = tipPosition(state) - reference_.col(0);
  double cost = error.dot(Q.cwiseProduct(error));
  for (int i = 0; i < N; ++i) {
    const double* zi = z + i * stage_size_;
    const auto si = static_cast<std::size_t>(i);
    stageInputAndJacobian(zi, stage_inputs_[si], input_jacobians_[si]);
    if (rates) {
      cost += stage_inputs_[si].dot(settings_.virtual_input_weight.cwiseProduct(stage_inputs_[si]));
    } else {
      cost += settings_.tension_space_speed_weight * zi[0] * zi[0] +
              settings_.tension_space_tension_weight * (zi[1] * zi[1] + zi[2] * zi[2] + zi[3] * zi[3]);
    }
    steps_[si] =
        linearizeTipStep(state, stage_inputs_[si], settings_.sample_time_s, settings_.prediction_model);
    state = steps_[si].next_state;
    error = tipPosition(state) - reference_.col(i + 1);
    cost += error.dot(Q.cwiseProduct(error));
  }
  if (gradient == nullptr) return cost + tensionChangeCost(z, nullptr);
  // Backward pass (discrete adjoint): lambda_i = dJ/ds_i.
  Vector6d lambda = Vector6d::Zero();
  lambda.head<3>() = 2.0 * Q.cwiseProduct(tipPosition(state) - reference_.col(N));
  for (int i = N - 1; i >= 0; --i) {
    const auto si = static_cast<std::size_t>(i);
    const double* zi = z + i * stage_size_;
    double* gi = gradient + i * stage_size_;
    const Eigen::Vector3d d_input = steps_[si].wrt_input.transpose() * lambda;
    if (rates) {
      const Eigen::Vector3d g =
          d_input + 2.0 * settings_.virtual_input_weight.cwiseProduct(stage_inputs_[si]);
      gi[0] = g(0), gi[1] = g(1), gi[2] = g(2);
    } else {
      const Eigen::Vector4d g = input_jacobians_[si].transpose() * d_input;
      gi[0] = g(0) + 2.0 * settings_.tension_space_speed_weight * zi[0];
      for (int j = 1; j < 4; ++j) gi[j] = g(j) + 2.0 * settings_.tension_space_tension_weight * zi[j];
    }
    const TipState& si_state = i == 0 ? initial_state_ : steps_[si - 1].next_state;
    Vector6d next_lambda = steps_[si].wrt_state.transpose() * lambda;
    next_lambda.head<3>() += 2.0 * Q.cwiseProduct(tipPosition(si_state) - reference_.col(i));
    lambda = next_lambda;
  }
  return cost + tensionChangeCost(z, gradient);
}

double BilinearMpc::nloptObjective(unsigned n, const double* z, double* gradient, void* self) {
  auto* mpc = static_cast<BilinearMpc*>(self);
  const double cost = mpc->costAndGradient(z, gradient);
  if (mpc->objective_scale_ != 1.0) {
    // What NLopt sees; the best point is kept by the true cost.
    if (gradient != nullptr)
      for (unsigned i = 0; i < n; ++i) gradient[i] *= mpc->objective_scale_;
    ++mpc->evaluations_;
    if (cost < mpc->best_cost_) mpc->best_cost_ = cost;
    return cost * mpc->objective_scale_;
  }
  ++mpc->evaluations_;
  if (cost < mpc->best_cost_) {  // NLopt may return a worse point when it stops on a failure
    mpc->best_cost_ = cost;
    std::copy(z, z + mpc->decisionSize(), mpc->best_decision_.data());
  }
  return cost;
}

double BilinearMpc::evaluateCost(const TipState& initial_state,
                                 const Eigen::Ref<const Eigen::Matrix3Xd>& reference_preview_mm,
                                 const Eigen::Ref<const Eigen::VectorXd>& decision,
                                 Eigen::Ref<Eigen::VectorXd> gradient, bool want_gradient) {
  if (reference_preview_mm.cols() != previewLength() || decision.size() != decisionSize() ||
      (want_gradient && gradient.size() != decisionSize())) {
    throw std::invalid_argument("evaluateCost: preview or decision of the wrong size");
  }
  initial_state_ = initial_state;
  reference_ = reference_preview_mm;
  return costAndGradient(decision.data(), want_gradient ? gradient.data() : nullptr);
}

bool BilinearMpc::isStationary(double cost) {
  costAndGradient(decision_.data(), gradient_workspace_.data());
  double largest = 0.0;
  for (int i = 0; i < decisionSize(); ++i) {
    const double g = gradient_workspace_(i);
    const bool blocked =
        (decision_(i) <= lower_bounds_(i) && g > 0.0) || (decision_(i) >= upper_bounds_(i) && g < 0.0);
    if (!blocked) largest = std::max(largest, std::abs(g));
  }
  return largest <= kStationaryGradientTolerance * (1.0 + std::abs(cost));
}

MpcStatus BilinearMpc::solveWithNlopt(NloptHandle& handle, double& cost) {
  MpcStatus status = MpcStatus::converged;
  evaluations_ = 0;
  best_cost_ = std::numeric_limits<double>::infinity();
  // With constraints the cost is scaled to about 1 at the start: SLSQP's merit function weighs it against
  // the clearances in mm, and a cost of 1e7 (a target 80 mm away) leaves its line search roundoff-limited.
  objective_scale_ =
      constraints_.empty() ? 1.0 : 1.0 / std::max(1.0, costAndGradient(decision_.data(), nullptr));
  const nlopt_result code = nlopt_optimize(handle.opt, decision_.data(), &cost);
  cost /= objective_scale_;
  objective_scale_ = 1.0;
  // The best objective seen may be infeasible: with constraints, NLopt's own answer is the one.
  if (constraints_.empty() && std::isfinite(best_cost_) && best_cost_ < cost) {
    decision_ = best_decision_;
    cost = best_cost_;
  }
  switch (code) {
    case NLOPT_SUCCESS:
    case NLOPT_STOPVAL_REACHED:
    case NLOPT_FTOL_REACHED:
    case NLOPT_XTOL_REACHED:
      status = MpcStatus::converged;
      break;
    case NLOPT_MAXEVAL_REACHED:
      status = MpcStatus::max_evaluations;
      break;
    case NLOPT_MAXTIME_REACHED:
      status = MpcStatus::max_time;
      break;
    case NLOPT_ROUNDOFF_LIMITED:
      status = MpcStatus::roundoff_limited;
      break;
    default:
      // Quasi-Newton line searches report a generic failure when they cannot improve an optimum further:
      // call it converged only if the point satisfies first-order optimality (with constraints, the
      // feasibility check after the solve judges the point).
      status = !constraints_.empty() ? MpcStatus::roundoff_limited
               : isStationary(cost)  ? MpcStatus::converged
                                     : MpcStatus::solver_failure;
      break;
  }
  return status;
}

MpcStatus BilinearMpc::solveWithIlqr(double& cost) {
  const IlqrOutcome outcome =
      ilqr_->solve(initial_state_, reference_, applied_tensions_N_, lower_bounds_, upper_bounds_, decision_,
                   settings_.solver.relative_cost_tolerance, settings_.solver.max_evaluations);
  evaluations_ = outcome.rollouts;
  cost = outcome.cost;
  return outcome.converged ? MpcStatus::converged : MpcStatus::max_evaluations;
}

MpcStepResult BilinearMpc::solve(const TipState& measured_state,
                                 const Eigen::Ref<const Eigen::Matrix3Xd>& reference_preview_mm) {
  MpcStepResult result;
  if (reference_preview_mm.cols() != previewLength() || !allFinite(measured_state) ||
      !allFinite(reference_preview_mm) || measured_state.tail<3>().norm() < 1e-9) {
    result.status = MpcStatus::invalid_input;
    return result;
  }
  initial_state_ = measured_state;
  initial_state_.tail<3>().normalize();
  if (settings_.reference_mode == ReferenceMode::preview) {
    reference_ = reference_preview_mm;
  } else {
    reference_.colwise() = reference_preview_mm.col(0);
  }
  // Warm start: the previous plan shifted by one stage, its last stage repeated.
  const int n = decisionSize();
  if (warm_) {
    std::copy(decision_.data() + stage_size_, decision_.data() + n, decision_.data());  // no temporary
  }
  updateBounds();
  decision_ = decision_.cwiseMax(lower_bounds_).cwiseMin(upper_bounds_);
  double cost = 0.0;
  // With clearance constraints the unconstrained solver goes first: where its optimum keeps every clearance,
  // no constraint is active and it is the constrained problem's optimum too (zero multipliers). A plan that
  // comes too close is solved again with the constrained algorithm, from the shifted plan; while the last
  // step needed that, the constrained solve goes straight away.
  if (constrained_nlopt_ && !last_solve_constrained_) {
    warm_start_ = decision_;
    result.status = ilqr_ ? solveWithIlqr(cost) : solveWithNlopt(*nlopt_, cost);
    result.constrained_solve = false;
    if (std::isfinite(cost) && decision_.allFinite()) {
      evaluateClearance(decision_.data(), clearance_values_.data(), nullptr);
      result.constrained_solve = clearance_values_.maxCoeff() > 0.0;
    }
    if (result.constrained_solve) {
      const int unconstrained_evaluations = evaluations_;
      decision_ = warm_start_;
      result.status = solveWithNlopt(*constrained_nlopt_, cost);
      evaluations_ += unconstrained_evaluations;
    }
  } else if (constrained_nlopt_) {
    result.status = solveWithNlopt(*constrained_nlopt_, cost);
    result.constrained_solve = true;
  } else {
    result.status = ilqr_ ? solveWithIlqr(cost) : solveWithNlopt(*nlopt_, cost);
  }
  const bool was_constrained = last_solve_constrained_;
  last_solve_constrained_ = result.constrained_solve;
  if (!std::isfinite(cost) || !decision_.allFinite()) {
    if (was_constrained) last_solve_constrained_ = false;  // no plan to judge: try the unconstrained one
    result.status = MpcStatus::solver_failure;
    decision_.setZero();
    warm_ = false;
    return result;
  }
  warm_ = true;
  result.cost = cost;
  result.evaluations = evaluations_;
  measureClearance(result);
  // Solved with the constraints straight away: while the plan stays within kClearanceReleaseMm of a required
  // clearance it goes on so; farther, the next step tries the unconstrained optimum again.
  if (was_constrained && constrained_nlopt_)
    last_solve_constrained_ = result.constrained_solve = result.clearance_shortfall_mm > -kClearanceReleaseMm;
  if (result.clearance_shortfall_mm > kClearanceToleranceMm) result.status = MpcStatus::infeasible;
  result.virtual_input = stageVirtualInput(decision_, 0);
  if (settings_.input_space == InputSpace::virtual_rates) {
    result.tensions = mapping_.tensionsForVirtualInput(result.virtual_input);
    if (settings_.limit_mapped_tension_rate) keepTensionRate(result.tensions);
    applied_tensions_N_ = result.tensions.tensions_N;
  } else {
    const Eigen::Vector3d tensions = decision_.segment<3>(1);
    result.tensions.tensions_N = tensions;
    applied_tensions_N_ = tensions;
    result.tensions.achieved_curvature_per_mm = mapping_.curvatureFromTensions(tensions);
    for (int j = 0; j < 3; ++j) {
      result.tensions.saturated[static_cast<std::size_t>(j)] = tensions(j) >= mapping_.maxTension() - 1e-9;
    }
  }
  return result;
}

}  // namespace stylet
