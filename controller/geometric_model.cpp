#include "controller/geometric_model.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <unsupported/Eigen/AutoDiff>

#include "controller/cross_matrix.hpp"

namespace stylet {
namespace {

// Even functions of x evaluated from x^2 so that they stay smooth (and differentiable) at x = 0:
// sinc(x) = sin x / x, cosc(x) = (1 - cos x) / x^2, sinc3(x) = (x - sin x) / x^3.
template <typename Scalar>
struct RotationCoefficients {
  Scalar sinc, cosc, sinc3;
};

template <typename Scalar>
RotationCoefficients<Scalar> rotationCoefficients(const Scalar& x_squared) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  if (x_squared < 1e-6) {  // Taylor series; truncation error below 1e-19.
    const Scalar x4 = x_squared * x_squared;
    return {1.0 - x_squared / 6.0 + x4 / 120.0, 0.5 - x_squared / 24.0 + x4 / 720.0,
            1.0 / 6.0 - x_squared / 120.0 + x4 / 5040.0};
  }
  const Scalar x = sqrt(x_squared);
  const Scalar s = sin(x);
  return {s / x, (1.0 - cos(x)) / x_squared, (x - s) / (x_squared * x)};
}

// Exact zero-order-hold step. With W = [w]x, w = (u_x, u_y, 0), d' = -W d, so over a step of length T
//   d+ = exp(-T W) d,  p+ = p + u_s (integral_0^T exp(-t W) dt) d.
template <typename Scalar>
Eigen::Matrix<Scalar, 6, 1> exactStep(const Eigen::Matrix<Scalar, 6, 1>& s,
                                      const Eigen::Matrix<Scalar, 3, 1>& u, double T) {
  const Eigen::Matrix<Scalar, 3, 1> d = s.template tail<3>();
  const Eigen::Matrix<Scalar, 3, 1> w(u(1), u(2), Scalar(0.0));
  const Eigen::Matrix<Scalar, 3, 1> wd = w.cross(d);
  const Eigen::Matrix<Scalar, 3, 1> wwd = w.cross(wd);
  const auto c = rotationCoefficients<Scalar>(w.squaredNorm() * (T * T));
  Eigen::Matrix<Scalar, 6, 1> next;
  next.template head<3>() =
      s.template head<3>() + u(0) * (T * d - (T * T) * c.cosc * wd + (T * T * T) * c.sinc3 * wwd);
  next.template tail<3>() = d - T * c.sinc * wd + (T * T) * c.cosc * wwd;
  return next;
}

TipStepLinearization linearizeExact(const TipState& state, const VirtualInput& input, double T) {
  using Derivatives = Eigen::Matrix<double, 9, 1>;
  using Dual = Eigen::AutoDiffScalar<Derivatives>;
  Eigen::Matrix<Dual, 6, 1> s;
  Eigen::Matrix<Dual, 3, 1> u;
  for (int i = 0; i < 6; ++i) s(i) = Dual(state(i), 9, i);
  for (int i = 0; i < 3; ++i) u(i) = Dual(input(i), 9, 6 + i);
  const Eigen::Matrix<Dual, 6, 1> next = exactStep(s, u, T);
  TipStepLinearization result;
  for (int r = 0; r < 6; ++r) {
    result.next_state(r) = next(r).value();
    result.wrt_state.row(r) = next(r).derivatives().head<6>().transpose();
    result.wrt_input.row(r) = next(r).derivatives().tail<3>().transpose();
  }
  return result;
}

}  // namespace

std::optional<Discretization> parseDiscretization(std::string_view name) {
  if (name == "euler") return Discretization::euler;
  if (name == "euler_normalized") return Discretization::euler_normalized;
  if (name == "exact") return Discretization::exact;
  return std::nullopt;
}

std::string_view discretizationName(Discretization discretization) {
  switch (discretization) {
    case Discretization::euler:
      return "euler";
    case Discretization::euler_normalized:
      return "euler_normalized";
    case Discretization::exact:
      return "exact";
  }
  return "unknown";
}

Matrix6d bilinearMatrixB1() {
  Matrix6d b = Matrix6d::Zero();
  b.topRightCorner<3, 3>().setIdentity();
  return b;
}

Matrix6d bilinearMatrixB2() {
  Matrix6d b = Matrix6d::Zero();
  b.bottomRightCorner<3, 3>() << 0, 0, 0, 0, 0, 1, 0, -1, 0;  // G
  return b;
}

Matrix6d bilinearMatrixB3() {
  Matrix6d b = Matrix6d::Zero();
  b.bottomRightCorner<3, 3>() << 0, 0, -1, 0, 0, 0, 1, 0, 0;  // H
  return b;
}

TipState tipStateDerivative(const TipState& state, const VirtualInput& input) {
  const Eigen::Vector3d d = tipDirection(state);
  return makeTipState(input(0) * d, d.cross(Eigen::Vector3d(input(1), input(2), 0.0)));
}

TipState stepTipState(const TipState& state, const VirtualInput& input, double sample_time_s,
                      Discretization discretization) {
  if (discretization == Discretization::exact) return exactStep<double>(state, input, sample_time_s);
  TipState next = state + sample_time_s * tipStateDerivative(state, input);
  if (discretization == Discretization::euler_normalized) next.tail<3>().normalize();
  return next;
}

TipStepLinearization linearizeTipStep(const TipState& state, const VirtualInput& input, double sample_time_s,
                                      Discretization discretization) {
  if (discretization == Discretization::exact) return linearizeExact(state, input, sample_time_s);
  const double T = sample_time_s;
  const Eigen::Vector3d d = tipDirection(state);
  const Eigen::Vector3d w(input(1), input(2), 0.0);
  TipStepLinearization result;
  // Euler: p+ = p + T u_s d, d+ = d + T d x w = (I - T [w]x) d.
  result.next_state = state + T * tipStateDerivative(state, input);
  result.wrt_state.setIdentity();
  result.wrt_state.topRightCorner<3, 3>() = T * input(0) * Eigen::Matrix3d::Identity();
  result.wrt_state.bottomRightCorner<3, 3>() -= T * crossMatrix(w);
  result.wrt_input.setZero();
  result.wrt_input.topLeftCorner<3, 1>() = T * d;
  // d(d x w)/dw = [d]x, restricted to the (u_x, u_y) columns.
  result.wrt_input.bottomRightCorner<3, 2>() = T * crossMatrix(d).leftCols<2>();
  if (discretization == Discretization::euler_normalized) {
    const Eigen::Vector3d raw = result.next_state.tail<3>();
    const double length = raw.norm();
    const Eigen::Vector3d unit = raw / length;
    const Eigen::Matrix3d projection = (Eigen::Matrix3d::Identity() - unit * unit.transpose()) / length;
    result.next_state.tail<3>() = unit;
    result.wrt_state.bottomRows<3>() = projection * result.wrt_state.bottomRows<3>();
    result.wrt_input.bottomRows<3>() = projection * result.wrt_input.bottomRows<3>();
  }
  return result;
}

}  // namespace stylet
