#include "render/frame_effects.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace stylet {
namespace {

constexpr std::size_t kTableSize = 1 << 16;

std::uint64_t splitMix(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

PixelNoise::PixelNoise(double std_levels, std::uint64_t seed)
    : std_levels_(std_levels), seed_(seed), state_(seed), table_(kTableSize) {
  if (!(std::isfinite(std_levels) && std_levels >= 0.0 && std_levels <= 100.0))
    throw std::invalid_argument("pixel noise: standard deviation must be 0..100 levels");
  std::mt19937_64 generator(seed);
  std::normal_distribution<double> normal(0.0, std_levels * 16.0);
  for (auto& value : table_)
    value = static_cast<std::int16_t>(std::clamp(std::lround(normal(generator)), -32000L, 32000L));
}

void PixelNoise::reset() { state_ = seed_; }

void PixelNoise::apply(RgbImage& image, const ImageRegion* requested) {
  if (std_levels_ == 0.0) return;
  const ImageRegion region = requested ? requested->clampedTo(image.width, image.height)
                                       : ImageRegion{0, 0, image.width, image.height};
  // Four table indices from each 64-bit draw.
  std::uint64_t bits = 0;
  int left = 0;
  for (int y = region.y; y < region.y + region.height; ++y) {
    std::uint8_t* row = image.row(y) + 3 * region.x;
    for (std::uint8_t* channel = row; channel < row + 3 * region.width; ++channel) {
      if (left == 0) {
        bits = splitMix(state_);
        left = 4;
      }
      const int deviate = table_[bits & (kTableSize - 1)];
      bits >>= 16;
      --left;
      const int value = *channel * 16 + deviate;
      *channel = static_cast<std::uint8_t>(std::clamp((value + 8) >> 4, 0, 255));
    }
  }
}

void FrameAverager::begin(int width, int height) {
  width_ = width;
  height_ = height;
  count_ = 0;
  sum_.assign(static_cast<std::size_t>(width) * height * 3, 0u);
}

void FrameAverager::add(const RgbImage& frame) {
  if (frame.width != width_ || frame.height != height_)
    throw std::invalid_argument("frame averager: sub-frames differ in size");
  for (std::size_t i = 0; i < sum_.size(); ++i) sum_[i] += frame.pixels[i];
  ++count_;
}

void FrameAverager::finish(RgbImage& out) const {
  if (count_ == 0) throw std::logic_error("frame averager: no sub-frames");
  if (out.width != width_ || out.height != height_) out.resize(width_, height_);
  const std::uint32_t half = static_cast<std::uint32_t>(count_) / 2;
  for (std::size_t i = 0; i < sum_.size(); ++i)
    out.pixels[i] = static_cast<std::uint8_t>((sum_[i] + half) / static_cast<std::uint32_t>(count_));
}

}  // namespace stylet
