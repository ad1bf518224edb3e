#include "anatomy/insertion_template.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>

namespace stylet {
namespace {

TEST(InsertionTemplate, HolesAreLetteredByRowNumberedByColumnAndCentredOnTheOrigin) {
  InsertionTemplate grid;
  grid.rows = 5;
  grid.columns = 7;
  grid.spacing_mm = 5.0;
  grid.origin_mm = {10, 20, 0};
  ASSERT_EQ(grid.problem(), "");
  const auto centre = grid.hole("C4");
  ASSERT_TRUE(centre);
  EXPECT_TRUE(grid.holePosition(*centre).isApprox(Eigen::Vector3d(10, 20, 0)));
  EXPECT_TRUE(grid.holePosition(*grid.hole("a1")).isApprox(Eigen::Vector3d(-5, 10, 0)));
  EXPECT_TRUE(grid.holePosition(*grid.hole("E7")).isApprox(Eigen::Vector3d(25, 30, 0)));
  EXPECT_FALSE(grid.hole("F1"));
  EXPECT_FALSE(grid.hole("A8"));
  EXPECT_FALSE(grid.hole("A0"));
  EXPECT_FALSE(grid.hole("4C"));
  EXPECT_EQ(holeRangeText(grid), "A1 to E7");
}

TEST(InsertionTemplate, ATiltedTemplatesFrameHasItsAxisAsZ) {
  InsertionTemplate grid;
  grid.axis = {0, 1, 1};
  grid.row_direction = {1, 0, 0};
  ASSERT_EQ(grid.problem(), "");
  const Eigen::Matrix3d r = grid.rotation();
  EXPECT_TRUE(r.col(2).isApprox(Eigen::Vector3d(0, 1, 1).normalized()));
  EXPECT_TRUE((r.transpose() * r).isIdentity(1e-12));
  EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
  grid.row_direction = {0, 2, 2};
  EXPECT_NE(grid.problem().find("parallel"), std::string::npos);
}

}  // namespace
}  // namespace stylet
