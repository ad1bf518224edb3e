#include "common/checked_output.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>

namespace stylet {
namespace {

TEST(CheckedFile, AFifoNoOneReadsIsAnErrorAtOnceAndOneWithAReaderIsWritten) {
  const auto dir = std::filesystem::temp_directory_path() / "stylet_checked_output_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  ASSERT_EQ(mkfifo((dir / "runs.csv").c_str(), 0600), 0);
  try {
    CheckedFile file(dir / "runs.csv");  // would block for ever without O_NONBLOCK
    FAIL() << "a FIFO without a reader was taken for a file";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a FIFO that no one reads"), std::string::npos) << e.what();
  }
  const int reader = open((dir / "runs.csv").c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(reader, 0);
  {
    CheckedFile file(dir / "runs.csv");
    file << "row\n";
    file.close();
  }
  char text[8] = {};
  EXPECT_EQ(read(reader, text, sizeof(text)), 4);
  EXPECT_STREQ(text, "row\n");
  close(reader);
  {
    CheckedFile file(dir / "plain.csv");
    file << "a,b\n";
    file.close();
  }
  std::ifstream in(dir / "plain.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "a,b");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace stylet
