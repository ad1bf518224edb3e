#include "apps/io/run_folder.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace stylet {
namespace {

namespace fs = std::filesystem;

fs::path emptyFolder(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("stylet_run_folder_test_" + name);
  fs::remove_all(dir);
  return dir;
}

// flock belongs to the open file, so two claims in one process meet as two processes' would.
TEST(RunFolder, AnExclusiveClaimRefusesEveryOtherAndSharedClaimsShare) {
  const fs::path dir = emptyFolder("claims");
  {
    const RunFolder alone(dir);
    EXPECT_TRUE(runFolderIsLocked(dir));
    EXPECT_THROW(RunFolder second(dir), RunFolderError);
    EXPECT_THROW(RunFolder shared(dir, FolderClaim::shared), RunFolderError);
  }
  EXPECT_FALSE(runFolderIsLocked(dir));
  {
    const RunFolder first(dir, FolderClaim::shared);
    {
      const RunFolder second(dir, FolderClaim::shared);
      EXPECT_THROW(RunFolder alone(dir), RunFolderError);
    }
    // The second's end leaves the first's claim standing.
    EXPECT_TRUE(runFolderIsLocked(dir));
    EXPECT_THROW(RunFolder alone(dir), RunFolderError);
  }
  EXPECT_FALSE(runFolderIsLocked(dir));
  EXPECT_NO_THROW(RunFolder alone(dir));
}

TEST(RunFolder, OnlyAnExclusiveClaimRemovesTheEarlierRunsResults) {
  const fs::path dir = emptyFolder("results");
  fs::create_directories(dir);
  std::ofstream(dir / "summary.json") << "{}";
  std::ofstream(dir / "notes.txt") << "mine";
  { const RunFolder shared(dir, FolderClaim::shared); }
  EXPECT_TRUE(fs::exists(dir / "summary.json"));
  { const RunFolder alone(dir); }
  EXPECT_FALSE(fs::exists(dir / "summary.json"));
  EXPECT_TRUE(fs::exists(dir / "notes.txt"));
}

TEST(RunFolder, AFileInTheWayIsNamed) {
  const fs::path file = emptyFolder("file");
  std::ofstream(file) << "x";
  try {
    RunFolder folder(file);
    FAIL() << "a file was taken for a folder";
  } catch (const RunFolderError& e) {
    EXPECT_NE(std::string(e.what()).find("exists and is not a folder"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace stylet
