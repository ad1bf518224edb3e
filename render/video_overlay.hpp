#pragma once
/// @file
/// What a run's video shows on top of the rendered bench: time, insertion depth, error, tensions and the
/// sensor's status as text, the true tip (circle) and the tip the controller saw (cross), and below the image
/// a strip with the error and the tensions over the whole run and a cursor at the current time.

#include <vector>

#include "render/camera_model.hpp"
#include "render/rgb_image.hpp"
#include "simulation/logged_step.hpp"

namespace stylet {

constexpr int kPlotStripHeightPx = 120;

/// Composes `frame` (the render's width, its height plus the strip) from the render and the log at `index`.
void composeVideoFrame(const RgbImage& render, const Camera& camera, const std::vector<LoggedStep>& log,
                       std::size_t index, RgbImage& frame);

}  // namespace stylet
