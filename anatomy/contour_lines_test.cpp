#include "anatomy/contour_lines.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace stylet {
namespace {

GridSamples sampled(int n, const auto& f) {
  GridSamples grid{n, n, {}};
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) grid.values.push_back(f(i, j));
  return grid;
}

TEST(ContourLines, ACircleInsideTheGridIsOneClosedLineOnTheCircle) {
  const GridSamples grid = sampled(41, [](int i, int j) { return std::hypot(i - 20.3, j - 19.6); });
  const auto lines = contourLines(grid, 12.0);
  ASSERT_EQ(lines.size(), 1u);
  const auto& line = lines.front();
  ASSERT_GT(line.size(), 40u);
  EXPECT_EQ(line.front(), line.back());  // closed
  for (const Eigen::Vector2d& p : line) EXPECT_NEAR(std::hypot(p.x() - 20.3, p.y() - 19.6), 12.0, 0.05);
}

TEST(ContourLines, TwoDiscsGiveTwoLinesAndALineCutByTheBorderStaysOpen) {
  const GridSamples two = sampled(40, [](int i, int j) {
    return std::min(std::hypot(i - 10.0, j - 20.0), std::hypot(i - 30.0, j - 20.0));
  });
  EXPECT_EQ(contourLines(two, 5.0).size(), 2u);
  const GridSamples cut = sampled(20, [](int i, int j) { return std::hypot(i - 0.0, j - 10.0); });
  const auto lines = contourLines(cut, 6.0);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NE(lines.front().front(), lines.front().back());
  EXPECT_NEAR(lines.front().front().x(), 0.0, 1e-12);  // both ends on the border i = 0
  EXPECT_NEAR(lines.front().back().x(), 0.0, 1e-12);
}

TEST(ContourLines, ASaddleCellFollowsItsCentre) {
  // Corners 0 and 2 high, 1 and 3 low: the centre's mean decides which pair the line joins.
  GridSamples grid{2, 2, {1.0, 0.0, 0.0, 1.0}};  // (0,0) 1, (1,0) 0, (0,1) 0, (1,1) 1
  grid.values = {1.0, -1.0, -1.0, 1.0};
  EXPECT_EQ(contourLines(grid, 0.1).size(), 2u);
  EXPECT_EQ(contourLines(GridSamples{2, 2, {}}, 0.0).size(), 0u);  // no values: nothing, no crash
}

}  // namespace
}  // namespace stylet
