#pragma once
/// @file
/// Finds the needle's tip in one camera frame, knowing images only: a colour score per pixel (the paper's RGB
/// decomposition: a weighted sum of the channels), a threshold, a morphological opening, the connected
/// components, the needle as the chain of large components leading away from where it enters, its tip as
/// the far end, refined to sub-pixel precision from the anti-aliased area of its last few pixels. It says
/// "lost" rather than guess. Pixels: OpenCV's convention (integer coordinates at pixel centres).

#include <Eigen/Core>
#include <array>
#include <memory>
#include <optional>
#include <string>

#include "render/rgb_image.hpp"

namespace stylet {

struct TrackerSettings {
  /// score = offset + weights . (r, g, b), clamped to 0..255; needle pixels score above the threshold. The
  /// default scores darkness: a dark needle in a light phantom.
  std::array<double, 3> channel_weights{-1.0 / 3.0, -1.0 / 3.0, -1.0 / 3.0};
  double channel_offset = 255.0;
  double threshold = 110.0;
  /// Morphological opening of the mask; 0: none (a needle two pixels thick would not survive radius 1).
  int opening_radius_px = 0;
  int min_area_px = 25;           ///< smaller components are noise
  double max_gap_px = 60.0;       ///< pieces of one needle hidden in between may be this far apart
  double border_margin_px = 3.0;  ///< a tip this close to the border may be outside the image
  double axis_length_px = 24.0;   ///< distal length used for the axis and the sub-pixel end
};

enum class TrackStatus { found, no_needle, several_candidates, tip_outside_image, tip_outside_window };
const char* trackStatusName(TrackStatus status);

struct TipObservation {
  TrackStatus status = TrackStatus::no_needle;
  Eigen::Vector2d tip_px = Eigen::Vector2d::Zero();
  Eigen::Vector2d axis = Eigen::Vector2d::UnitX();  ///< unit, along the needle toward its tip
  double width_px = 0.0;                            ///< the needle's apparent width near its tip
  int area_px = 0;                                  ///< of the tip's component
  bool found() const { return status == TrackStatus::found; }
};

/// Why settings cannot be used, if they cannot.
std::optional<std::string> trackerSettingsProblem(const TrackerSettings& settings);

/// Tracks frames of one size; its buffers are allocated at the first frame and reused.
class TipTracker final {
 public:
  explicit TipTracker(const TrackerSettings& settings = {});
  ~TipTracker();
  TipTracker(TipTracker&&) noexcept;
  TipTracker& operator=(TipTracker&&) noexcept;
  /// `behind_px`: a point behind the needle's base (far back along the insertion, usually outside the image);
  /// the tip is the needle's end farthest from it. With a window only its pixels are looked at, as if the
  /// frame were cut to it: a tip too close to an edge of the window inside the frame to be refined is
  /// tip_outside_window (look again in the whole frame).
  TipObservation track(const RgbImage& frame, const Eigen::Vector2d& behind_px,
                       const ImageRegion* window = nullptr);
  const TrackerSettings& settings() const { return settings_; }

 private:
  struct Buffers;
  TrackerSettings settings_;
  std::unique_ptr<Buffers> buffers_;
};

}  // namespace stylet
