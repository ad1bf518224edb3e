#include "apps/study/convergence_analysis.hpp"

#include <cmath>
#include <stdexcept>

namespace stylet {

ConvergenceEstimate estimateConvergence(const std::vector<Eigen::VectorXd>& levels, double ratio,
                                        double tolerance) {
  if (levels.size() < 2 || !(ratio > 1.0))
    throw std::invalid_argument("estimateConvergence: needs two levels and a ratio above 1");
  for (const Eigen::VectorXd& level : levels)
    if (level.size() != levels[0].size())
      throw std::invalid_argument("estimateConvergence: levels of different sizes");
  ConvergenceEstimate e;
  for (std::size_t i = 0; i + 1 < levels.size(); ++i) e.changes.push_back((levels[i + 1] - levels[i]).norm());
  for (std::size_t i = 0; i + 2 < levels.size(); ++i) {
    const double d1 = e.changes[i], d2 = e.changes[i + 1];
    if (d1 <= tolerance || d2 <= tolerance) {
      e.orders.push_back(std::nullopt);
      continue;
    }
    e.orders.push_back(std::log(d1 / d2) / std::log(ratio));
    const double turn = (levels[i + 1] - levels[i]).dot(levels[i + 2] - levels[i + 1]);
    if (turn < 0.0) e.oscillating = true;
  }
  if (e.oscillating) {
    std::size_t farthest = 1;
    for (std::size_t i = 2; i < levels.size(); ++i)
      if ((levels[i] - levels[0]).norm() > (levels[farthest] - levels[0]).norm()) farthest = i;
    e.signed_error = levels[farthest] - levels[0];
  } else {
    const std::optional<double> p = e.orders.empty() ? std::nullopt : e.orders[0];
    e.asymptotic = p && *p > 0.1;
    const double factor = e.asymptotic ? std::pow(ratio, *p) / (std::pow(ratio, *p) - 1.0) : 1.0;
    e.signed_error = (levels[1] - levels[0]) * factor;
  }
  e.error_bound = e.signed_error.norm();
  return e;
}

}  // namespace stylet
