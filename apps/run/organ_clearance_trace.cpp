#include "apps/run/organ_clearance_trace.hpp"

#include <cstdio>
#include <limits>

namespace stylet {

namespace {
// A clearance this far below its margin is a crossing; closer is the margin kept to rounding.
constexpr double kMarginToleranceMm = 1e-9;
}  // namespace

OrganClearanceTrace::OrganClearanceTrace(StepObserver& inner, PlantDriver& plant,
                                         std::shared_ptr<const AnatomyScene> scene,
                                         const std::filesystem::path& dir)
    : inner_(inner), plant_(plant), scene_(std::move(scene)) {
  if (!scene_ || scene_->empty()) return;
  file_ = std::make_unique<CheckedFile>(dir / "clearance.csv");
  *file_ << "time_s";
  for (const OrganAtRisk& organ : scene_->organs()) {
    *file_ << ',' << organ.name << "_clearance_mm";
    clearances_.push_back({organ.name, organ.margin_mm, std::numeric_limits<double>::infinity(), 0.0, {}});
  }
  *file_ << '\n';
}

void OrganClearanceTrace::onStep(const StepRecord& record) {
  inner_.onStep(record);
  if (!file_) return;
  const std::vector<Eigen::Vector3d>* path = nullptr;
  if (plant_.readShape(shape_) && !shape_.centerline_mm.empty()) {
    path = &shape_.centerline_mm;
  } else {
    tip_path_mm_.push_back(record.truth.tip_position_mm);
    path = &tip_path_mm_;
  }
  const double t = record.truth.time_s;
  char cell[40];
  std::snprintf(cell, sizeof(cell), "%.6f", t);
  *file_ << cell;
  for (std::size_t i = 0; i < clearances_.size(); ++i) {
    const double clearance = scene_->needleClearance(i, *path);
    OrganClearance& c = clearances_[i];
    if (clearance < c.min_clearance_mm) c.min_clearance_mm = clearance, c.min_clearance_time_s = t;
    if (clearance < c.margin_mm - kMarginToleranceMm && !c.first_violation_time_s)
      c.first_violation_time_s = t;
    std::snprintf(cell, sizeof(cell), ",%.6f", clearance);
    *file_ << cell;
  }
  *file_ << '\n';
  file_->flush();
}

void OrganClearanceTrace::close() {
  if (file_) file_->close();
}

std::optional<std::string> clearanceViolation(const std::vector<OrganClearance>& clearances) {
  const OrganClearance* first = nullptr;
  for (const OrganClearance& c : clearances)
    if (c.first_violation_time_s && (!first || *c.first_violation_time_s < *first->first_violation_time_s))
      first = &c;
  if (!first) return std::nullopt;
  char text[320];
  std::snprintf(text, sizeof(text),
                "the needle crossed %s's margin of %.3f mm at %.3f s (closest: %.3f mm at %.3f s)",
                first->name.c_str(), first->margin_mm, *first->first_violation_time_s,
                first->min_clearance_mm, first->min_clearance_time_s);
  return std::string(text);
}

}  // namespace stylet
