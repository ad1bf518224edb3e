#pragma once
/// @file
/// What a real camera adds to a clean render: Gaussian pixel noise (seeded, so equal seeds give equal
/// frames) and motion blur as the average of sub-frames over the exposure.

#include <cstdint>
#include <vector>

#include "render/rgb_image.hpp"

namespace stylet {

/// Adds zero-mean Gaussian noise of a standard deviation in 8-bit levels to every channel. The normal
/// deviates come from a table drawn once from the seed and indexed by a fast generator seeded the same way,
/// so noise costs a few nanoseconds a pixel.
class PixelNoise final {
 public:
  PixelNoise(double std_levels, std::uint64_t seed);
  /// Back to the first frame of the seed.
  void reset();
  /// Every channel of the image, or of the region's pixels only (the next frame's noise then continues from
  /// fewer draws: equal seeds and equal regions give equal frames).
  void apply(RgbImage& image, const ImageRegion* region = nullptr);

 private:
  double std_levels_;
  std::uint64_t seed_, state_;
  std::vector<std::int16_t> table_;  ///< deviates in 1/16 level
};

/// Averages sub-frames of equal size.
class FrameAverager final {
 public:
  void begin(int width, int height);
  void add(const RgbImage& frame);
  /// The mean of the added frames, rounded; needs at least one frame.
  void finish(RgbImage& out) const;

 private:
  int width_ = 0, height_ = 0, count_ = 0;
  std::vector<std::uint32_t> sum_;
};

}  // namespace stylet
