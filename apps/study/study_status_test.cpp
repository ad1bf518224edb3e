#include "apps/study/study_status.hpp"

#include <gtest/gtest.h>

namespace stylet {
namespace {

TEST(StudyStatus, AShardIsIncompleteWhileOneOfItsRunsHasNoResult) {
  StudyStatus status;
  status.runs = 10;
  status.has_result.assign(10, true);
  EXPECT_TRUE(incompleteShards(status, 4).empty());
  // Shards of 4 over 10 runs: 0-1, 2-4, 5-6, 7-9.
  status.has_result[0] = false;
  status.has_result[7] = false;
  EXPECT_EQ(incompleteShards(status, 4), (std::vector<std::uint64_t>{0, 3}));
  EXPECT_EQ(incompleteShards(status, 1), (std::vector<std::uint64_t>{0}));
  EXPECT_EQ(incompleteShards(status, 10), (std::vector<std::uint64_t>{0, 7}));
}

}  // namespace
}  // namespace stylet
