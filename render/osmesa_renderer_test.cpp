#include "render/osmesa_renderer.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace stylet {
namespace {

Camera testCamera(bool distorted) {
  Camera camera;
  camera.intrinsics = CameraIntrinsics::fromHorizontalFov(640, 480, 1.05);
  camera.intrinsics.cx_px = 318.7;
  camera.intrinsics.cy_px = 241.3;
  if (distorted) camera.intrinsics.distortion = {-0.18, 0.05, 0.001, -0.0005, 0.0};
  camera.pose = CameraPose::lookAt({230, 0, 105}, {0, 0, 105}, {0, 1, 0});
  return camera;
}

// The centroid of the pixels darker than the background: where a dark sphere on a light background is seen.
Eigen::Vector2d darkCentroid(const RgbImage& image, int x0, int y0, int x1, int y1) {
  double sum = 0, sx = 0, sy = 0;
  for (int y = std::max(0, y0); y < std::min(image.height, y1); ++y) {
    for (int x = std::max(0, x0); x < std::min(image.width, x1); ++x) {
      const std::uint8_t* p = image.row(y) + 3 * x;
      const double darkness = 230.0 - (p[0] + p[1] + p[2]) / 3.0;
      if (darkness <= 0) continue;
      sum += darkness;
      sx += darkness * x;
      sy += darkness * y;
    }
  }
  return {sx / sum, sy / sum};
}

Scene spheres(const std::vector<Eigen::Vector3d>& centers) {
  Scene scene;
  scene.background = {230 / 255.0f, 230 / 255.0f, 230 / 255.0f, 1};
  scene.ambient = 1.0f;  // flat colour: the centroid is the projected centre
  for (const auto& c : centers) scene.spheres.push_back({c, 1.2, {0, 0, 0, 1}});
  return scene;
}

void expectSpheresWhereProjected(bool distorted) {
  const Camera camera = testCamera(distorted);
  OsMesaRenderer renderer(camera);
  const std::vector<Eigen::Vector3d> centers = {{0, 0, 105}, {0, 40, 20},   {0, -50, 200},
                                                {0, 75, 0},  {0, -80, 230}, {10, 20, 60}};
  RgbImage image;
  renderer.render(spheres(centers), image);
  ASSERT_EQ(image.width, 640);
  ASSERT_EQ(image.height, 480);
  for (const auto& c : centers) {
    const Eigen::Vector2d expected = *camera.project(c);
    const int x = static_cast<int>(expected.x()), y = static_cast<int>(expected.y());
    const Eigen::Vector2d seen = darkCentroid(image, x - 12, y - 12, x + 13, y + 13);
    EXPECT_NEAR(seen.x(), expected.x(), 0.5) << c.transpose();
    EXPECT_NEAR(seen.y(), expected.y(), 0.5) << c.transpose();
  }
}

TEST(OsMesaRenderer, PinholePixelsAreWhereTheCameraProjects) { expectSpheresWhereProjected(false); }
TEST(OsMesaRenderer, DistortedPixelsAreWhereTheCameraProjects) { expectSpheresWhereProjected(true); }

TEST(OsMesaRenderer, RendersAreDeterministic) {
  OsMesaRenderer renderer(testCamera(true));
  Scene scene = spheres({{0, 0, 100}});
  scene.tubes.push_back({{{0, 0, -50}, {0, 5, 50}, {0, 20, 150}}, 0.65, {0.1f, 0.1f, 0.3f, 1}, true});
  scene.boxes.push_back(
      {{0, 0, 110}, {30, 60, 110}, Eigen::Quaterniond::Identity(), {0.8f, 0.9f, 1.0f, 0.3f}});
  RgbImage first, second;
  renderer.render(scene, first);
  renderer.render(scene, second);
  EXPECT_EQ(first.pixels, second.pixels);
  OsMesaRenderer other(testCamera(true));
  RgbImage third;
  other.render(scene, third);
  EXPECT_EQ(first.pixels, third.pixels);
}

// Mesa would keep a shader cache in the user's cache folder, outside any run folder: renders write none.
TEST(OsMesaRenderer, WritesNoShaderCacheIntoTheUsersCacheFolder) {
  const std::filesystem::path cache =
      std::filesystem::temp_directory_path() / ("stylet_cache_home_" + std::to_string(getpid()));
  std::filesystem::remove_all(cache);
  std::filesystem::create_directories(cache);
  setenv("XDG_CACHE_HOME", cache.c_str(), 1);  // where Mesa puts mesa_shader_cache unless told otherwise
  unsetenv("MESA_SHADER_CACHE_DIR");
  unsetenv("MESA_SHADER_CACHE_DISABLE");
  {
    OsMesaRenderer renderer(testCamera(false));
    RgbImage image;
    renderer.render(spheres({{0, 0, 100}}), image);
    ASSERT_GT(image.width, 0);
  }
  EXPECT_TRUE(std::filesystem::is_empty(cache))
      << cache << " gained "
      << std::distance(std::filesystem::recursive_directory_iterator(cache),
                       std::filesystem::recursive_directory_iterator());
  std::filesystem::remove_all(cache);
}

TEST(OsMesaRenderer, TranslucentBoxTintsWhatIsBehindIt) {
  OsMesaRenderer renderer(testCamera(false));
  Scene scene = spheres({{0, 0, 105}});
  RgbImage plain, tinted;
  renderer.render(scene, plain);
  scene.boxes.push_back(
      {{20, 0, 105}, {5, 30, 30}, Eigen::Quaterniond::Identity(), {0.0f, 0.0f, 1.0f, 0.5f}});
  renderer.render(scene, tinted);
  const Eigen::Vector2d c = *testCamera(false).project({0, 0, 105});
  const std::uint8_t* behind = tinted.row(int(c.y())) + 3 * int(c.x());
  const std::uint8_t* around = tinted.row(int(c.y()) + 20) + 3 * int(c.x());
  // A translucent box tints once (its faces turned away are not drawn): half of what is behind shows through.
  EXPECT_LT(behind[0], 20);            // the dark sphere still shows through
  EXPECT_NEAR(around[0], 230 / 2, 4);  // the grey background, dimmed
  EXPECT_NEAR(around[2], 230 / 2 + 255 / 2, 4);
  EXPECT_NEAR(behind[2], 255 / 2, 4);
}

// A closed translucent surface (an octahedron, counter-clockwise from outside) tints what is behind it once,
// as the box does: its triangles turned away from the eye are not drawn.
TEST(OsMesaRenderer, TranslucentSurfaceTintsOnce) {
  OsMesaRenderer renderer(testCamera(false));
  Scene scene = spheres({{0, 0, 105}});
  SceneSurface octahedron;
  octahedron.colour = {0.0f, 0.0f, 1.0f, 0.5f};
  const Eigen::Vector3d center(20, 0, 105);
  for (const int sx : {-1, 1})
    for (const int sy : {-1, 1})
      for (const int sz : {-1, 1}) {
        const Eigen::Vector3d x = center + 15.0 * sx * Eigen::Vector3d::UnitX(),
                              y = center + 15.0 * sy * Eigen::Vector3d::UnitY(),
                              z = center + 15.0 * sz * Eigen::Vector3d::UnitZ();
        for (const auto& corner : sx* sy* sz > 0 ? std::vector{x, y, z} : std::vector{x, z, y})
          octahedron.corners_mm.push_back(corner);
      }
  scene.surfaces.push_back(octahedron);
  RgbImage tinted;
  renderer.render(scene, tinted);
  const Eigen::Vector2d c = *testCamera(false).project({0, 0, 105});
  const std::uint8_t* behind = tinted.row(int(c.y())) + 3 * int(c.x());
  const std::uint8_t* around = tinted.row(int(c.y()) + 20) + 3 * int(c.x());
  const std::uint8_t* outside = tinted.row(int(c.y()) + 60) + 3 * int(c.x());
  EXPECT_LT(behind[0], 20);
  EXPECT_NEAR(around[0], 230 / 2, 4);
  EXPECT_NEAR(around[2], 230 / 2 + 255 / 2, 4);
  EXPECT_NEAR(outside[2], 230, 4);  // beyond the octahedron's outline: the background untouched
}

// A ribbon's anti-aliased edges put its centre line and its end where the camera projects them.
TEST(OsMesaRenderer, RibbonEdgesAreSubPixelExact) {
  const Camera camera = testCamera(false);
  OsMesaRenderer renderer(camera);
  Scene scene;
  scene.background = {1, 1, 1, 1};
  scene.ambient = 1.0f;
  // Along z at a height y = 0.137 mm off a pixel row, ending at z = 123.4 mm.
  const Eigen::Vector3d start(0, 0.137, 20), end(0, 0.137, 123.4);
  scene.tubes.push_back({{start, end}, 0.65, {0, 0, 0, 1}, false, true});
  RgbImage image;
  renderer.render(scene, image);
  const Eigen::Vector2d middle = *camera.project(0.5 * (start + end));
  // Coverage across the ribbon at its middle column: its centroid is the projected axis.
  double sum = 0, moment = 0;
  const int column = static_cast<int>(std::lround(middle.x()));
  for (int y = static_cast<int>(middle.y()) - 8; y <= static_cast<int>(middle.y()) + 8; ++y) {
    const double coverage = 1.0 - image.row(y)[3 * column] / 255.0;
    sum += coverage;
    moment += coverage * y;
  }
  EXPECT_NEAR(moment / sum, middle.y(), 0.05);
  // Coverage along its row from the middle toward the end: the covered length ends at the projected end,
  // past it by the end rim's reach (the end is seen 0.08 rad off side-on).
  const int row = static_cast<int>(std::lround(middle.y()));
  const double end_x = camera.project(end)->x();
  const int step = end_x > middle.x() ? 1 : -1;
  double covered = 0;
  for (int x = column; x >= 0 && x < image.width; x += step) covered += 1.0 - image.row(row)[3 * x] / 255.0;
  const Eigen::Vector3d view = (end - camera.pose.centerMm()).normalized();
  const double dv = std::abs(view.z()),
               rim_px = 0.65 * dv / std::sqrt(1 - dv * dv) * camera.intrinsics.fx_px / 230.0;
  EXPECT_NEAR(column - 0.5 * step + step * covered, end_x + step * rim_px, 0.1);
}

// A region is drawn exactly as the whole frame draws it, through the distortion map, and nothing outside it
// is touched (OpenGL draws only the canvas the region is resampled from).
TEST(OsMesaRenderer, ARegionIsDrawnAsInTheWholeFrameAndNothingElse) {
  const Camera camera = testCamera(true);
  OsMesaRenderer renderer(camera);
  Scene scene = spheres({{0, 0, 105}, {0, 40, 20}, {10, 20, 60}});
  scene.boxes.push_back(
      {{20, 0, 105}, {5, 30, 30}, Eigen::Quaterniond::Identity(), {0.0f, 0.0f, 1.0f, 0.5f}});
  RgbImage whole, part;
  renderer.render(scene, whole);
  part.resize(whole.width, whole.height);
  std::fill(part.pixels.begin(), part.pixels.end(), std::uint8_t{77});
  for (const ImageRegion region : {ImageRegion{250, 180, 128, 128}, ImageRegion{-40, 400, 128, 128}}) {
    renderer.render(scene, part, &region);
    const ImageRegion inside = region.clampedTo(whole.width, whole.height);
    for (int y = 0; y < whole.height; ++y)
      for (int x = 0; x < whole.width; ++x) {
        const bool in =
            x >= inside.x && x < inside.x + inside.width && y >= inside.y && y < inside.y + inside.height;
        for (int c = 0; c < 3; ++c) {
          const bool drawn_before = x >= 250 && x < 378 && y >= 180 && y < 308;  // the first region
          if (in) {
            ASSERT_EQ(part.row(y)[3 * x + c], whole.row(y)[3 * x + c]) << x << "," << y;
          } else if (!drawn_before) {
            ASSERT_EQ(part.row(y)[3 * x + c], 77) << x << "," << y;
          }
        }
      }
  }
}

TEST(OsMesaRenderer, RefusesABadCamera) {
  Camera camera = testCamera(false);
  camera.intrinsics.fx_px = 0;
  EXPECT_THROW(OsMesaRenderer{camera}, std::runtime_error);
  camera = testCamera(false);
  camera.intrinsics.distortion = {-1.5, 0, 0, 0, 0};  // folds inside the frame
  EXPECT_THROW(OsMesaRenderer{camera}, std::runtime_error);
}

}  // namespace
}  // namespace stylet
