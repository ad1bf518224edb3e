#include "controller/entry_planner.hpp"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace stylet {
namespace {

// Decision vector: 3 tensions per segment, the insertion length, and the clearance slack t the plan keeps
// from every obstacle (maximised).
struct Problem {
  TipState start;
  Eigen::Vector3d target;
  const std::vector<ClearanceConstraint>* constraints;
  const TensionMapping* mapping;
  EntryPlanSettings settings;
  int evaluations = 0;

  int segments() const { return settings.segments; }
  int lengthIndex() const { return 3 * settings.segments; }
  int slackIndex() const { return 3 * settings.segments + 1; }

  // The tip path for decision z (every point), its final error and each constraint's smallest slack.
  void rollout(const double* z, std::vector<Eigen::Vector3d>* path, double& final_error,
               std::vector<double>& slack) const {
    const double length = z[lengthIndex()];
    const int steps_per_segment =
        std::max(1, static_cast<int>(std::ceil(length / segments() / settings.path_step_mm)));
    const double ds = length / (segments() * steps_per_segment);
    points.clear();
    TipState x = start;
    points.push_back(tipPosition(x));
    for (int s = 0; s < segments(); ++s) {
      const Eigen::Vector3d tensions(z[3 * s], z[3 * s + 1], z[3 * s + 2]);
      // Unit speed for ds seconds: ds mm of insertion at the segment's curvature.
      const VirtualInput input = mapping->virtualInputFromTensions(1.0, tensions);
      for (int i = 0; i < steps_per_segment; ++i) {
        x = stepTipState(x, input, ds, Discretization::exact);
        points.push_back(tipPosition(x));
      }
    }
    final_error = (tipPosition(x) - target).norm();
    slack.assign(constraints->size(), std::numeric_limits<double>::infinity());
    Eigen::Vector3d gradient;
    for (std::size_t k = 0; k < constraints->size(); ++k) {
      const ClearanceConstraint& c = (*constraints)[k];
      // Nearest the obstacle's bounding ball first; a point whose ball distance already exceeds the best
      // so far cannot be closer to the obstacle (the ball's distance bounds it from below).
      order.clear();
      const bool bounded = std::isfinite(c.bound_radius_mm);
      for (std::size_t i = 0; i < points.size(); ++i)
        order.emplace_back(bounded ? (points[i] - c.bound_center_mm).norm() - c.bound_radius_mm
                                   : -std::numeric_limits<double>::infinity(),
                           i);
      std::sort(order.begin(), order.end());
      double best = std::numeric_limits<double>::infinity();
      for (const auto& [bound, i] : order) {
        if (bound >= best) break;
        best = std::min(best, c.signed_distance(points[i], gradient));
      }
      slack[k] = best - c.required_mm;
    }
    if (path) *path = points;
  }
  mutable std::vector<Eigen::Vector3d> points;
  mutable std::vector<std::pair<double, std::size_t>> order;
};

// maximise t: the objective is -t.
double objective(unsigned n, const double* z, double* gradient, void* data) {
  auto* p = static_cast<Problem*>(data);
  if (gradient) std::fill(gradient, gradient + n, 0.0);
  return -z[p->slackIndex()];
}

// m = constraints + 1: t - slack_k <= 0 for each obstacle, final error - tolerance <= 0.
void constraints(unsigned m, double* result, unsigned /*n*/, const double* z, double* /*gradient*/,
                 void* data) {
  auto* p = static_cast<Problem*>(data);
  ++p->evaluations;
  double final_error = 0.0;
  std::vector<double> slack;
  p->rollout(z, nullptr, final_error, slack);
  const double t = z[p->slackIndex()];
  for (std::size_t k = 0; k < slack.size(); ++k) result[k] = t - slack[k];
  result[m - 1] = final_error - 0.1 * p->settings.reach_tolerance_mm;
}

}  // namespace

EntryPlan planEntry(const TipState& start, const Eigen::Vector3d& target_mm,
                    const std::vector<ClearanceConstraint>& obstacles, const TensionMapping& mapping,
                    const EntryPlanSettings& settings) {
  if (settings.segments < 1 || settings.segments > 20 || !(settings.insertion_speed_mm_per_s > 0.0) ||
      !(settings.path_step_mm > 0.0) || !(settings.reach_tolerance_mm > 0.0) ||
      settings.max_evaluations_per_start < 1)
    throw std::invalid_argument("entry plan: segments 1-20, speed, path step and tolerance > 0");
  const double ahead = (target_mm - tipPosition(start)).dot(start.tail<3>().normalized());
  if (!(ahead > 0.0)) throw std::invalid_argument("entry plan: the target is not ahead of the start");
  Problem problem{start, target_mm, &obstacles, &mapping, settings, 0, {}, {}};
  const int n = problem.slackIndex() + 1;
  const double distance = (target_mm - tipPosition(start)).norm();
  const double max_tension = mapping.maxTension();
  std::vector<double> lower(n, 0.0), upper(n, max_tension);
  lower[problem.lengthIndex()] = distance;  // no path to a point is shorter than the straight line
  upper[problem.lengthIndex()] = 1.5 * distance;
  lower[problem.slackIndex()] = -1e3;
  upper[problem.slackIndex()] = 1e3;

  // Starts: the plain arc to the target (the same tensions throughout, found first), and that arc with one
  // tendon pulled harder over the first half, so that a detour on either side is in reach.
  std::vector<std::vector<double>> starts;
  {
    std::vector<double> arc(n, 0.0);
    arc[problem.lengthIndex()] = distance;
    nlopt_opt reach = nlopt_create(NLOPT_LN_BOBYQA, 4);
    struct Arc {
      Problem* p;
      int n;
    } data{&problem, n};
    nlopt_set_min_objective(
        reach,
        [](unsigned, const double* w, double*, void* d) {
          auto* a = static_cast<Arc*>(d);
          std::vector<double> z(static_cast<std::size_t>(a->n), 0.0);
          for (int s = 0; s < a->p->segments(); ++s)
            for (int j = 0; j < 3; ++j) z[static_cast<std::size_t>(3 * s + j)] = w[j];
          z[static_cast<std::size_t>(a->p->lengthIndex())] = w[3];
          double error = 0.0;
          std::vector<double> slack;
          a->p->rollout(z.data(), nullptr, error, slack);
          return error * error;
        },
        &data);
    const double lo[4] = {0.0, 0.0, 0.0, lower[problem.lengthIndex()]};
    const double hi[4] = {max_tension, max_tension, max_tension, upper[problem.lengthIndex()]};
    nlopt_set_lower_bounds(reach, lo);
    nlopt_set_upper_bounds(reach, hi);
    nlopt_set_xtol_rel(reach, 1e-8);
    nlopt_set_maxeval(reach, 2000);
    double w[4] = {0.1 * max_tension, 0.1 * max_tension, 0.1 * max_tension, 1.01 * distance};
    double value = 0.0;
    nlopt_optimize(reach, w, &value);
    nlopt_destroy(reach);
    for (int s = 0; s < problem.segments(); ++s)
      for (int j = 0; j < 3; ++j) arc[static_cast<std::size_t>(3 * s + j)] = w[j];
    arc[static_cast<std::size_t>(problem.lengthIndex())] = w[3];
    starts.push_back(arc);
    for (int tendon = 0; tendon < 3; ++tendon) {
      std::vector<double> detour = arc;
      for (int s = 0; s < (problem.segments() + 1) / 2; ++s)
        detour[static_cast<std::size_t>(3 * s + tendon)] =
            std::min(max_tension, arc[static_cast<std::size_t>(3 * s + tendon)] + 0.5 * max_tension);
      starts.push_back(detour);
    }
  }

  EntryPlan best;
  double best_score = -std::numeric_limits<double>::infinity();
  const auto m = static_cast<unsigned>(obstacles.size() + 1);
  const std::vector<double> tolerances(m, 1e-6);
  for (std::size_t start_index = 0; start_index < starts.size(); ++start_index) {
    std::vector<double> z = starts[start_index];
    // The detours are tried only when the arc's own optimum keeps no margin.
    if (start_index > 0 && best.reachable) break;
    double error = 0.0;
    std::vector<double> slack;
    problem.rollout(z.data(), nullptr, error, slack);
    z[static_cast<std::size_t>(problem.slackIndex())] =
        slack.empty() ? 0.0 : *std::min_element(slack.begin(), slack.end());
    nlopt_opt opt = nlopt_create(NLOPT_LN_COBYLA, static_cast<unsigned>(n));
    nlopt_set_lower_bounds(opt, lower.data());
    nlopt_set_upper_bounds(opt, upper.data());
    nlopt_set_min_objective(opt, objective, &problem);
    nlopt_add_inequality_mconstraint(opt, m, constraints, &problem, tolerances.data());
    nlopt_set_xtol_rel(opt, 1e-7);
    nlopt_set_maxeval(opt, settings.max_evaluations_per_start);
    std::vector<double> step(n, 0.1 * max_tension);
    step[static_cast<std::size_t>(problem.lengthIndex())] = 0.05 * distance;
    step[static_cast<std::size_t>(problem.slackIndex())] = 1.0;
    nlopt_set_initial_step(opt, step.data());
    double value = 0.0;
    nlopt_optimize(opt, z.data(), &value);
    nlopt_destroy(opt);

    EntryPlan plan;
    problem.rollout(z.data(), &plan.path_mm, plan.final_error_mm, plan.slack_mm);
    const double smallest =
        plan.slack_mm.empty() ? 0.0 : *std::min_element(plan.slack_mm.begin(), plan.slack_mm.end());
    plan.reachable = plan.final_error_mm <= settings.reach_tolerance_mm && smallest >= 0.0;
    plan.length_mm = z[static_cast<std::size_t>(problem.lengthIndex())];
    for (int s = 0; s < problem.segments(); ++s)
      plan.tensions_N.emplace_back(z[3 * s], z[3 * s + 1], z[3 * s + 2]);
    const double ds = plan.length_mm / static_cast<double>(plan.path_mm.size() - 1);
    plan.step_time_s = ds / settings.insertion_speed_mm_per_s;
    // Reaching comes first, then the clearance kept, then the error.
    const double score =
        (plan.reachable ? 1e6 : 0.0) +
        (plan.final_error_mm <= settings.reach_tolerance_mm ? smallest : -plan.final_error_mm);
    if (score > best_score) {
      best_score = score;
      best = std::move(plan);
    }
  }
  best.evaluations = problem.evaluations;
  return best;
}

}  // namespace stylet
