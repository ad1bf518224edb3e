#pragma once
/// @file
/// The needle's clearance from every organ at risk, measured on the plant's whole shape at every step
/// (clearance.csv as the run goes) and summed up for summary.json: the smallest clearance per organ, when,
/// and the first time a margin was crossed. A plant without a shape is measured by its tip's path, which a
/// needle following its own channel leaves behind it.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "anatomy/anatomy_scene.hpp"
#include "common/checked_output.hpp"
#include "simulation/closed_loop_run.hpp"

namespace stylet {

struct OrganClearance {
  std::string name;
  double margin_mm = 0.0;
  double min_clearance_mm = 0.0;  ///< +inf before any step
  double min_clearance_time_s = 0.0;
  std::optional<double> first_violation_time_s;  ///< clearance below the margin first seen then
};

class OrganClearanceTrace final : public StepObserver {
 public:
  /// No file and no figures when `scene` is null or has no organs.
  OrganClearanceTrace(StepObserver& inner, PlantDriver& plant, std::shared_ptr<const AnatomyScene> scene,
                      const std::filesystem::path& dir);
  void onStep(const StepRecord& record) override;
  const std::vector<OrganClearance>& clearances() const { return clearances_; }
  void close();

 private:
  StepObserver& inner_;
  PlantDriver& plant_;
  std::shared_ptr<const AnatomyScene> scene_;
  std::unique_ptr<CheckedFile> file_;
  std::vector<OrganClearance> clearances_;
  PlantShape shape_;
  std::vector<Eigen::Vector3d> tip_path_mm_;  ///< for a plant without a centerline
};

/// "the needle crossed bladder's margin of 3.000 mm at 4.350 s (closest: 1.200 mm at 5.100 s)" for the organ
/// whose margin was crossed first, or nothing.
std::optional<std::string> clearanceViolation(const std::vector<OrganClearance>& clearances);

}  // namespace stylet
