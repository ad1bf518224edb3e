#include "apps/run/log_columns.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace stylet {
namespace {

std::filesystem::path writeLog(const std::string& name, const std::string& text) {
  const auto file = std::filesystem::temp_directory_path() / ("stylet_log_columns_" + name + ".csv");
  std::ofstream(file) << text;
  return file;
}

TEST(LogColumns, NumbersAndTextsByColumnWithEmptyCellsAsNaN) {
  const auto columns = readLogColumns(
      writeLog("mixed", "step,x_mm,status,force_N\n0,1.5,converged,\n1,-2e-3,max_evaluations,0.25\r\n"));
  ASSERT_EQ(columns.size(), 4u);
  EXPECT_EQ(columns[0].name, "step");
  EXPECT_FALSE(columns[1].text);
  EXPECT_EQ(columns[1].numbers, (std::vector<double>{1.5, -2e-3}));
  EXPECT_TRUE(columns[2].text);
  EXPECT_EQ(columns[2].texts, (std::vector<std::string>{"converged", "max_evaluations"}));
  ASSERT_EQ(columns[3].numbers.size(), 2u);
  EXPECT_TRUE(std::isnan(columns[3].numbers[0]));  // an empty first cell does not make a column text
  EXPECT_EQ(columns[3].numbers[1], 0.25);
}

TEST(LogColumns, ARowOfAnotherWidthOrAMissingFileIsAnError) {
  try {
    readLogColumns(writeLog("ragged", "a,b\n1,2\n3\n"));
    FAIL();
  } catch (const LogColumnsError& e) {
    EXPECT_NE(std::string(e.what()).find("ragged.csv:3: 1 fields, the header has 2"), std::string::npos);
  }
  EXPECT_THROW(readLogColumns("/nonexistent/log.csv"), LogColumnsError);
  EXPECT_THROW(readLogColumns(writeLog("empty", "")), LogColumnsError);
}

}  // namespace
}  // namespace stylet
