#include "apps/calibrate/calibration_summary.hpp"

#include <nlohmann/json.hpp>

#include "apps/stylet_version.hpp"
#include "common/checked_output.hpp"

namespace stylet {
namespace {

nlohmann::json orNull(const std::optional<double>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json();
}

}  // namespace

void writeCalibrationSummary(const std::filesystem::path& dir, const CalibrationSummary& summary) {
  nlohmann::json out = {{"mode", "calibration"},
                        {"scenario", summary.scenario},
                        {"source_file", summary.source_file},
                        {"calibrated_from", summary.source},
                        {"state", "finished"},
                        {"stop_reason", ""},
                        {"stylet_version", kStyletVersion},
                        {"stylet_git_commit", kStyletGitCommit}};
  for (const CalibratedTendonSummary& t : summary.tendons) {
    const TipPathMetrics& path = t.top_level_path;
    out["tendon_" + std::to_string(t.tendon)] = {
        {"curvature_per_tension_per_mm_N", t.curvature_per_tension_per_mm_N},
        {"r_squared", t.r_squared},
        {"linear_up_to_N", t.linear_up_to_N},
        {"nonlinear_found", t.nonlinear_found},
        {"top_level",
         {{"tension_N", t.top_level_N},
          {"circle_curvature_per_mm", orNull(path.circle_curvature_per_mm)},
          {"circle_rms_mm", orNull(path.circle_rms_mm)},
          {"first_half_curvature_per_mm", orNull(path.first_half_curvature_per_mm)},
          {"second_half_curvature_per_mm", orNull(path.second_half_curvature_per_mm)},
          {"curvature_ratio_halves", orNull(path.curvature_ratio_halves)}}}};
  }
  writeFileAtomically(dir / "summary.json",
                      out.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

}  // namespace stylet
