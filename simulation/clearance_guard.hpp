#pragma once
/// @file
/// The host's last line before an organ: a command that would carry the tip across an organ's margin within
/// the coming period is refused, so the run stops safely (tensions released, insertion stopped) before the
/// crossing instead of recording it. The tip is predicted along its measured direction by the commanded
/// insertion over the period; a retraction (or a stop) is always allowed, it leaves by the needle's channel.

#include <memory>
#include <optional>
#include <string>

#include "anatomy/anatomy_scene.hpp"
#include "simulation/run_types.hpp"

namespace stylet {

class ClearanceGuard final {
 public:
  explicit ClearanceGuard(std::shared_ptr<const AnatomyScene> scene) : scene_(std::move(scene)) {}
  /// Why `command`, sent now for period_s after `measured`, must not go out; nothing when it may.
  std::optional<std::string> refusal(const Measurement& measured, const Command& command,
                                     double period_s) const;

 private:
  std::shared_ptr<const AnatomyScene> scene_;
};

}  // namespace stylet
