// The Newton solve of one increment's equilibrium: the tangent (reused across increments while they converge
// fast), backtracking, the finite-difference fallback, and step halving (docs/multibody.md, the
// solver).

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "simulation/multibody/quasi_static_stylet.hpp"

namespace stylet {

void QuasiStaticStylet::solveSubdividing(double new_travel_mm, double duration_s,
                                         const Eigen::Vector3d& from_N, const Eigen::Vector3d& to_N,
                                         int depth) {
  const Eigen::VectorXd q_start = q_;
  const Eigen::Vector3d commanded = tensions_N_;
  const double start_travel_mm = stage_travel_mm_;
  tensions_N_ = to_N;
  try {
    solveIncrement(new_travel_mm, duration_s);
    equilibrium_tensions_N_ = to_N;
    tensions_N_ = commanded;
    return;
  } catch (const std::runtime_error&) {
    q_ = q_start;
    tensions_N_ = commanded;
    // Out of Newton's reach (a large tension step from rest, a tight turn): take the step in halves, both the
    // stage travel and the tension change. Nothing else has changed: the channel grows only on success.
    constexpr int kMaxHalvings = 6;
    if (depth >= kMaxHalvings) throw;
  }
  const double middle_travel_mm = 0.5 * (start_travel_mm + new_travel_mm);
  const Eigen::Vector3d middle_N = 0.5 * (from_N + to_N);
  solveSubdividing(middle_travel_mm, 0.5 * duration_s, from_N, middle_N, depth + 1);
  solveSubdividing(new_travel_mm, 0.5 * duration_s, middle_N, to_N, depth + 1);
}

void QuasiStaticStylet::assembleDenseTangent() {
  const Eigen::Index n = q_.size();
  tangent_.setZero(n, n);
  force_derivatives_.addTo(chain_, tangent_, &joint_load_stiffness_);
  tangent_ = -tangent_;  // dR/dq = K - dQ/dq
  tangent_.diagonal() += joint_stiffness_;
}

void QuasiStaticStylet::factorTangent() {
  loads_.jointLoadStiffness(chain_, joint_load_stiffness_);
  // The recursion along the chain in O(links); a dense LU where it does not apply.
  tangent_is_recursive_ =
      recursive_tangent_.factor(chain_, force_derivatives_, joint_load_stiffness_, joint_stiffness_);
  if (!tangent_is_recursive_) {
    assembleDenseTangent();
    tangent_lu_.compute(tangent_);
    ++statistics_.dense_tangent_factorizations;
  }
  ++statistics_.tangent_factorizations;
}

Eigen::VectorXd QuasiStaticStylet::solveTangent(const Eigen::VectorXd& rhs) const {
  return tangent_is_recursive_ ? recursive_tangent_.solve(rhs) : Eigen::VectorXd(tangent_lu_.solve(rhs));
}

void QuasiStaticStylet::factorFiniteDifferenceJacobian(const Increment& inc) {
  const Eigen::VectorXd base_residual = residual_;
  Eigen::MatrixXd jacobian(q_.size(), q_.size());
  constexpr double kStepRad = 1e-7;
  for (Eigen::Index j = 0; j < q_.size(); ++j) {
    q_(j) += kStepRad;
    evaluateResidual(inc, false);
    jacobian.col(j) = (residual_ - base_residual) / kStepRad;
    q_(j) -= kStepRad;
  }
  residual_ = base_residual;
  exact_newton_.compute(jacobian);
  ++statistics_.finite_difference_jacobians;
}

std::pair<double, double> QuasiStaticStylet::tangentDifference(double travel_mm, double duration_s) {
  const Increment inc = prepareIncrement(stage_travel_mm_ + travel_mm, duration_s);
  const Eigen::VectorXd q_start = q_;
  evaluateResidual(inc, true);
  factorTangent();
  // The tangent as Newton uses it: the recursion's product with each unit vector, or the dense matrix.
  Eigen::MatrixXd analytic = tangent_;
  if (tangent_is_recursive_) {
    analytic.resize(q_.size(), q_.size());
    for (Eigen::Index j = 0; j < q_.size(); ++j)
      analytic.col(j) = recursive_tangent_.multiply(Eigen::VectorXd::Unit(q_.size(), j));
  }
  double difference = 0.0;
  constexpr double kStepRad = 1e-7;
  for (Eigen::Index j = 0; j < q_.size(); ++j) {
    q_(j) = q_start(j) + kStepRad;
    evaluateResidual(inc, false);
    const Eigen::VectorXd plus = residual_;
    q_(j) = q_start(j) - kStepRad;
    evaluateResidual(inc, false);
    q_(j) = q_start(j);
    difference = std::max(difference,
                          ((plus - residual_) / (2 * kStepRad) - analytic.col(j)).lpNorm<Eigen::Infinity>());
  }
  evaluateResidual(inc, false);
  chain_.setConfiguration(baseZ(stage_travel_mm_), q_);
  matrix_is_fresh_ = false;
  return {difference, analytic.lpNorm<Eigen::Infinity>()};
}

void QuasiStaticStylet::solveIncrement(double new_travel_mm, double duration_s) {
  const Increment inc = prepareIncrement(new_travel_mm, duration_s);
  const Eigen::VectorXd q_start = q_;
  const double travel_mm = new_travel_mm - stage_travel_mm_;
  const bool tensions_change = tensions_N_ != equilibrium_tensions_N_;
  // A predictor: along a steady insertion q changes smoothly, so the last increment's change, scaled to
  // this one's travel, starts Newton close to the solution (the equilibrium itself does not depend on it).
  const double ratio = last_increment_travel_mm_ != 0.0 ? travel_mm / last_increment_travel_mm_ : 0.0;
  if (!tensions_change && ratio > 0.0 && ratio <= 1.0 + 1e-9) q_ += ratio * last_increment_change_;
  // Damped Newton on the exact tangent. A step is accepted by the natural monotonicity test (Deuflhard):
  // the next Newton correction, computed with the same factorization, must be shorter than this one. The
  // test is in joint angles, so it is not ruled by the stiff tip penalty as the residual's norm would be.
  // A factorization is kept while the corrections it gives shrink fast enough that the iterations still
  // needed cost less than a new one (the previous increment's too, if that one converged in three
  // iterations); a failing test with a stale factorization refactors first and halves the step only with a
  // fresh one. If halving fails, exact Newton with a finite-difference Jacobian of the residual (the last
  // resort, counted in the statistics).
  constexpr double kMaxStepRad = 0.05;          // a trust region: joint angles change little per increment
  constexpr double kGatherAboveStepRad = 1e-3;  // far from the solution each accepted step refactors
  constexpr double kMaxContraction = 0.5;
  constexpr double kChordIterationsPerFactorization = 8;
  constexpr double kMinDamping = 1.0 / 256;
  bool use_exact = false, fresh = !matrix_is_fresh_;
  evaluateResidual(inc, fresh);
  const double first_norm = residual_.norm();
  if (fresh) factorTangent();
  const auto solve = [&](const Eigen::VectorXd& residual) {
    return use_exact ? Eigen::VectorXd(exact_newton_.solve(-residual)) : solveTangent(-residual);
  };
  const auto refactor = [&](bool gathered) {  // a new tangent at q_
    if (!gathered) evaluateResidual(inc, true);
    factorTangent();
    fresh = true;
  };
  Eigen::VectorXd correction = solve(residual_), q_trial;
  double step = correction.lpNorm<Eigen::Infinity>();
  int iteration = 0;
  bool converged = step < settings_.angle_tolerance_rad;
  while (!converged && iteration < settings_.max_iterations && std::isfinite(step)) {
    ++iteration;
    double damping = std::min(1.0, kMaxStepRad / step);
    const bool gather = step > kGatherAboveStepRad;
    double next_step = 0.0, norm = residual_.norm();
    Eigen::VectorXd next_correction;
    // Accepted when the next correction is shorter, or the residual smaller: where a spring switches
    // region the tangent jumps and the first test alone would refuse a step that nearly solves the problem.
    const auto acceptable = [&](double d, double next) {
      return next <= (1.0 - d / 4) * step || next < settings_.angle_tolerance_rad ||
             residual_.norm() <= (1.0 - d / 4) * norm;
    };
    for (;;) {
      q_trial = q_ + damping * correction;
      std::swap(q_, q_trial);
      evaluateResidual(inc, gather);
      next_correction = solve(residual_);
      next_step = next_correction.lpNorm<Eigen::Infinity>();
      std::swap(q_, q_trial);
      if (acceptable(damping, next_step)) break;
      if (!fresh) {  // the factorization is from an earlier point: a new one here, and the step again
        refactor(false);
        norm = residual_.norm();
        correction = solve(residual_);
        step = correction.lpNorm<Eigen::Infinity>();
        damping = std::min(1.0, kMaxStepRad / step);
        continue;
      }
      if (damping > kMinDamping) {
        damping *= 0.5;
        continue;
      }
      break;
    }
    if (!acceptable(damping, next_step)) {
      if (use_exact) break;  // even the finite-difference Jacobian does not descend: give up
      evaluateResidual(inc, false);
      factorFiniteDifferenceJacobian(inc);
      use_exact = true;
      correction = solve(residual_);
      step = correction.lpNorm<Eigen::Infinity>();
      converged = step < settings_.angle_tolerance_rad;
      continue;
    }
    q_ = q_trial;  // accepted; residual_ is the trial's
    if (next_step < settings_.angle_tolerance_rad) {
      correction = next_correction;
      converged = true;
      break;
    }
    // A factorization costs about as much as 8 residuals (the recursion along the chain; more with the
    // dense fallback).
    const double contraction = next_step / step;
    const double chord_iterations_left =
        std::log(settings_.angle_tolerance_rad / next_step) / std::log(std::max(contraction, 1e-300));
    if (!use_exact && (damping < 1.0 || contraction > kMaxContraction ||
                       chord_iterations_left > kChordIterationsPerFactorization)) {
      refactor(gather);
      next_correction = solve(residual_);
      next_step = next_correction.lpNorm<Eigen::Infinity>();
    } else {
      fresh = false;
    }
    correction = next_correction;
    step = next_step;
    converged = step < settings_.angle_tolerance_rad;
  }
  if (converged && std::isfinite(step)) q_ += correction;  // the last, tiny correction
  const double last_step = step;
  constexpr int kReuseWhileIterationsAtMost = 3;
  matrix_is_fresh_ = iteration <= kReuseWhileIterationsAtMost && !use_exact;
  ++statistics_.increments;
  statistics_.newton_iterations += iteration + 1;
  if (!converged || !q_.allFinite()) {
    throw std::runtime_error("multibody stylet: no equilibrium at stage travel " +
                             std::to_string(new_travel_mm) + " mm after " + std::to_string(iteration) +
                             " Newton iterations (last correction " + std::to_string(last_step) +
                             " rad, residual " + std::to_string(residual_.norm()) + " of " +
                             std::to_string(first_norm) + " N mm)");
  }
  last_increment_change_ = q_ - q_start;
  last_increment_travel_mm_ = tensions_change ? 0.0 : travel_mm;
  acceptIncrement(inc, new_travel_mm);
}

void QuasiStaticStylet::acceptIncrement(const Increment& inc, double new_travel_mm) {
  stage_travel_mm_ = new_travel_mm;
  chain_.setConfiguration(inc.base_z, q_);
  if (inc.cutting) {
    const Eigen::Vector3d cut_direction = (inc.start_direction + tipDirection()).normalized();
    const Eigen::Vector3d front = channel_.front(), offset = tipPosition() - front;
    const double along = std::max(0.0, offset.dot(cut_direction));
    if (cutsByForceBalance(along)) {
      // Toward the tip, off the heading by force / stiffness, and as long as the stylet advanced along its
      // heading: the channel's arc keeps pace with the inserted length (the whole chord would outgrow it
      // by 1 / cos(angle) per increment, 3 % where a bang-bang controller zigzags the cut by 0.25 rad).
      channel_.append(front + along * offset.normalized());
    } else {
      // The cut follows the cutting line; the tip's small sideways offset from the penalty is elastic
      // deformation of uncut tissue, not cut (appending it would let it accumulate once per increment).
      channel_.append(front + along * cut_direction);
    }
  }
  rememberLinkPoses();
}

}  // namespace stylet

namespace stylet {

void QuasiStaticStylet::beginExternalIncrement(double new_travel_mm, double duration_s) {
  if (tissue_.lateral_damping_N_s_per_mm2 != 0.0)
    throw std::invalid_argument("the dynamic formulation needs plant.tissue.lateral_damping_N_s_per_mm2 = 0");
  external_increment_ = prepareIncrement(new_travel_mm, duration_s);
  external_end_travel_mm_ = new_travel_mm;
  accepted_q_ = q_;
}

const Eigen::VectorXd& QuasiStaticStylet::externalForces(const Eigen::VectorXd& q, double travel_mm) {
  // The increment's channel and cutting line, the stage where it is now.
  Increment now = external_increment_;
  now.base_z = baseZ(travel_mm);
  now.inserted_mm = tissue_.pre_inserted_depth_mm + travel_mm;
  now.cutting = now.inserted_mm > now.cut_mm + 1e-9;
  placeSamples(now.inserted_mm);
  q_ = q;
  evaluateResidual(now, false);
  q_ = accepted_q_;
  return generalized_;
}

void QuasiStaticStylet::endExternalIncrement(const Eigen::VectorXd& q) {
  if (q.size() != q_.size() || !q.allFinite())
    throw std::runtime_error("multibody stylet: the dynamic state is not finite");
  q_ = q;
  placeSamples(external_increment_.inserted_mm);
  acceptIncrement(external_increment_, external_end_travel_mm_);
  equilibrium_tensions_N_ = tensions_N_;
  ++statistics_.increments;
}

}  // namespace stylet
