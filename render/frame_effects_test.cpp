#include "render/frame_effects.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace stylet {
namespace {

RgbImage grey(int level) {
  RgbImage image;
  image.resize(200, 100);
  std::fill(image.pixels.begin(), image.pixels.end(), static_cast<std::uint8_t>(level));
  return image;
}

TEST(PixelNoise, HasTheRequestedSpreadAndNoBias) {
  PixelNoise noise(4.0, 7);
  RgbImage image = grey(128);
  noise.apply(image);
  double sum = 0, squares = 0;
  for (const std::uint8_t v : image.pixels) {
    sum += v - 128.0;
    squares += (v - 128.0) * (v - 128.0);
  }
  const double n = static_cast<double>(image.pixels.size());
  EXPECT_NEAR(sum / n, 0.0, 0.05);
  EXPECT_NEAR(std::sqrt(squares / n), 4.0, 0.15);  // rounding adds 1/12 level^2
}

TEST(PixelNoise, InARegionItNoisesThatRegionOnly) {
  PixelNoise noise(4.0, 7);
  RgbImage image = grey(128);
  const ImageRegion region{150, 80, 100, 40};  // cut by the image's right and bottom edges
  noise.apply(image, &region);
  int changed_inside = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const bool inside = x >= 150 && y >= 80;
      for (int c = 0; c < 3; ++c) {
        if (!inside) {
          ASSERT_EQ(image.row(y)[3 * x + c], 128) << x << "," << y;
        }
        changed_inside += inside && image.row(y)[3 * x + c] != 128 ? 1 : 0;
      }
    }
  EXPECT_GT(changed_inside, 50 * 20 * 3 / 2);  // most of the 50 x 20 pixels inside
}

TEST(PixelNoise, EqualSeedsGiveEqualFramesAndFramesDiffer) {
  PixelNoise a(3.0, 11), b(3.0, 11), c(3.0, 12);
  RgbImage a1 = grey(100), a2 = grey(100), b1 = grey(100), c1 = grey(100);
  a.apply(a1);
  a.apply(a2);
  b.apply(b1);
  c.apply(c1);
  EXPECT_EQ(a1.pixels, b1.pixels);
  EXPECT_NE(a1.pixels, a2.pixels);
  EXPECT_NE(a1.pixels, c1.pixels);
  a.reset();
  RgbImage again = grey(100);
  a.apply(again);
  EXPECT_EQ(again.pixels, a1.pixels);
}

TEST(FrameAverager, AveragesSubFrames) {
  FrameAverager averager;
  averager.begin(200, 100);
  averager.add(grey(10));
  averager.add(grey(20));
  averager.add(grey(31));
  RgbImage out;
  averager.finish(out);
  EXPECT_EQ(out.pixels.front(), 20);
  EXPECT_THROW(averager.add(RgbImage{}), std::invalid_argument);
}

}  // namespace
}  // namespace stylet
