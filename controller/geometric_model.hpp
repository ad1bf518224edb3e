#pragma once
/// @file
/// The paper's geometric bilinear model of the stylet tip (eqs. 1-7).
///
/// State s = (p, d): tip position p [mm] and unit tip direction d. Virtual input u = (u_s, u_x, u_y):
/// insertion speed u_s [mm/s] and the bending rates u_x, u_y [rad/s]. Continuous dynamics:
///   p' = u_s d,   d' = d x (u_x, u_y, 0)   (eq. 1-2), i.e. s' = (u_s B1 + u_x B2 + u_y B3) s (eq. 4).

#include <Eigen/Core>
#include <optional>
#include <string_view>

namespace stylet {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Matrix63d = Eigen::Matrix<double, 6, 3>;

/// s = (p [mm], d [unit]).
using TipState = Vector6d;
/// u = (u_s [mm/s], u_x [rad/s], u_y [rad/s]).
using VirtualInput = Eigen::Vector3d;

inline Eigen::Vector3d tipPosition(const TipState& s) { return s.head<3>(); }
inline Eigen::Vector3d tipDirection(const TipState& s) { return s.tail<3>(); }
inline TipState makeTipState(const Eigen::Vector3d& position_mm, const Eigen::Vector3d& direction) {
  TipState s;
  s << position_mm, direction;
  return s;
}

/// How one sample period Ts is integrated.
enum class Discretization {
  euler,             ///< eq. 7 exactly as written: s+ = (I + Ts(u_s B1 + u_x B2 + u_y B3)) s; |d| grows.
  euler_normalized,  ///< eq. 7, then d <- d/|d|.
  exact,             ///< exact zero-order-hold solution: d rotated by exp(Ts [w]x), p integrated exactly.
};

std::optional<Discretization> parseDiscretization(std::string_view name);
std::string_view discretizationName(Discretization discretization);

/// The constant matrices B1, B2, B3 of eq. 5.
Matrix6d bilinearMatrixB1();
Matrix6d bilinearMatrixB2();
Matrix6d bilinearMatrixB3();

/// Continuous-time state derivative s' (eq. 3).
TipState tipStateDerivative(const TipState& state, const VirtualInput& input);

/// One sample step of length sample_time_s with the input held constant.
TipState stepTipState(const TipState& state, const VirtualInput& input, double sample_time_s,
                      Discretization discretization);

/// One sample step together with its Jacobians d s+/d s and d s+/d u.
struct TipStepLinearization {
  TipState next_state;
  Matrix6d wrt_state;
  Matrix63d wrt_input;
};
TipStepLinearization linearizeTipStep(const TipState& state, const VirtualInput& input, double sample_time_s,
                                      Discretization discretization);

}  // namespace stylet
