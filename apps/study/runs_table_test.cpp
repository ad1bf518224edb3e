#include "apps/study/runs_table.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace stylet {
namespace {

TEST(RunsTable, QuotedFieldsHoldSeparatorsQuotesAndLineBreaks) {
  const auto records = parseCsv("a,\"[0, 1]\",\"say \"\"hi\"\"\"\r\n\"two\nlines\",,x\n\nlast");
  ASSERT_EQ(records.size(), 3u);
  EXPECT_EQ(records[0], (std::vector<std::string>{"a", "[0, 1]", "say \"hi\""}));
  EXPECT_EQ(records[1], (std::vector<std::string>{"two\nlines", "", "x"}));
  EXPECT_EQ(records[2], std::vector<std::string>{"last"});
}

TEST(RunsTable, ColumnsByRoleAndTablesThatAreNotAStudysAreRefused) {
  const auto dir = std::filesystem::temp_directory_path() / "stylet_runs_table_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "runs.csv") << "run,scenario,sample,replicate,seed,a.x,b.y,state,success,m1,reason\n"
                                     "0,s.yaml,0,0,0,1,\"[0, 2]\",finished,true,0.5,\n";
  const RunsTable table = readRunsTable(dir);
  EXPECT_EQ(table.factor_columns, (std::vector<std::size_t>{5, 6}));
  EXPECT_EQ(table.metric_columns, std::vector<std::size_t>{9});
  EXPECT_EQ(table.rows.at(0).at(6), "[0, 2]");
  std::ofstream(dir / "runs.csv") << "time_s,x_mm\n0,1\n";
  EXPECT_THROW(readRunsTable(dir), RunsTableError);
  std::ofstream(dir / "runs.csv")
      << "run,scenario,sample,replicate,seed,state,success,reason\n0,s,0,0,0,finished\n";
  EXPECT_THROW(readRunsTable(dir), RunsTableError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace stylet
