#pragma once
/// @file
/// Image files to and from RgbImage (through OpenCV's codecs: PNG, JPEG, ...).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "apps/camera/image_header.hpp"
#include "render/rgb_image.hpp"

namespace stylet {

class ImageFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The most pixels an image file may have unless a command's --max-megapixels says otherwise: 25 Mpx, a
/// 20-megapixel camera with room to spare. Decoding holds about 7 bytes a pixel (docs/camera.md).
inline constexpr std::int64_t kDefaultMaxImagePixels = 25'000'000;

struct ImageReadLimits {
  std::int64_t max_pixels = kDefaultMaxImagePixels;
  /// When set, the file must be this size (a camera's frames): any other is refused before decoding.
  std::optional<std::pair<std::int64_t, std::int64_t>> required_width_height_px;
  std::string required_by = "the camera file says";  ///< who requires that size, for the message
};

/// The pixel budget of a --max-megapixels value; throws CommandInputError unless 0 < value <= 1000.
std::int64_t pixelBudgetFromMegapixels(double megapixels);

/// Reads the file's header first and refuses (ImageFileError naming the file and the sizes) an image over
/// the limits before a decoder allocates for it; throws ImageFileError when it cannot be read as an image.
RgbImage readImageFile(const std::filesystem::path& file, const ImageReadLimits& limits = {});
/// What is wrong with an image of this size under the limits ("WxH px; the camera file says ..."), or
/// nothing.
std::optional<std::string> imageSizeProblem(const ImageHeaderSize& size, const ImageReadLimits& limits);
/// Writes a PNG; throws ImageFileError naming the file on failure.
void writePngFile(const std::filesystem::path& file, const RgbImage& image);
/// The image files of a folder (png, jpg, jpeg, bmp, tif, tiff; any case), sorted by name.
std::vector<std::filesystem::path> imageFilesIn(const std::filesystem::path& folder);

}  // namespace stylet
