// The Newton solve of one increment's equilibrium: Gauss-Newton matrix (reused across increments while they
// converge fast), backtracking, the finite-difference fallback, and step halving (docs/multibody.md, the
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

void QuasiStaticStylet::factorGaussNewtonMatrix() {
  chain_.stationJacobians(station_links_, station_points_, jacobian_);
  hessian_ = joint_stiffness_.asDiagonal();
  for (std::size_t k = 0; k < station_links_.size(); ++k) {
    // A station on link i moves with joints 0..i only.
    const Eigen::Index columns = 3 * (station_links_[k] + 1);
    const auto block = jacobian_.block(3 * static_cast<Eigen::Index>(k), 0, 3, columns);
    hessian_.topLeftCorner(columns, columns).noalias() += block.transpose() * station_stiffness_[k] * block;
  }
  if (has_cutting_line_coupling_) {
    // Stations: ..., tip, start of the tip link. d(penalty force)/dq gains C (J_tip - J_start); the
    // residual's matrix gains -J_tip^T C (J_tip - J_start). Not symmetric: the cutting line is not a
    // potential.
    const Eigen::Index rows = jacobian_.rows();
    const Eigen::MatrixXd tip = jacobian_.middleRows(rows - 6, 3), start = jacobian_.bottomRows(3);
    hessian_.noalias() -= tip.transpose() * cutting_line_coupling_ * (tip - start);
  }
  gauss_newton_.compute(hessian_);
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
}

void QuasiStaticStylet::solveIncrement(double new_travel_mm, double duration_s) {
  const Increment inc = prepareIncrement(new_travel_mm, duration_s);
  bool use_exact = false;
  double last_step = 0.0;
  int iteration = 0;
  // Modified Newton: the Gauss-Newton matrix of the increment's first iteration, refreshed while steps are
  // large (far from the solution the tendon forces' own stiffness, left out of it, matters) or slow. A step
  // that makes the residual worse is halved (backtracking). If that fails, or convergence stays slow (strong
  // tendon and cutting-direction coupling), exact Newton with a finite-difference Jacobian of the residual.
  constexpr int kExactNewtonAfter = 12;
  constexpr double kMaxStepRad = 0.05;  // a trust region: joint angles change little per increment
  Eigen::VectorXd q_before = q_, direction = Eigen::VectorXd::Zero(q_.size());
  double norm_before = std::numeric_limits<double>::infinity(), alpha = 1.0, first_norm = 0.0;
  // The previous increment's matrix is reused while it keeps converging fast (docs/multibody.md, the solver).
  bool need_matrix = !matrix_is_fresh_, refresh_exact = false;
  for (; iteration < settings_.max_iterations; ++iteration) {
    const bool build =
        !use_exact && (need_matrix || last_step > 1e-3 || (iteration > 0 && iteration % 8 == 0));
    evaluateResidual(inc, build);
    double norm = residual_.norm();
    if (iteration == 0) first_norm = norm;
    if (norm > norm_before) {
      if (alpha > 1.0 / 256) {
        alpha *= 0.5;
        q_ = q_before + alpha * direction;
        need_matrix = need_matrix || build;
        continue;
      }
      // Backtracking failed: the matrix is too poor. Back to the best point, with the exact Jacobian.
      q_ = q_before;
      evaluateResidual(inc, false);
      norm = norm_before;
      refresh_exact = true;
    }
    if (iteration == kExactNewtonAfter && !use_exact) refresh_exact = true;
    if (refresh_exact) {
      use_exact = true;
      refresh_exact = false;
      factorFiniteDifferenceJacobian(inc);
    } else if (build) {
      factorGaussNewtonMatrix();
    }
    need_matrix = false;
    if (build) matrix_is_fresh_ = true;
    direction = use_exact ? Eigen::VectorXd(exact_newton_.solve(-residual_))
                          : Eigen::VectorXd(gauss_newton_.solve(-residual_));
    last_step = direction.lpNorm<Eigen::Infinity>();
    if (!std::isfinite(last_step)) break;
    if (last_step > kMaxStepRad) direction *= kMaxStepRad / last_step;
    q_before = q_;
    norm_before = norm;
    alpha = 1.0;
    q_ += direction;
    if (last_step < settings_.angle_tolerance_rad) break;
  }
  constexpr int kReuseWhileIterationsAtMost = 3;
  if (iteration + 1 > kReuseWhileIterationsAtMost || use_exact) matrix_is_fresh_ = false;
  ++statistics_.increments;
  statistics_.newton_iterations += iteration + 1;
  if (!(last_step < settings_.angle_tolerance_rad) || !q_.allFinite()) {
    throw std::runtime_error(
        "multibody stylet: no equilibrium at stage travel " + std::to_string(new_travel_mm) + " mm after " +
        std::to_string(iteration) + " Newton iterations (last step " + std::to_string(last_step) +
        " rad, residual " + std::to_string(norm_before) + " of " + std::to_string(first_norm) + " N mm)");
  }
  stage_travel_mm_ = new_travel_mm;
  chain_.setConfiguration(inc.base_z, q_);
  if (inc.cutting) {
    // The cut follows the cutting line; the tip's small sideways offset from it is elastic deformation
    // of uncut tissue, not cut (appending it would let the offset accumulate once per increment).
    const Eigen::Vector3d cut_direction = (inc.start_direction + tipDirection()).normalized();
    const Eigen::Vector3d front = channel_.front();
    channel_.append(front + std::max(0.0, (tipPosition() - front).dot(cut_direction)) * cut_direction);
  }
  for (std::size_t i = 0; i < samples_.size(); ++i)
    previous_sample_positions_[i] = chain_.stationPosition(samples_[i].link, samples_[i].station);
}

}  // namespace stylet
