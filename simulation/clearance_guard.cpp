#include "simulation/clearance_guard.hpp"

#include <algorithm>
#include <cstdio>

namespace stylet {

std::optional<std::string> ClearanceGuard::refusal(const Measurement& measured, const Command& command,
                                                   double period_s) const {
  if (!scene_) return std::nullopt;
  const double advance_mm = std::max(0.0, command.insertionSpeed()) * period_s;
  if (!(advance_mm > 0.0)) return std::nullopt;
  const Eigen::Vector3d& tip = measured.tip_position_mm;
  const Eigen::Vector3d next = tip + advance_mm * measured.tip_direction.normalized();
  for (std::size_t i = 0; i < scene_->organs().size(); ++i) {
    const OrganAtRisk& organ = scene_->organs()[i];
    const double now_mm = scene_->tipClearance(i, tip), next_mm = scene_->tipClearance(i, next);
    if (next_mm >= organ.margin_mm) continue;
    char text[320];
    std::snprintf(
        text, sizeof(text),
        "stopped before crossing %s's margin of %.3f mm: the needle clears it by %.3f mm and the next "
        "%.3f mm of insertion would bring that to %.3f mm",
        organ.name.c_str(), organ.margin_mm, now_mm, advance_mm, next_mm);
    return std::string(text);
  }
  return std::nullopt;
}

}  // namespace stylet
