#pragma once
/// @file
/// The colour of the i-th organ at risk in every drawing of a run (clearance.png, path_3d.png, the video),
/// so that one organ reads the same in all of them.

#include <array>
#include <cstddef>
#include <cstdint>

namespace stylet {

using Rgb8 = std::array<std::uint8_t, 3>;

inline Rgb8 organColour(std::size_t index) {
  static constexpr Rgb8 kPalette[] = {{214, 39, 40},  {148, 103, 189}, {44, 160, 44}, {255, 127, 14},
                                      {23, 190, 207}, {227, 119, 194}, {140, 86, 75}, {188, 189, 34}};
  return kPalette[index % (sizeof kPalette / sizeof kPalette[0])];
}

}  // namespace stylet
