#include "apps/sweep/sweep_grid.hpp"

#include <gtest/gtest.h>

namespace stylet {
namespace {

TEST(SweepGrid, NoVariationIsTheScenarioAsGiven) {
  const SweepGrid grid({});
  EXPECT_EQ(*grid.combinationCount(), 1u);
  EXPECT_TRUE(grid.overrides(0).empty());
}

TEST(SweepGrid, CombinationsAreTheProductWithTheLastAxisFastest) {
  const SweepGrid grid({"reference.target_mm=[[0, 10, 120], [0, -10, 120]]", "sample_time_s=[0.05, 0.5, 1]"});
  ASSERT_EQ(*grid.combinationCount(), 6u);
  EXPECT_EQ(grid.overrides(0),
            (std::vector<std::string>{"reference.target_mm=[0, 10, 120]", "sample_time_s=0.05"}));
  EXPECT_EQ(grid.overrides(2),
            (std::vector<std::string>{"reference.target_mm=[0, 10, 120]", "sample_time_s=1"}));
  EXPECT_EQ(grid.overrides(3),
            (std::vector<std::string>{"reference.target_mm=[0, -10, 120]", "sample_time_s=0.05"}));
  EXPECT_EQ(grid.valueIndices(5), (std::vector<std::size_t>{1, 2}));
  EXPECT_THROW(grid.overrides(6), std::out_of_range);
}

TEST(SweepGrid, ScalarValuesKeepTheirText) {
  const SweepGrid grid({"controller.mapping.calibration_file=[a b.yaml, ../c.yaml]"});
  EXPECT_EQ(grid.axes()[0].values, (std::vector<std::string>{"a b.yaml", "../c.yaml"}));
}

TEST(SweepGrid, BadVariationsNameTheProblem) {
  auto message = [](const std::vector<std::string>& variations) {
    try {
      SweepGrid grid(variations);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({"sample_time_s"}).find("expected key.path=[value, ...]"), std::string::npos);
  EXPECT_NE(message({"sample_time_s=0.5"}).find("non-empty YAML list"), std::string::npos);
  EXPECT_NE(message({"sample_time_s=[]"}).find("non-empty YAML list"), std::string::npos);
  EXPECT_NE(message({"sample_time_s=[0.5"}).find("not valid YAML"), std::string::npos);
  EXPECT_NE(message({"sample_time_s=[1]", "sample_time_s=[2]"}).find("varied twice"), std::string::npos);
}

}  // namespace
}  // namespace stylet
