#include "controller/tension_space_ilqr.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace stylet {
namespace {

using Vector4 = Eigen::Matrix<double, 4, 1>;
using Matrix4 = Eigen::Matrix<double, 4, 4>;

// H restricted to the free inputs, at the fixed size: a clamped input's row and column are the identity's,
// so a solve with it gives the free inputs' solution and leaves a clamped input's zeroed entry at zero (Eigen
// solves a block of run-time size through its general, packing path; a 4 x 4 has a closed-form inverse).
Matrix4 freeBlock(const Matrix4& H, const std::array<bool, 4>& free) {
  Matrix4 block = H;
  for (int j = 0; j < 4; ++j) {
    if (free[static_cast<std::size_t>(j)]) continue;
    block.row(j).setZero();
    block.col(j).setZero();
    block(j, j) = 1.0;
  }
  return block;
}

// min 1/2 x'Hx + g'x over lower <= x <= upper by projected Newton (H positive definite, 4 variables): the
// Newton step on the free variables, an Armijo search along the projected path; free[j] says which ended
// off their bounds (or at one with the gradient pointing inward).
void solveBoxQp(const Matrix4& H, const Vector4& g, const Vector4& lower, const Vector4& upper, Vector4& x,
                std::array<bool, 4>& free) {
  x = x.cwiseMax(lower).cwiseMin(upper);
  const auto value = [&](const Vector4& y) { return 0.5 * y.dot(H * y) + g.dot(y); };
  for (int iteration = 0; iteration < 30; ++iteration) {
    const Vector4 gradient = g + H * x;
    Vector4 free_gradient = Vector4::Zero();
    int free_count = 0;
    for (int j = 0; j < 4; ++j) {
      const bool clamped = (x(j) <= lower(j) && gradient(j) > 0.0) || (x(j) >= upper(j) && gradient(j) < 0.0);
      free[static_cast<std::size_t>(j)] = !clamped;
      if (!clamped) {
        free_gradient(j) = gradient(j);
        ++free_count;
      }
    }
    if (free_count == 0) return;
    if (free_gradient.norm() <= 1e-13 * (1.0 + g.norm())) return;
    // A principal block of a positive definite H is positive definite too.
    const Vector4 search = -(freeBlock(H, free).inverse() * free_gradient);
    const double before = value(x);
    double length = 1.0;
    Vector4 trial = x;
    bool moved = false;
    for (int halving = 0; halving < 30; ++halving, length *= 0.5) {
      trial = (x + length * search).cwiseMax(lower).cwiseMin(upper);
      if (value(trial) <= before + 0.1 * gradient.dot(trial - x)) {
        moved = true;
        break;
      }
    }
    if (!moved) return;
    const double change = (trial - x).norm();
    x = trial;
    if (change <= 1e-14 * (1.0 + x.norm())) return;
  }
}

}  // namespace

TensionSpaceIlqr::TensionSpaceIlqr(const TensionSpaceProblem& problem, const TensionMapping& mapping)
    : problem_(problem), mapping_(mapping) {
  const auto n = static_cast<std::size_t>(problem.horizon);
  reference_.resize(3, problem.horizon + 1);
  nominal_decision_.resize(4 * problem.horizon);
  candidate_decision_.resize(4 * problem.horizon);
  states_.resize(n + 1);
  candidate_states_.resize(n + 1);
  state_jacobians_.resize(n);
  input_jacobians_.resize(n);
  candidate_state_jacobians_.resize(n);
  candidate_input_jacobians_.resize(n);
  feedforward_.resize(n);
  feedback_.resize(n);
}

double TensionSpaceIlqr::stageCost(int stage, const TipState& state, const Eigen::Vector3d& previous_tensions,
                                   const Vector4& v) const {
  const Eigen::Vector3d error = tipPosition(state) - reference_.col(stage);
  const Eigen::Vector3d tensions = v.tail<3>();
  return error.dot(problem_.position_weight.cwiseProduct(error)) + problem_.speed_weight * v(0) * v(0) +
         problem_.tension_weight * tensions.squaredNorm() +
         problem_.tension_change_weight * (tensions - previous_tensions).squaredNorm();
}

double TensionSpaceIlqr::rollout(const Eigen::VectorXd& decision) {
  std::vector<TipState>& states = states_;
  const int N = problem_.horizon;
  double cost = 0.0;
  states[0] = initial_state_;
  Eigen::Vector3d previous = applied_;
  Eigen::Matrix<double, 3, 4> mapping_jacobian;
  for (int i = 0; i < N; ++i) {
    const auto si = static_cast<std::size_t>(i);
    const Vector4 v = decision.segment<4>(4 * i);
    cost += stageCost(i, states[si], previous, v);
    const TipStepLinearization step =
        linearizeTipStep(states[si], mapping_.virtualInputFromTensions(v(0), v.tail<3>(), &mapping_jacobian),
                         problem_.sample_time_s, problem_.prediction_model);
    state_jacobians_[si] = step.wrt_state;
    input_jacobians_[si] = step.wrt_input * mapping_jacobian;
    states[si + 1] = step.next_state;
    previous = v.tail<3>();
  }
  const Eigen::Vector3d error = tipPosition(states[static_cast<std::size_t>(N)]) - reference_.col(N);
  return cost + error.dot(problem_.position_weight.cwiseProduct(error));
}

double TensionSpaceIlqr::rolloutCandidate(double step, const Eigen::VectorXd& lower,
                                          const Eigen::VectorXd& upper) {
  // The closed-loop update of DDP: each stage's input corrected for how far the state moved from the
  // nominal one; the candidate's states and Jacobians are kept for the next backward pass.
  const int N = problem_.horizon;
  double cost = 0.0;
  candidate_states_[0] = initial_state_;
  Eigen::Vector3d previous = applied_, nominal_previous = applied_;
  Eigen::Matrix<double, 3, 4> mapping_jacobian;
  for (int i = 0; i < N; ++i) {
    const auto si = static_cast<std::size_t>(i);
    Vector9 deviation;
    deviation << candidate_states_[si] - states_[si], previous - nominal_previous;
    const Vector4 v =
        (nominal_decision_.segment<4>(4 * i) + step * feedforward_[si] + feedback_[si] * deviation)
            .cwiseMax(lower.segment<4>(4 * i))
            .cwiseMin(upper.segment<4>(4 * i));
    candidate_decision_.segment<4>(4 * i) = v;
    cost += stageCost(i, candidate_states_[si], previous, v);
    const TipStepLinearization linear = linearizeTipStep(
        candidate_states_[si], mapping_.virtualInputFromTensions(v(0), v.tail<3>(), &mapping_jacobian),
        problem_.sample_time_s, problem_.prediction_model);
    candidate_state_jacobians_[si] = linear.wrt_state;
    candidate_input_jacobians_[si] = linear.wrt_input * mapping_jacobian;
    candidate_states_[si + 1] = linear.next_state;
    nominal_previous = nominal_decision_.segment<3>(4 * i + 1);
    previous = v.tail<3>();
  }
  const Eigen::Vector3d error =
      tipPosition(candidate_states_[static_cast<std::size_t>(N)]) - reference_.col(N);
  return cost + error.dot(problem_.position_weight.cwiseProduct(error));
}

bool TensionSpaceIlqr::backwardPass(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                                    double regularization) {
  const int N = problem_.horizon;
  const Eigen::Vector3d q = problem_.position_weight;
  const double r_change = problem_.tension_change_weight;
  Vector9 value_gradient = Vector9::Zero();
  Matrix9 value_hessian = Matrix9::Zero();
  value_gradient.head<3>() =
      2.0 * q.cwiseProduct(tipPosition(states_[static_cast<std::size_t>(N)]) - reference_.col(N));
  value_hessian.topLeftCorner<3, 3>() = (2.0 * q).asDiagonal();
  expected_linear_ = expected_quadratic_ = 0.0;
  for (int i = N - 1; i >= 0; --i) {
    const auto si = static_cast<std::size_t>(i);
    const Vector4 v = nominal_decision_.segment<4>(4 * i);
    const Eigen::Vector3d previous =
        i == 0 ? applied_ : Eigen::Vector3d(nominal_decision_.segment<3>(4 * i - 3));
    const Eigen::Vector3d change = v.tail<3>() - previous;
    // The augmented state x = (tip state s, previous tensions w): s+ = A_s s + B_s v, w+ = E v with
    // E = [0 I] to first order; the products below use that structure (A is zero outside A_s).
    const Matrix6d& As = state_jacobians_[si];
    const Eigen::Matrix<double, 6, 4>& Bs = input_jacobians_[si];
    // The stage cost's derivatives (exact: it is quadratic in x and v).
    Vector9 Qx = Vector9::Zero();
    Qx.head<3>() = 2.0 * q.cwiseProduct(tipPosition(states_[si]) - reference_.col(i));
    Qx.head<6>() += As.transpose() * value_gradient.head<6>();
    Qx.tail<3>() = -2.0 * r_change * change;
    Vector4 Qu;
    Qu(0) = 2.0 * problem_.speed_weight * v(0);
    Qu.tail<3>() = 2.0 * problem_.tension_weight * v.tail<3>() + 2.0 * r_change * change;
    Qu += Bs.transpose() * value_gradient.head<6>();
    Qu.tail<3>() += value_gradient.tail<3>();
    Matrix94 VB = value_hessian.leftCols<6>() * Bs;  // V B
    VB.rightCols<3>() += value_hessian.rightCols<3>();
    Matrix4 Quu = Bs.transpose() * VB.topRows<6>();
    Quu.bottomRows<3>() += VB.bottomRows<3>();  // E' (V B)_w
    Quu(0, 0) += 2.0 * problem_.speed_weight;
    Quu.bottomRightCorner<3, 3>().diagonal().array() += 2.0 * (problem_.tension_weight + r_change);
    Matrix49 Qux = Matrix49::Zero();
    Qux.leftCols<6>() = VB.topRows<6>().transpose() * As;
    Qux.bottomRightCorner<3, 3>().diagonal().array() -= 2.0 * r_change;
    Matrix9 Qxx = Matrix9::Zero();
    // Small fixed sizes: coefficient-wise products (Eigen would take its blocked GEMM path for these).
    Qxx.topLeftCorner<6, 6>() =
        (As.transpose().lazyProduct(value_hessian.topLeftCorner<6, 6>())).lazyProduct(As);
    Qxx.topLeftCorner<3, 3>().diagonal() += 2.0 * q;
    Qxx.bottomRightCorner<3, 3>().diagonal().array() += 2.0 * r_change;
    const Matrix4 regularized = Quu + regularization * Matrix4::Identity();
    if (Eigen::LLT<Matrix4>(regularized).info() != Eigen::Success) return false;
    const Matrix4 inverse = regularized.inverse();  // 4 x 4: closed form, cheaper than triangular solves

    const Vector4 low = lower.segment<4>(4 * i) - v, high = upper.segment<4>(4 * i) - v;
    Vector4 k = -(inverse * Qu);
    Matrix49 K;
    const bool unconstrained = (k.array() >= low.array()).all() && (k.array() <= high.array()).all();
    if (unconstrained) {
      K = -inverse.lazyProduct(Qux);  // the unconstrained step lies in the box: every input free
    } else {
      k = feedforward_[si];  // last iteration's step: a good start for the box QP
      std::array<bool, 4> free{};
      solveBoxQp(regularized, Qu, low, high, k, free);
      // The gains of the free inputs from their block of the Hessian; a clamped input has none.
      Matrix49 coupling = Qux;
      for (int j = 0; j < 4; ++j)
        if (!free[static_cast<std::size_t>(j)]) coupling.row(j).setZero();
      K = -freeBlock(regularized, free).inverse().lazyProduct(coupling);
    }
    feedforward_[si] = k;
    feedback_[si] = K;
    expected_linear_ += k.dot(Qu);
    expected_quadratic_ += 0.5 * k.dot(Quu * k);
    if (unconstrained && regularization == 0.0) {
      // k = -Quu^-1 Qu and K = -Quu^-1 Qux: the general update below reduces to this.
      value_gradient = Qx + K.transpose() * Qu;
      value_hessian = Qxx + Qux.transpose().lazyProduct(K);
    } else {
      // V' = Qxx + K'Quu K + K'Qux + Qux'K: with the symmetrisation below it is Qxx + K'(Quu K + 2 Qux),
      // one product of 9 x 4 by 4 x 9 instead of three.
      value_gradient = Qx + K.transpose() * (Quu * k + Qu) + Qux.transpose() * k;
      const Matrix49 coupled = Quu.lazyProduct(K) + 2.0 * Qux;
      value_hessian = Qxx + K.transpose().lazyProduct(coupled);
    }
    value_hessian = 0.5 * (value_hessian + value_hessian.transpose()).eval();
  }
  return true;
}

IlqrOutcome TensionSpaceIlqr::solve(const TipState& initial_state, const Eigen::Matrix3Xd& reference_mm,
                                    const Eigen::Vector3d& applied_tensions_N, const Eigen::VectorXd& lower,
                                    const Eigen::VectorXd& upper, Eigen::VectorXd& decision,
                                    double relative_cost_tolerance, int max_rollouts) {
  initial_state_ = initial_state;
  reference_ = reference_mm;
  applied_ = applied_tensions_N;
  for (auto& k : feedforward_) k.setZero();
  IlqrOutcome outcome;
  nominal_decision_ = decision.cwiseMax(lower).cwiseMin(upper);
  double cost = rollout(nominal_decision_);
  outcome.rollouts = 1;
  double regularization = 0.0;
  constexpr double kLargestRegularization = 1e8;
  while (outcome.rollouts < max_rollouts) {
    ++outcome.iterations;
    if (!backwardPass(lower, upper, regularization)) {
      regularization = std::max(1e-6, 10.0 * regularization);
      if (regularization > kLargestRegularization) break;
      continue;
    }
    // No descent left in the model: a Gauss-Newton fixed point within the box.
    if (-(expected_linear_ + expected_quadratic_) <= relative_cost_tolerance * std::abs(cost)) {
      outcome.converged = true;
      break;
    }
    bool accepted = false;
    double candidate_cost = cost;
    for (double step = 1.0; step > 1e-4 && outcome.rollouts < max_rollouts; step *= 0.5) {
      candidate_cost = rolloutCandidate(step, lower, upper);
      ++outcome.rollouts;
      const double expected = -(step * expected_linear_ + step * step * expected_quadratic_);
      if (candidate_cost < cost && cost - candidate_cost >= 0.1 * expected) {
        accepted = true;
        break;
      }
    }
    if (!accepted) {
      regularization = std::max(1e-6, 10.0 * regularization);
      if (regularization > kLargestRegularization) break;
      continue;
    }
    std::swap(nominal_decision_, candidate_decision_);
    std::swap(states_, candidate_states_);
    std::swap(state_jacobians_, candidate_state_jacobians_);
    std::swap(input_jacobians_, candidate_input_jacobians_);
    const double reduction = cost - candidate_cost;
    cost = candidate_cost;
    regularization = regularization > 1e-6 ? regularization / 10.0 : 0.0;
    if (reduction <= relative_cost_tolerance * std::abs(cost)) {
      outcome.converged = true;
      break;
    }
  }
  decision = nominal_decision_;
  outcome.cost = cost;
  return outcome;
}

}  // namespace stylet
