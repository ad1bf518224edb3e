#include "apps/study/run_outcome.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace stylet {
namespace {

std::filesystem::path runWithSummary(const std::string& name, const std::string& json) {
  const auto dir = std::filesystem::temp_directory_path() / ("stylet_run_outcome_" + name);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "summary.json") << json;
  return dir;
}

TEST(RunOutcome, MetricsAreReadByPathAndAbsentOnesAreEmpty) {
  const auto dir =
      runWithSummary("paths", R"({"state": "finished", "stop_reason": "", "final_error_mm": 0.125,
                   "solve_time_us": {"median": 80.5}, "max_error_mm": null, "stopped_early": false})");
  const auto fields = readSummaryFields(
      dir, {"final_error_mm", "solve_time_us.median", "max_error_mm", "no.such", "stopped_early"});
  ASSERT_TRUE(fields);
  EXPECT_EQ(fields->state, "finished");
  EXPECT_EQ(fields->values[0], "0.125");
  EXPECT_EQ(fields->values[1], "80.5");
  EXPECT_FALSE(fields->values[2]);
  EXPECT_FALSE(fields->values[3]);
  EXPECT_EQ(fields->values[4], "false");
  std::filesystem::remove_all(dir);
}

TEST(RunOutcome, AListsElementsAreReadByTheirIndex) {
  const auto dir = runWithSummary(
      "lists", R"({"state": "finished", "final_position_mm": [1.5, -2, 180], "tendons": [{"c": 3e-4}]})");
  const auto fields =
      readSummaryFields(dir, {"final_position_mm.0", "final_position_mm.2", "final_position_mm.3",
                              "final_position_mm.x", "tendons.0.c", "final_position_mm"});
  ASSERT_TRUE(fields);
  EXPECT_EQ(fields->values[0], "1.5");
  EXPECT_EQ(fields->values[1], "180");
  EXPECT_FALSE(fields->values[2]);  // past the end
  EXPECT_FALSE(fields->values[3]);  // not an index
  EXPECT_EQ(fields->values[4], "3e-04");
  EXPECT_EQ(fields->values[5], "[1.5,-2,180]");
  std::filesystem::remove_all(dir);
}

TEST(RunOutcome, ASummaryCutShortIsNoSummary) {
  const auto dir = runWithSummary("cut", R"({"state": "fini)");
  EXPECT_FALSE(readSummaryFields(dir, {}));
  std::filesystem::remove_all(dir);
  EXPECT_FALSE(readSummaryFields(dir, {}));
}

TEST(RunOutcome, CriteriaBoundNumbersCompareTextsAndFailOnAbsentMetrics) {
  SuccessCriterion error{"final_error_mm", 1.0, std::nullopt, std::nullopt};
  SuccessCriterion state{"state", std::nullopt, std::nullopt, "finished"};
  SuccessCriterion floor{"x", std::nullopt, 2.0, std::nullopt};
  EXPECT_TRUE(meetsCriteria({error, state}, "finished", {"0.5", "finished"}));
  EXPECT_FALSE(meetsCriteria({error, state}, "finished", {"1.5", "finished"}));
  EXPECT_FALSE(meetsCriteria({error, state}, "stopped", {"0.5", "stopped"}));
  EXPECT_FALSE(meetsCriteria({error}, "finished", {std::nullopt}));
  EXPECT_FALSE(meetsCriteria({error}, "finished", {"not a number"}));
  EXPECT_TRUE(meetsCriteria({floor}, "finished", {"2"}));
  EXPECT_FALSE(meetsCriteria({floor}, "finished", {"1.99"}));
  EXPECT_TRUE(meetsCriteria({}, "finished", {}));
  EXPECT_FALSE(meetsCriteria({}, "stopped", {}));
}

}  // namespace
}  // namespace stylet
