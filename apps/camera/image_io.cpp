#include "apps/camera/image_io.hpp"

#include <algorithm>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "apps/io/command_input_error.hpp"

namespace stylet {

std::optional<std::string> imageSizeProblem(const ImageHeaderSize& image, const ImageReadLimits& limits) {
  const std::int64_t width_px = image.width_px, height_px = image.height_px;
  const auto size = [](std::int64_t w, std::int64_t h) {
    return std::to_string(w) + "x" + std::to_string(h);
  };
  if (limits.required_width_height_px) {
    const auto [w, h] = *limits.required_width_height_px;
    if (width_px != w || height_px != h)
      return size(width_px, height_px) + " px; " + limits.required_by + " " + size(w, h);
  }
  // In double: a TIFF may claim 2^32 - 1 by 2^32 - 1 pixels, past what a 64-bit product holds.
  if (static_cast<double>(width_px) * static_cast<double>(height_px) >
      static_cast<double>(limits.max_pixels)) {
    char text[160];
    std::snprintf(text, sizeof text, " px (%.1f Mpx) is over the pixel budget of %.1f Mpx (--max-megapixels)",
                  1e-6 * static_cast<double>(width_px) * static_cast<double>(height_px),
                  1e-6 * static_cast<double>(limits.max_pixels));
    return size(width_px, height_px) + text;
  }
  return std::nullopt;
}

std::int64_t pixelBudgetFromMegapixels(double megapixels) {
  if (!(megapixels > 0.0 && megapixels <= 1000.0))
    throw CommandInputError("--max-megapixels: expected above 0 and at most 1000");
  return static_cast<std::int64_t>(megapixels * 1e6);
}

RgbImage readImageFile(const std::filesystem::path& file, const ImageReadLimits& limits) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw ImageFileError(file.string() + ": not a regular file");
  const ImageHeaderSize header = readImageHeaderSize(file);
  if (auto problem = imageSizeProblem(header, limits)) throw ImageFileError(file.string() + ": " + *problem);
  cv::Mat bgr;
  try {
    bgr = cv::imread(file.string(), cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    throw ImageFileError(file.string() + ": cannot be decoded: " + e.what());
  }
  if (bgr.empty())
    throw ImageFileError(file.string() + ": not an image OpenCV can read (PNG, JPEG, BMP, TIFF)");
  // The budget held only if the decoder allocated what the header said (EXIF rotation keeps the count).
  if (static_cast<std::int64_t>(bgr.cols) * bgr.rows != header.pixels())
    throw ImageFileError(file.string() + ": its header says " + std::to_string(header.width_px) + "x" +
                         std::to_string(header.height_px) + " px, the decoder read " +
                         std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows));
  RgbImage image;
  image.resize(bgr.cols, bgr.rows);
  cv::Mat rgb(bgr.rows, bgr.cols, CV_8UC3, image.pixels.data());
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return image;
}

void writePngFile(const std::filesystem::path& file, const RgbImage& image) {
  const cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.pixels.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  bool ok = false;
  try {
    ok = cv::imwrite(file.string(), bgr);
  } catch (const cv::Exception& e) {
    throw ImageFileError(file.string() + ": cannot be written: " + e.what());
  }
  if (!ok) throw ImageFileError(file.string() + ": cannot be written");
}

std::vector<std::filesystem::path> imageFilesIn(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (!entry.is_regular_file()) continue;
    std::string extension = entry.path().extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    for (const char* known : {".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff"})
      if (extension == known) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace stylet
