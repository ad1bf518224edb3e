#pragma once
/// @file
/// An 8-bit RGB image, rows top to bottom, three bytes a pixel. The caller owns it; renderers and the tracker
/// resize it only when its size changes, so a loop allocates nothing after its first frame.

#include <cstdint>
#include <vector>

namespace stylet {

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
