#include "apps/study/slurm_submission.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "apps/study/study_folder.hpp"

namespace stylet {
namespace {

TEST(SlurmSubmission, ArrayListsJoinRunsOfIndicesIntoRanges) {
  EXPECT_EQ(slurmArrayList({}), "");
  EXPECT_EQ(slurmArrayList({4}), "4");
  EXPECT_EQ(slurmArrayList({0, 1, 2, 3}), "0-3");
  EXPECT_EQ(slurmArrayList({0, 1, 2, 5, 7, 8, 12}), "0-2,5,7-8,12");
}

TEST(SlurmSubmission, TheJobRecordIsReadBackAndABrokenLineIsNamed) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "stylet_slurm_jobs_test";
  std::filesystem::remove_all(dir);
  EXPECT_TRUE(readSlurmJobs(dir).empty());  // never submitted
  std::filesystem::create_directories(dir / "slurm");
  std::ofstream(dir / "slurm/jobs.txt") << "17 submit-1.sbatch 0-9\n\n21 submit-2.sbatch 3,5\n";
  const std::vector<SlurmJobRecord> jobs = readSlurmJobs(dir);
  ASSERT_EQ(jobs.size(), 2u);
  EXPECT_EQ(jobs[1].job_id, "21");
  EXPECT_EQ(jobs[1].tasks, "3,5");
  std::ofstream(dir / "slurm/jobs.txt", std::ios::app) << "x17 submit-3.sbatch 1\n";
  try {
    readSlurmJobs(dir);
    FAIL() << "a broken record was read";
  } catch (const StudyFolderError& e) {
    EXPECT_NE(std::string(e.what()).find("jobs.txt:4: not a job record"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace stylet
