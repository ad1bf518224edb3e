#include "tracking/calibration_views.hpp"

#include <cmath>
#include <random>

namespace stylet {
namespace {

bool wholeBoardVisible(const Camera& camera, const CheckerboardSpec& board, const BoardPlacement& placement) {
  const double margin = 0.04 * camera.intrinsics.width_px;
  for (const auto& corner : board.cornerPositions()) {
    const auto pixel = camera.project(placement.world(corner));
    if (!pixel || !camera.insideImage(*pixel, margin)) return false;
  }
  // The board must face the camera.
  const Eigen::Vector3d normal = placement.u_axis.cross(placement.v_axis);
  const Eigen::Vector3d to_camera = (camera.pose.centerMm() - placement.first_corner_mm).normalized();
  return std::abs(normal.dot(to_camera)) > 0.5;
}

}  // namespace

Scene checkerboardScene(const CheckerboardSpec& board, const BoardPlacement& placement) {
  Scene scene;
  scene.background = {0.35f, 0.35f, 0.37f, 1.0f};
  scene.ambient = 0.8f;
  const double width = (board.inner_columns + 1) * board.square_mm,
               height = (board.inner_rows + 1) * board.square_mm;
  const Eigen::Vector3d center = placement.world({0.5 * (board.inner_columns - 1) * board.square_mm,
                                                  0.5 * (board.inner_rows - 1) * board.square_mm, 0.0});
  SceneRectangle squares;
  squares.center_mm = center;
  squares.u_axis = placement.u_axis;
  squares.v_axis = placement.v_axis;
  squares.half_u_mm = 0.5 * width;
  squares.half_v_mm = 0.5 * height;
  squares.colour = {0.05f, 0.05f, 0.05f, 1.0f};  // the origin square is dark
  squares.second_colour = {0.95f, 0.95f, 0.95f, 1.0f};
  squares.checker_square_mm = board.square_mm;
  scene.rectangles.push_back(squares);
  // A white margin of one square around it, as printed boards have: four strips in the board's plane.
  const double m = board.square_mm;
  for (const int side : {-1, 1}) {
    SceneRectangle strip = squares;
    strip.checker_square_mm = 0.0;
    strip.colour = squares.second_colour;
    strip.center_mm = center + side * (0.5 * width + 0.5 * m) * placement.u_axis;
    strip.half_u_mm = 0.5 * m;
    strip.half_v_mm = 0.5 * height + m;
    scene.rectangles.push_back(strip);
    strip.center_mm = center + side * (0.5 * height + 0.5 * m) * placement.v_axis;
    strip.half_u_mm = 0.5 * width;
    strip.half_v_mm = 0.5 * m;
    scene.rectangles.push_back(strip);
  }
  return scene;
}

std::vector<BoardPlacement> calibrationPlacements(const Camera& camera, const CheckerboardSpec& board,
                                                  int count, std::uint64_t seed) {
  std::mt19937_64 generator(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Eigen::Matrix3d to_world = camera.pose.rotation.transpose();  // camera axes in the world
  const Eigen::Vector3d center = camera.pose.centerMm();
  const double width = (board.inner_columns - 1) * board.square_mm,
               height = (board.inner_rows - 1) * board.square_mm;
  std::vector<BoardPlacement> placements;
  for (int attempt = 0; attempt < 200 * count && static_cast<int>(placements.size()) < count; ++attempt) {
    // A board facing the camera, tilted about two axes, at 0.7-1.2 of the bench distance, shifted across.
    const double distance = 180.0 + 60.0 * unit(generator);
    const Eigen::AngleAxisd tilt_x(0.6 * unit(generator), Eigen::Vector3d::UnitX());
    const Eigen::AngleAxisd tilt_y(0.6 * unit(generator), Eigen::Vector3d::UnitY());
    const Eigen::AngleAxisd spin(0.3 * unit(generator), Eigen::Vector3d::UnitZ());
    const Eigen::Matrix3d board_in_camera = (tilt_x * tilt_y * spin).toRotationMatrix();
    const Eigen::Vector3d shift(0.45 * distance * unit(generator), 0.3 * distance * unit(generator),
                                distance);
    BoardPlacement placement;
    placement.u_axis = to_world * board_in_camera.col(0);
    placement.v_axis = to_world * board_in_camera.col(1);
    const Eigen::Vector3d board_center = center + to_world * shift;
    placement.first_corner_mm =
        board_center - 0.5 * width * placement.u_axis - 0.5 * height * placement.v_axis;
    if (wholeBoardVisible(camera, board, placement)) placements.push_back(placement);
  }
  return placements;
}

BoardPlacement referencePlacement(const Camera& camera, const CheckerboardSpec& board) {
  const Eigen::Vector3d viewing = camera.pose.rotation.row(2).transpose();
  const int axis = std::abs(viewing.x()) >= std::abs(viewing.y()) ? 0 : 1;  // the world axis it looks along
  BoardPlacement placement;
  placement.u_axis = Eigen::Vector3d::UnitZ();
  placement.v_axis = axis == 0 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitX();
  // Centred on the point of that plane the camera's optical axis meets.
  const Eigen::Vector3d origin = camera.pose.centerMm();
  const double along = -origin[axis] / viewing[axis];
  const Eigen::Vector3d aim = origin + along * viewing;
  const double width = (board.inner_columns - 1) * board.square_mm,
               height = (board.inner_rows - 1) * board.square_mm;
  placement.first_corner_mm = aim - 0.5 * width * placement.u_axis - 0.5 * height * placement.v_axis;
  return placement;
}

}  // namespace stylet
