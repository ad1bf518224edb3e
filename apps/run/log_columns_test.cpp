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

TEST(LogColumns, DecimalsReadBackAsTheSameDoublesAsTheGeneralParser) {
  const std::vector<std::string> cells = {"0",
                                          "-0",
                                          "42",
                                          "19.06286253",
                                          "-0.001694995339",
                                          "1600.583443",
                                          "2.01005605e-07",
                                          "123456789012345",
                                          "1234567890123456789",
                                          "0.1",
                                          "3.",
                                          ".5",
                                          "1e308"};
  std::string text = "v\n";
  for (const std::string& cell : cells) text += cell + "\n";
  const auto columns = readLogColumns(writeLog("decimals", text));
  ASSERT_EQ(columns[0].numbers.size(), cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    EXPECT_EQ(columns[0].numbers[i], std::stod(cells[i])) << cells[i];
    EXPECT_EQ(std::signbit(columns[0].numbers[i]), std::signbit(std::stod(cells[i]))) << cells[i];
  }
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
