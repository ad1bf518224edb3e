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
  { const RunFolder first(dir); }  // a run that claimed the folder and wrote its summary
  {
    const RunFolder writing(dir);
    std::ofstream(dir / "summary.json") << "{}";
  }
  std::ofstream(dir / "notes.txt") << "mine";
  { const RunFolder shared(dir, FolderClaim::shared); }
  EXPECT_TRUE(fs::exists(dir / "summary.json"));
  { const RunFolder keeping(dir, FolderClaim::exclusive_keeping_files); }
  EXPECT_TRUE(fs::exists(dir / "summary.json"));
  {
    const RunFolder alone(dir);
    EXPECT_TRUE(alone.removedEarlier("summary.json"));
  }
  EXPECT_FALSE(fs::exists(dir / "summary.json"));
  EXPECT_TRUE(fs::exists(dir / "notes.txt"));
}

// What commands add to a run's folder after the run (`stylet video`'s video.mp4, the emulator's log that
// scripts/run_on_emulator.sh copies in) belongs to the run: the next run into the folder replaces it.
TEST(RunFolder, FilesAddedToARunsFolderAfterTheRunAreTheRunsToReplace) {
  const fs::path dir = emptyFolder("added_after");
  { const RunFolder run(dir); }
  std::ofstream(dir / "emulator.csv") << "time_s\n";
  std::ofstream(dir / "video.mp4") << "frames";
  {
    const RunFolder again(dir);
    EXPECT_TRUE(again.removedEarlier("emulator.csv"));
    EXPECT_TRUE(again.removedEarlier("video.mp4"));
  }
  EXPECT_FALSE(fs::exists(dir / "emulator.csv"));
}

TEST(RunFolder, AResultNamedFileNoRunWroteRefusesTheFolderAndNothingIsRemoved) {
  const fs::path dir = emptyFolder("foreign");
  fs::create_directories(dir);
  for (const char* name : {"log.csv", "summary.json", "calibration.yaml", "events.log"})
    std::ofstream(dir / name) << "the user's";
  try {
    RunFolder folder(dir);
    FAIL() << "the user's files were taken for an earlier run's";
  } catch (const RunFolderError& e) {
    EXPECT_NE(std::string(e.what()).find("was not written by a stylet run"), std::string::npos) << e.what();
  }
  for (const char* name : {"log.csv", "summary.json", "calibration.yaml", "events.log"})
    EXPECT_TRUE(fs::exists(dir / name)) << name;
  EXPECT_FALSE(fs::exists(dir / ".stylet.lock"));
  EXPECT_FALSE(runFolderIsLocked(dir));
  // A record edited to name a file that is no result's cannot make a claim remove it.
  std::ofstream(dir / kWrittenFilesRecordName) << "notes.txt\n../outside\n";
  std::ofstream(dir / "notes.txt") << "mine";
  EXPECT_THROW(RunFolder folder(dir), RunFolderError);
  EXPECT_TRUE(fs::exists(dir / "notes.txt"));
}

TEST(RunFolder, AnInputInsideTheFolderIsNeverRemoved) {
  const fs::path dir = emptyFolder("input");
  {
    const RunFolder run(dir);
    std::ofstream(dir / "scenario.resolved.yaml") << "name: x\n";
  }
  const fs::path input = dir / "scenario.resolved.yaml";
  try {
    RunFolder folder(dir, FolderClaim::exclusive, {fs::path("/no/such/input"), dir / "." / input.filename()});
    FAIL() << "the input was to be removed";
  } catch (const RunFolderError& e) {
    EXPECT_NE(std::string(e.what()).find("is an input of this command"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::exists(input));
  EXPECT_NO_THROW(RunFolder folder(dir));  // without it among the inputs, it is the earlier run's
  EXPECT_FALSE(fs::exists(input));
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
