#pragma once
/// @file
/// Rendered calibration targets: a checkerboard (with its white margin) at a placement, the poses from which
/// a camera sees it for an intrinsic calibration (tilted up to 35 degrees, spread over the image so that the
/// distortion is seen), and the reference board at a known place in the world that fixes each bench camera's
/// pose: in the motion plane x = 0 for the top camera, in the plane y = 0 for the side camera.

#include <cstdint>
#include <vector>

#include "render/scene.hpp"
#include "tracking/camera_calibration.hpp"

namespace stylet {

Scene checkerboardScene(const CheckerboardSpec& board, const BoardPlacement& placement);

/// Up to `count` placements (seeded) in which the whole board lies inside `camera`'s image with a margin.
std::vector<BoardPlacement> calibrationPlacements(const Camera& camera, const CheckerboardSpec& board,
                                                  int count, std::uint64_t seed);

/// The reference board for a camera: in the plane of the world axes the camera looks across (x = 0 for a
/// camera looking along x, y = 0 for one looking along y), centred where the camera looks.
BoardPlacement referencePlacement(const Camera& camera, const CheckerboardSpec& board);

}  // namespace stylet
