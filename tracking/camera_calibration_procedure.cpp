#include "tracking/camera_calibration_procedure.hpp"

#include <stdexcept>

#include "render/frame_effects.hpp"
#include "render/osmesa_renderer.hpp"
#include "tracking/calibration_views.hpp"

namespace stylet {

CameraCalibrationResult calibrateFromImages(const std::string& name, int view_count,
                                            const CalibrationViewSource& view,
                                            const std::function<RgbImage()>& reference_view,
                                            const BoardPlacement& reference, const CheckerboardSpec& board) {
  if (view_count < 1) throw std::invalid_argument("no calibration views");
  std::vector<std::vector<Eigen::Vector2d>> found;
  int width = 0, height = 0;
  for (int i = 0; i < view_count; ++i) {
    const RgbImage image = view(i);
    if (i == 0) {
      width = image.width;
      height = image.height;
    } else if (image.width != width || image.height != height) {
      throw std::invalid_argument("calibration views differ in size: view " + std::to_string(i + 1) + " is " +
                                  std::to_string(image.width) + "x" + std::to_string(image.height) +
                                  " px, the first " + std::to_string(width) + "x" + std::to_string(height));
    }
    if (auto corners = findCheckerboard(image, board)) found.push_back(std::move(*corners));
  }
  if (found.size() < 3)
    throw std::invalid_argument("the " + std::to_string(board.inner_columns) + "x" +
                                std::to_string(board.inner_rows) + " board was found in " +
                                std::to_string(found.size()) + " of " + std::to_string(view_count) +
                                " views; at least 3 are needed");
  CameraCalibrationResult result;
  result.views_offered = view_count;
  result.intrinsic = calibrateIntrinsics(found, board, width, height);
  const auto corners = findCheckerboard(reference_view(), board);
  if (!corners) throw std::invalid_argument("the reference board was not found in its view");
  result.camera.name = name;
  result.camera.intrinsics = result.intrinsic.intrinsics;
  result.camera.pose = estimatePoseFromBoard(*corners, board, reference, result.camera.intrinsics,
                                             &result.pose_rms_reprojection_px);
  return result;
}

CameraCalibrationResult calibrateFromRenders(const Camera& truth,
                                             const RenderedCalibrationSettings& settings) {
  OsMesaRenderer renderer(truth);
  PixelNoise noise(settings.pixel_noise_std, settings.seed);  // drawn view by view, then the reference
  const std::vector<BoardPlacement> placements =
      calibrationPlacements(truth, settings.board, settings.views, settings.seed);
  const auto render = [&](const BoardPlacement& placement) {
    RgbImage image;
    renderer.render(checkerboardScene(settings.board, placement), image);
    noise.apply(image);
    return image;
  };
  const BoardPlacement reference = referencePlacement(truth, settings.board);
  return calibrateFromImages(
      truth.name, static_cast<int>(placements.size()),
      [&](int i) { return render(placements[static_cast<std::size_t>(i)]); },
      [&] { return render(reference); }, reference, settings.board);
}

}  // namespace stylet
