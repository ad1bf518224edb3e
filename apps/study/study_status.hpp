#pragma once
/// @file
/// Where a study folder stands, from the folder alone (no database): each run's row and claim, plus the
/// Slurm jobs `study submit` recorded, asked of squeue. `stylet study status DIR`.

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace stylet {

struct StudyStatus {
  std::string study;
  std::uint64_t runs = 0;
  std::map<std::string, std::uint64_t> results;   ///< finished, stopped, failed: counts
  std::map<std::string, std::uint64_t> to_rerun;  ///< crashed, timeout, bad_input, ...: counts
  std::uint64_t running = 0, not_run = 0;
  std::vector<bool> has_result;  ///< per run index

  std::uint64_t resultCount() const;
};

/// Reads DIR (study.json and every run's folder). Throws StudyFolderError.
StudyStatus readStudyStatus(const std::filesystem::path& study_dir);

/// The shards of `count` (shardRange) that hold a run without a result.
std::vector<std::uint64_t> incompleteShards(const StudyStatus& status, std::uint64_t count);

/// The command: prints the counts and the recorded Slurm jobs' tasks (squeue). Exit 0 every run has its
/// result, 3 runs are still going (running, or tasks pending or running), 1 some have no result and nothing
/// is going (run or submit the study again), 2 not a study folder.
int runStudyStatusCommand(const std::string& study_dir);

}  // namespace stylet
