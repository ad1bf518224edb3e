#pragma once
/// @file
/// Image files to and from RgbImage (through OpenCV's codecs: PNG, JPEG, ...).

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/rgb_image.hpp"

namespace stylet {

class ImageFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Throws ImageFileError naming the file when it cannot be read as an image.
RgbImage readImageFile(const std::filesystem::path& file);
/// Writes a PNG; throws ImageFileError naming the file on failure.
void writePngFile(const std::filesystem::path& file, const RgbImage& image);
/// The image files of a folder (png, jpg, jpeg, bmp, tif, tiff; any case), sorted by name.
std::vector<std::filesystem::path> imageFilesIn(const std::filesystem::path& folder);

}  // namespace stylet
