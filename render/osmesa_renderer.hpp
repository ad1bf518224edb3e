#pragma once
/// @file
/// Headless rendering of a scene through a camera: an OpenGL 4.5 core context from OSMesa (llvmpipe, no
/// display), drawn through the camera's pinhole (multisampled on request); a distorted camera's frame is then
/// resampled from a wider pinhole render through a map computed once from the camera model. One renderer per
/// camera; everything it needs is allocated at its first frame.

#include <memory>
#include <string>

#include "render/camera_model.hpp"
#include "render/rgb_image.hpp"
#include "render/scene.hpp"
#include "render/scene_mesh.hpp"

namespace stylet {

struct RenderSettings {
  /// Multisampling costs llvmpipe about 2 ms a frame plus 1 ms a full-screen layer at 640x480; ribbons and
  /// checkerboards are anti-aliased without it, so the camera renders with 1 and videos with 4.
  int multisamples = 1;
  MeshDetail detail;
  double near_mm = 1.0, far_mm = 5000.0;
};

class OsMesaRenderer final {
 public:
  /// Throws std::runtime_error (with the reason) when the camera is unusable or no context can be made.
  OsMesaRenderer(const Camera& camera, const RenderSettings& settings = {});
  ~OsMesaRenderer();
  OsMesaRenderer(const OsMesaRenderer&) = delete;
  OsMesaRenderer& operator=(const OsMesaRenderer&) = delete;

  /// Draws the scene into `image` (resized to the camera's resolution if it is not). With a region, only
  /// its pixels are drawn (the same values as in a whole frame; OpenGL draws only the canvas they need) and
  /// the rest of `image` is left as it was: a tracker that looks at a window of the frame.
  void render(const Scene& scene, RgbImage& image, const ImageRegion* region = nullptr);
  const Camera& camera() const { return camera_; }

 private:
  struct Gl;
  Camera camera_;
  RenderSettings settings_;
  std::unique_ptr<Gl> gl_;
};

}  // namespace stylet
