#include "common/regular_input_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>

namespace stylet {
namespace {

TEST(RegularInputFile, OnlyARegularFileIsAnInputAndEveryOtherKindIsNamed) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "stylet_regular_input_file_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "file.csv") << "a\n";
  std::filesystem::create_symlink(dir / "file.csv", dir / "link.csv");
  ASSERT_EQ(mkfifo((dir / "fifo").c_str(), 0600), 0);
  EXPECT_EQ(regularInputFileProblem(dir / "file.csv"), "");
  EXPECT_EQ(regularInputFileProblem(dir / "link.csv"), "");
  EXPECT_EQ(regularInputFileProblem(dir / "missing.csv"), "no such file");
  EXPECT_EQ(regularInputFileProblem(dir), "is a folder, not a file");
  EXPECT_NE(regularInputFileProblem(dir / "fifo").find("FIFO"), std::string::npos);
  EXPECT_NE(regularInputFileProblem("/dev/zero").find("not a regular file"), std::string::npos);
  EXPECT_TRUE(openRegularInputFile(dir / "link.csv").is_open());
  for (const auto& other : {dir / "fifo", dir, dir / "missing.csv", std::filesystem::path("/dev/zero")})
    EXPECT_FALSE(openRegularInputFile(other)) << other;  // returns at once: the FIFO is never opened
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace stylet
