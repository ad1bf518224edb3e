#include "tracking/camera_calibration_procedure.hpp"

#include <stdexcept>

#include "render/frame_effects.hpp"
#include "render/osmesa_renderer.hpp"
#include "tracking/calibration_views.hpp"

namespace stylet {

CameraCalibrationResult calibrateFromImages(const std::string& name, const std::vector<RgbImage>& views,
                                            const RgbImage& reference_view, const BoardPlacement& reference,
                                            const CheckerboardSpec& board) {
  if (views.empty()) throw std::invalid_argument("no calibration views");
  std::vector<std::vector<Eigen::Vector2d>> found;
  for (const RgbImage& view : views) {
    if (view.width != views.front().width || view.height != views.front().height)
      throw std::invalid_argument("calibration views differ in size");
    if (auto corners = findCheckerboard(view, board)) found.push_back(std::move(*corners));
  }
  if (found.size() < 3)
    throw std::invalid_argument("the " + std::to_string(board.inner_columns) + "x" +
                                std::to_string(board.inner_rows) + " board was found in " +
                                std::to_string(found.size()) + " of " + std::to_string(views.size()) +
                                " views; at least 3 are needed");
  CameraCalibrationResult result;
  result.views_offered = static_cast<int>(views.size());
  result.intrinsic = calibrateIntrinsics(found, board, views.front().width, views.front().height);
  const auto corners = findCheckerboard(reference_view, board);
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
  PixelNoise noise(settings.pixel_noise_std, settings.seed);
  std::vector<RgbImage> views;
  for (const BoardPlacement& placement :
       calibrationPlacements(truth, settings.board, settings.views, settings.seed)) {
    views.emplace_back();
    renderer.render(checkerboardScene(settings.board, placement), views.back());
    noise.apply(views.back());
  }
  const BoardPlacement reference = referencePlacement(truth, settings.board);
  RgbImage reference_view;
  renderer.render(checkerboardScene(settings.board, reference), reference_view);
  noise.apply(reference_view);
  return calibrateFromImages(truth.name, views, reference_view, reference, settings.board);
}

}  // namespace stylet
