#include "apps/plan/plan_command.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "apps/command/scenario_batch.hpp"
#include "apps/exit_codes.hpp"
#include "apps/scenario/anatomy_loading.hpp"
#include "apps/scenario/scenario.hpp"
#include "common/checked_output.hpp"
#include "controller/entry_planner.hpp"
#include "plugins/plugin_config.hpp"
#include "stylet/sdk/config.hpp"

namespace stylet {
namespace {

struct HolePlan {
  TemplateHole hole;
  EntryPlan plan;
  std::vector<double> clearance_mm;  ///< predicted, per organ: from the needle's surface
};

// The organs as the planner's constraints: the needle's centerline keeps margin + radius + buffer.
std::vector<ClearanceConstraint> constraintsOf(const AnatomyScene& scene, double buffer_mm) {
  std::vector<ClearanceConstraint> constraints;
  for (const OrganAtRisk& organ : scene.organs()) {
    const std::shared_ptr<const OrganGeometry> geometry = organ.geometry;
    ClearanceConstraint c;
    c.name = organ.name;
    c.required_mm = organ.margin_mm + scene.needleRadiusMm() + buffer_mm;
    c.signed_distance = [geometry](const Eigen::Vector3d& p, Eigen::Vector3d& gradient) {
      const SignedDistance d = geometry->toPoint(p);
      gradient = d.gradient;
      return d.distance_mm;
    };
    const BoundingBall ball = geometry->boundingBall();
    c.bound_center_mm = ball.center_mm;
    c.bound_radius_mm = ball.radius_mm;
    constraints.push_back(std::move(c));
  }
  return constraints;
}

std::string fixed(double value, int digits) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.*f", digits, value);
  return text;
}

void writeReference(const std::filesystem::path& file, const EntryPlan& plan) {
  std::string text = "time_s,x_mm,y_mm,z_mm\n";
  for (std::size_t i = 0; i < plan.path_mm.size(); ++i) {
    const Eigen::Vector3d& p = plan.path_mm[i];
    text += fixed(static_cast<double>(i) * plan.step_time_s, 6) + "," + fixed(p.x(), 6) + "," +
            fixed(p.y(), 6) + "," + fixed(p.z(), 6) + "\n";
  }
  writeFileAtomically(file, text);
}

// The scenario as resolved, from the chosen hole along the planned reference, long enough to get there.
void writePlannedScenario(const std::filesystem::path& file, const Scenario& s, const HolePlan& chosen,
                          const std::string& reference_file) {
  YAML::Node planned = YAML::Clone(s.resolved);
  planned["name"] = s.name + "_planned";
  planned["anatomy"]["template"]["hole"] = chosen.hole.label;
  YAML::Node reference(YAML::NodeType::Map);
  reference["type"] = "csv";
  reference["file"] = reference_file;
  planned["reference"] = reference;
  const double duration_s =
      static_cast<double>(chosen.plan.path_mm.size() - 1) * chosen.plan.step_time_s + 2.0;
  planned["steps"] = static_cast<long long>(std::ceil(duration_s / s.sample_time_s));
  writeFileAtomically(file, "# stylet plan " + s.source_file + ": hole " + chosen.hole.label +
                                " along the planned path (reference.csv)\n" + emitYaml(planned));
}

}  // namespace

std::string planOptionsProblem(const PlanOptions& o, double max_speed_mm_per_s) {
  if (o.segments < 1 || o.segments > kMaxPlanSegments)
    return "--segments " + std::to_string(o.segments) + ": expected a whole number from 1 to " +
           std::to_string(kMaxPlanSegments);
  // A NaN compares false with everything: each test is written so that NaN fails it.
  if (!(std::isfinite(o.speed_mm_per_s) && o.speed_mm_per_s >= kMinPlanSpeedMmPerS &&
        o.speed_mm_per_s <= max_speed_mm_per_s))
    return "--speed " + fixed(o.speed_mm_per_s, 3) + ": expected mm/s from " + fixed(kMinPlanSpeedMmPerS, 1) +
           " to the scenario's safety.max_insertion_speed_mm_per_s (" + fixed(max_speed_mm_per_s, 3) + ")";
  if (!(o.buffer_mm >= 0.0 && o.buffer_mm <= kMaxPlanBufferMm))
    return "--buffer " + fixed(o.buffer_mm, 3) + ": expected mm from 0 to " + fixed(kMaxPlanBufferMm, 0);
  return {};
}

int runPlanCommand(const PlanOptions& o) {
  std::vector<Scenario> scenarios;
  if (!prepareScenarioBatch({{o.scenario}, o.overrides, "plan", {"closed_loop"}}, scenarios))
    return kExitBadInput;
  const Scenario& s = scenarios.front();
  if (const std::string problem = planOptionsProblem(o, s.safety.max_insertion_speed_mm_per_s);
      !problem.empty()) {
    std::cerr << "error: " << problem << "\n";
    return kExitBadInput;
  }
  if (s.anatomy.target_mm.size() != 3) {
    std::cerr << "error: " << s.source_file << ": anatomy.target_mm: stylet plan needs the target\n";
    return kExitBadInput;
  }
  TensionMapping mapping;
  std::vector<HolePlan> plans;
  try {
    mapping = TensionMapping(
        readTensionMapping(sdk::Config(s.controller_config.view()), "mapping.", "controller.mapping"));
    const Eigen::Vector3d target(s.anatomy.target_mm[0], s.anatomy.target_mm[1], s.anatomy.target_mm[2]);
    EntryPlanSettings settings;
    settings.segments = o.segments;
    settings.insertion_speed_mm_per_s = o.speed_mm_per_s;
    const MeshOrganFactory meshes = scenarioMeshFactory();
    for (int row = 0; row < s.anatomy.grid.rows; ++row) {
      for (int column = 0; column < s.anatomy.grid.columns; ++column) {
        HolePlan h;
        h.hole = s.anatomy.grid.hole(row, column);
        const AnatomyScene scene =
            sceneSeenFromHole(s.organs_at_risk, s.anatomy.grid, h.hole, s.anatomy.needle_radius_mm, meshes);
        const Eigen::Vector3d seen = seenFromHole(target, s.anatomy.grid, h.hole);
        if (!(seen.z() > 0.0)) {
          h.plan.final_error_mm = std::numeric_limits<double>::infinity();
          plans.push_back(std::move(h));
          continue;
        }
        h.plan = planEntry(makeTipState(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()), seen,
                           constraintsOf(scene, o.buffer_mm), mapping, settings);
        for (std::size_t k = 0; k < scene.organs().size(); ++k)
          h.clearance_mm.push_back(h.plan.slack_mm[k] + scene.organs()[k].margin_mm + o.buffer_mm);
        plans.push_back(std::move(h));
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "error: " << s.source_file << ": " << e.what() << "\n";
    return kExitBadInput;
  }

  // The table: one row per hole.
  std::printf("%-5s %-10s %12s", "hole", "reachable", "final_err_mm");
  for (const OrganAtRisk& organ : s.organs_at_risk) std::printf(" %14s", (organ.name + "_mm").c_str());
  std::printf("\n");
  const HolePlan* best = nullptr;
  double best_slack = -std::numeric_limits<double>::infinity();
  for (const HolePlan& h : plans) {
    std::printf("%-5s %-10s %12s", h.hole.label.c_str(), h.plan.reachable ? "yes" : "no",
                std::isfinite(h.plan.final_error_mm) ? fixed(h.plan.final_error_mm, 3).c_str() : "behind");
    for (double c : h.clearance_mm) std::printf(" %14s", fixed(c, 3).c_str());
    std::printf("\n");
    if (!h.plan.reachable) continue;
    double slack = std::numeric_limits<double>::infinity();
    for (double k : h.plan.slack_mm) slack = std::min(slack, k);
    if (slack > best_slack) best_slack = slack, best = &h;
  }

  nlohmann::json report = {{"scenario", s.name},
                           {"source_file", s.source_file},
                           {"buffer_mm", o.buffer_mm},
                           {"segments", o.segments},
                           {"speed_mm_per_s", o.speed_mm_per_s}};
  for (const HolePlan& h : plans) {
    nlohmann::json organs = nlohmann::json::object();
    for (std::size_t k = 0; k < h.clearance_mm.size(); ++k)
      organs[s.organs_at_risk[k].name] = {{"predicted_clearance_mm", h.clearance_mm[k]},
                                          {"margin_mm", s.organs_at_risk[k].margin_mm}};
    nlohmann::json tensions = nlohmann::json::array();
    for (const Eigen::Vector3d& t : h.plan.tensions_N) tensions.push_back({t.x(), t.y(), t.z()});
    report["holes"].push_back(
        {{"hole", h.hole.label},
         {"reachable", h.plan.reachable},
         {"predicted_final_error_mm",
          std::isfinite(h.plan.final_error_mm) ? nlohmann::json(h.plan.final_error_mm) : nullptr},
         {"insertion_length_mm", h.plan.length_mm},
         {"segment_tensions_N", tensions},
         {"organs", organs}});
  }
  report["chosen_hole"] = best ? nlohmann::json(best->hole.label) : nlohmann::json();
  const std::filesystem::path out =
      o.out_dir.empty() ? std::filesystem::path("results/plan") / s.name : std::filesystem::path(o.out_dir);
  try {
    std::filesystem::create_directories(out);
    writeFileAtomically(out / "plan.json",
                        report.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
    if (best) {
      writeReference(out / "reference.csv", best->plan);
      writePlannedScenario(out / "planned.yaml", s, *best,
                           std::filesystem::absolute(out / "reference.csv").string());
    }
  } catch (const std::exception& e) {
    std::cerr << "error: " << out.string() << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  if (!best) {
    std::cout << "no hole reaches the target while keeping every margin (plan.json in " << out.string()
              << ")\n";
    return 1;
  }
  std::cout << "chosen: " << best->hole.label
            << " (clearance kept beyond every margin and buffer: " << fixed(best_slack, 3)
            << " mm); run it: stylet run " << (out / "planned.yaml").string() << "\n";
  return kExitOk;
}

}  // namespace stylet
