#include "apps/run/log_columns.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>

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
  EXPECT_EQ(std::vector<double>(columns[1].numbers.begin(), columns[1].numbers.end()),
            (std::vector<double>{1.5, -2e-3}));
  EXPECT_TRUE(columns[2].text);
  ASSERT_EQ(columns[2].texts.size(), 2u);
  EXPECT_EQ(columns[2].texts[0].view(), "converged");
  EXPECT_EQ(columns[2].texts[1].view(), "max_evaluations");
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

// Digits are read eight at a time where a row has eight characters left: random decimals of every length
// and point position, each followed by the rest of a long row, read back as std::stod reads them.
TEST(LogColumns, DecimalsOfEveryLengthInsideLongRowsReadBackAsTheGeneralParserReadsThem) {
  std::mt19937 random(7);
  std::string text = "a,b,c\n";
  std::vector<std::string> cells;
  for (int row = 0; row < 3000; ++row) {
    for (int c = 0; c < 3; ++c) {
      const int digits = 1 + static_cast<int>(random() % 18);
      const int point = static_cast<int>(random() % static_cast<unsigned>(digits + 1));
      std::string cell = random() % 2 ? "-" : "";
      for (int d = 0; d < digits; ++d) {
        if (d == point && d > 0) cell += '.';
        cell += static_cast<char>('0' + random() % 10);
      }
      cells.push_back(cell);
      text += cell + (c < 2 ? "," : "\n");
    }
  }
  const auto columns = readLogColumns(writeLog("decimal_lengths", text));
  for (std::size_t i = 0; i < cells.size(); ++i)
    ASSERT_EQ(columns[i % 3].numbers[i / 3], std::stod(cells[i])) << cells[i];
}

// Past kBytesForTwoThreads (2 MB; this file is 2.6 MB) the file is parsed in two halves at once: the same
// columns in the same order, an empty line in the first half leaving no gap, and a bad row in the second half
// named by its own line.
TEST(LogColumns, ALongLogParsedInTwoHalvesGivesTheSameColumnsInOrder) {
  const int rows = 150000;
  std::string text = "step,value,status\n";
  for (int i = 0; i < rows; ++i) {
    text += std::to_string(i) + "," + std::to_string(i) + ".25," + (i % 2 ? "odd" : "even") + "\n";
    if (i == 100) text += "\n";
  }
  const auto columns = readLogColumns(writeLog("long", text));
  ASSERT_EQ(columns[0].numbers.size(), static_cast<std::size_t>(rows));
  ASSERT_EQ(columns[2].texts.size(), static_cast<std::size_t>(rows));
  for (int i = 0; i < rows; i += 997) {
    EXPECT_EQ(columns[0].numbers[static_cast<std::size_t>(i)], i);
    EXPECT_EQ(columns[1].numbers[static_cast<std::size_t>(i)], i + 0.25);
    EXPECT_EQ(columns[2].texts[static_cast<std::size_t>(i)].view(), i % 2 ? "odd" : "even");
  }
  EXPECT_EQ(columns[0].numbers.back(), rows - 1);
  std::string ragged = text;
  ragged.insert(ragged.rfind("\n149000,") + 1, "1,2\n");  // line 2 + 149000 rows + the empty line
  try {
    readLogColumns(writeLog("long_ragged", ragged));
    FAIL();
  } catch (const LogColumnsError& e) {
    EXPECT_NE(std::string(e.what()).find("long_ragged.csv:149003: 2 fields, the header has 3"),
              std::string::npos)
        << e.what();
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
