#include "tracking/camera_calibration.hpp"

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace stylet {
namespace {

cv::Matx33d cameraMatrix(const CameraIntrinsics& k) {
  return {k.fx_px, 0, k.cx_px, 0, k.fy_px, k.cy_px, 0, 0, 1};
}

std::vector<cv::Point3f> boardPoints(const CheckerboardSpec& board) {
  std::vector<cv::Point3f> points;
  for (const auto& p : board.cornerPositions()) points.emplace_back(float(p.x()), float(p.y()), float(p.z()));
  return points;
}

std::vector<cv::Point2f> imagePoints(const std::vector<Eigen::Vector2d>& corners) {
  std::vector<cv::Point2f> points;
  for (const auto& c : corners) points.emplace_back(float(c.x()), float(c.y()));
  return points;
}

}  // namespace

std::vector<Eigen::Vector3d> CheckerboardSpec::cornerPositions() const {
  std::vector<Eigen::Vector3d> corners;
  for (int i = 0; i < inner_rows; ++i)
    for (int j = 0; j < inner_columns; ++j) corners.emplace_back(j * square_mm, i * square_mm, 0.0);
  return corners;
}

std::optional<std::string> CheckerboardSpec::problem() const {
  if (inner_columns < 3 || inner_rows < 3 || inner_columns > 40 || inner_rows > 40)
    return "a board needs 3..40 inner corners each way";
  if ((inner_columns + inner_rows) % 2 == 0)
    return "inner corners across plus down must be odd (e.g. 9x6), so that the board's two ends look "
           "different";
  if (!(square_mm > 0.0 && square_mm < 1000.0)) return "square size must be 0..1000 mm";
  return std::nullopt;
}

std::optional<std::vector<Eigen::Vector2d>> findCheckerboard(const RgbImage& image,
                                                             const CheckerboardSpec& board) {
  const cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.pixels.data()));
  cv::Mat grey;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  std::vector<cv::Point2f> found;
  const cv::Size pattern(board.inner_columns, board.inner_rows);
  if (!cv::findChessboardCorners(grey, pattern, found,
                                 cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE))
    return std::nullopt;
  cv::cornerSubPix(grey, found, {5, 5}, {-1, -1},
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 100, 1e-4));
  std::vector<Eigen::Vector2d> corners;
  for (const auto& p : found) corners.emplace_back(p.x, p.y);
  // OpenCV may start at either end of a board. The square diagonally outside the first corner must be the
  // dark origin square, darker than its neighbour along the row; at the other end that square is light.
  const int columns = board.inner_columns;
  const Eigen::Vector2d along_row = corners[1] - corners[0], along_column = corners[columns] - corners[0];
  const Eigen::Vector2d outside = corners[0] - 0.5 * along_row - 0.5 * along_column;
  const Eigen::Vector2d inside = corners[0] + 0.5 * along_row - 0.5 * along_column;
  const auto level = [&](const Eigen::Vector2d& p) {
    const int x = std::clamp(int(std::lround(p.x())), 0, image.width - 1);
    const int y = std::clamp(int(std::lround(p.y())), 0, image.height - 1);
    return int(grey.at<std::uint8_t>(y, x));
  };
  if (level(outside) > level(inside)) std::reverse(corners.begin(), corners.end());
  return corners;
}

IntrinsicCalibration calibrateIntrinsics(const std::vector<std::vector<Eigen::Vector2d>>& views,
                                         const CheckerboardSpec& board, int width_px, int height_px) {
  if (views.size() < 3)
    throw std::invalid_argument("camera calibration needs at least 3 views of the board, got " +
                                std::to_string(views.size()));
  std::vector<std::vector<cv::Point3f>> object(views.size(), boardPoints(board));
  std::vector<std::vector<cv::Point2f>> image;
  for (const auto& v : views) image.push_back(imagePoints(v));
  cv::Mat matrix, distortion;
  std::vector<cv::Mat> rotations, translations;
  double rms = 0.0;
  try {
    rms =
        cv::calibrateCamera(object, image, {width_px, height_px}, matrix, distortion, rotations, translations,
                            0, cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 200, 1e-12));
  } catch (const cv::Exception& e) {
    throw std::invalid_argument(std::string("OpenCV could not calibrate: ") + e.what());
  }
  IntrinsicCalibration result;
  result.intrinsics.width_px = width_px;
  result.intrinsics.height_px = height_px;
  result.intrinsics.fx_px = matrix.at<double>(0, 0);
  result.intrinsics.fy_px = matrix.at<double>(1, 1);
  result.intrinsics.cx_px = matrix.at<double>(0, 2);
  result.intrinsics.cy_px = matrix.at<double>(1, 2);
  for (int i = 0; i < 5; ++i) result.intrinsics.distortion[i] = distortion.at<double>(i);
  result.rms_reprojection_px = rms;
  result.views = static_cast<int>(views.size());
  return result;
}

CameraPose estimatePoseFromBoard(const std::vector<Eigen::Vector2d>& corners, const CheckerboardSpec& board,
                                 const BoardPlacement& placement, const CameraIntrinsics& intrinsics,
                                 double* rms_reprojection_px) {
  std::vector<cv::Point3d> world;
  for (const auto& p : board.cornerPositions()) {
    const Eigen::Vector3d w = placement.world(p);
    world.emplace_back(w.x(), w.y(), w.z());
  }
  const auto image = imagePoints(corners);
  std::vector<cv::Point2d> pixels(image.begin(), image.end());
  const std::vector<double> distortion(intrinsics.distortion.begin(), intrinsics.distortion.end());
  cv::Vec3d rvec, tvec;
  if (!cv::solvePnP(world, pixels, cameraMatrix(intrinsics), distortion, rvec, tvec, false,
                    cv::SOLVEPNP_ITERATIVE))
    throw std::invalid_argument("OpenCV's solvePnP found no pose for the reference board");
  cv::Matx33d rotation;
  cv::Rodrigues(rvec, rotation);
  CameraPose pose;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) pose.rotation(r, c) = rotation(r, c);
    pose.translation_mm[r] = tvec[r];
  }
  if (rms_reprojection_px) {
    std::vector<cv::Point2d> projected;
    cv::projectPoints(world, rvec, tvec, cameraMatrix(intrinsics), distortion, projected);
    double sum = 0.0;
    for (std::size_t i = 0; i < projected.size(); ++i) {
      const double dx = projected[i].x - pixels[i].x, dy = projected[i].y - pixels[i].y;
      sum += dx * dx + dy * dy;
    }
    *rms_reprojection_px = std::sqrt(sum / static_cast<double>(projected.size()));
  }
  return pose;
}

}  // namespace stylet
