#pragma once
/// @file
/// What a run's video shows on top of the rendered bench: time, insertion depth, error, tensions and the
/// sensor's status as text, the true tip (circle) and the tip the controller saw (cross), and below the image
/// a strip with the error and the tensions over the whole run and a cursor at the current time; labels (the
/// organs' names) where their points project.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "render/camera_model.hpp"
#include "render/rgb_image.hpp"
#include "simulation/logged_step.hpp"

namespace stylet {

constexpr int kPlotStripHeightPx = 120;

/// A name written centred where a point projects, in its colour (an organ at risk's).
struct VideoLabel {
  std::string text;
  Eigen::Vector3d at_mm = Eigen::Vector3d::Zero();
  std::array<std::uint8_t, 3> rgb{255, 255, 255};
};

/// Composes `frame` (the render's width, its height plus the strip) from the render and the log at `index`.
void composeVideoFrame(const RgbImage& render, const Camera& camera, const std::vector<LoggedStep>& log,
                       std::size_t index, const std::vector<VideoLabel>& labels, RgbImage& frame);

}  // namespace stylet
