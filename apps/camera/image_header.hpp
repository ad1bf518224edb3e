#pragma once
/// @file
/// An image file's size in pixels from its header alone, so that a file is refused before a decoder allocates
/// for it (a few hundred kB of PNG can describe gigabytes of pixels).

#include <cstdint>
#include <filesystem>

namespace stylet {

struct ImageHeaderSize {
  std::int64_t width_px = 0;
  std::int64_t height_px = 0;
  std::int64_t pixels() const { return width_px * height_px; }
};

/// The width and height a PNG, JPEG, BMP or TIFF file declares (the first image of a TIFF). Throws
/// ImageFileError naming the file for any other content or a header cut short.
ImageHeaderSize readImageHeaderSize(const std::filesystem::path& file);

}  // namespace stylet
