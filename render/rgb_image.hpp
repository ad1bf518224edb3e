#pragma once
/// @file
/// An 8-bit RGB image, rows top to bottom, three bytes a pixel. The caller owns it; renderers and the tracker
/// resize it only when its size changes, so a loop allocates nothing after its first frame.

#include <algorithm>
#include <cstdint>
#include <vector>

namespace stylet {

/// A rectangle of pixels: columns x .. x + width - 1, rows y .. y + height - 1.
struct ImageRegion {
  int x = 0, y = 0, width = 0, height = 0;

  /// The part of it inside an image of this size (empty when none).
  ImageRegion clampedTo(int image_width, int image_height) const {
    const int x0 = std::clamp(x, 0, image_width), y0 = std::clamp(y, 0, image_height);
    const int x1 = std::clamp(x + width, 0, image_width), y1 = std::clamp(y + height, 0, image_height);
    return {x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)};
  }
  bool empty() const { return width <= 0 || height <= 0; }
};

struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  ///< width * height * 3 bytes

  void resize(int new_width, int new_height) {
    width = new_width;
    height = new_height;
    pixels.resize(static_cast<std::size_t>(width) * height * 3);
  }
  std::uint8_t* row(int y) { return pixels.data() + static_cast<std::size_t>(y) * width * 3; }
  const std::uint8_t* row(int y) const { return pixels.data() + static_cast<std::size_t>(y) * width * 3; }
};

}  // namespace stylet
