#pragma once
/// @file
/// The cameras of the paper's bench (Sec. V): a webcam looking down on the phantom, whose image shows the
/// insertion (+z) from left to right, and an optional second view from the side for 3-D tracking. Both
/// 640x480 with a 60 degree horizontal view, 210 mm from the needle's plane, aimed at the middle of a 210 mm
/// insertion, with mild barrel distortion as a webcam has. World frame: z along the insertion, the planar
/// motion in the y-z plane (x = 0), the webcam on +x.

#include "render/camera_model.hpp"

namespace stylet {

constexpr double kBenchCameraDistanceMm = 210.0;

Camera benchTopCamera();
Camera benchSideCamera();

}  // namespace stylet
