#pragma once
/// @file
/// The folder a study writes: study.json (what study it holds: the fingerprint of the study file and of its
/// scenario files, and the run count), runs/ with one folder per run in shards of 1000 (a 10^5-run study does
/// not make one folder of 10^5 entries), runs.csv. A host of the whole study holds the folder alone; the
/// hosts of its shards (`--shard I/N`, a Slurm job array's tasks) share it, each run claimed by the host that
/// runs it (RunClaim). A folder that holds another study (or this one after its file or a scenario changed)
/// is refused. The folder is the only coordination: it works on a shared file system with flock (NFSv4,
/// Lustre, GPFS, BeeGFS).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/io/run_folder.hpp"
#include "apps/study/study_plan.hpp"

namespace stylet {

class StudyFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// SHA-256 over the study file's bytes and each scenario file's, in order.
std::string studyFingerprint(const StudyDefinition& study);

class StudyFolder final {
 public:
  /// Claims `dir` for `plan` (alone, or shared with the study's other shards) and records the study in
  /// study.json, or checks that the record there is of this study. Throws StudyFolderError.
  StudyFolder(const std::filesystem::path& dir, const StudyPlan& plan,
              FolderClaim claim = FolderClaim::exclusive_keeping_files);

  const std::filesystem::path& path() const { return folder_.path(); }  ///< absolute
  std::filesystem::path runDirectory(std::uint64_t index) const;
  std::filesystem::path runsTable() const { return path() / "runs.csv"; }

 private:
  RunFolder folder_;
};

/// DIR/runs/SSSS/RRRRRRR: the shard folder is index / 1000.
std::filesystem::path studyRunDirectory(const std::filesystem::path& study_dir, std::uint64_t index);

/// A run taken by the host that runs it, for as long as the claim lives (an flock on a file in its folder,
/// released by the kernel when the host dies): another host of the same study skips it.
class RunClaim final {
 public:
  /// Takes the claim, or holds none (held() false) when another host has it. Throws StudyFolderError when
  /// the folder cannot be written.
  explicit RunClaim(const std::filesystem::path& run_dir);
  ~RunClaim();
  RunClaim(RunClaim&& other) noexcept;
  RunClaim(const RunClaim&) = delete;
  RunClaim& operator=(const RunClaim&) = delete;
  RunClaim& operator=(RunClaim&&) = delete;
  bool held() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

/// Whether a host holds the run's claim right now.
bool runIsClaimed(const std::filesystem::path& run_dir);

/// A refined factor as study.json records it, for the report's convergence analysis.
struct RecordedRefinement {
  std::vector<std::string> keys, first_level;  ///< the factor's keys and its first level's value of each
  double ratio = 2.0;
  std::string group;
};

/// What study.json says of a study folder (for `study status`, `study submit` and `study report`).
struct StudyRecord {
  std::string study, study_file, fingerprint;
  std::uint64_t runs = 0;
  std::size_t state_column = 0;  ///< of a run's row (study_row.csv); 0: a folder written before 0.11
  std::vector<RecordedRefinement> refinements;
  std::vector<std::string> convergence_metrics;
  std::string paired_column;               ///< empty: no paired comparison
  std::vector<std::string> paired_levels;  ///< its two levels, in the study file's order
};
/// Reads DIR/study.json. Throws StudyFolderError naming the file.
StudyRecord readStudyRecord(const std::filesystem::path& study_dir);

/// The column of a run's row that holds its state: after run, scenario, sample, replicate, seed, the factors.
std::size_t rowStateColumn(const StudyDefinition& study);

/// The row the study host wrote into a run's folder (study_row.csv), without its line end, or none.
std::optional<std::string> readRunRow(const std::filesystem::path& run_dir);
/// The state field of a row, or empty when the row has no such column.
std::string rowState(const std::string& row, std::size_t state_column);
/// finished, stopped or failed: the run came to a result of its own (the others: crashed, timeout,
/// bad_input, no_summary, interrupted, are to be run again).
bool isRunResultState(const std::string& state);

/// The file in each run folder that holds the run's runs.csv row (written by the study host).
constexpr const char* kStudyRowFileName = "study_row.csv";
/// The log of the run's process (its standard output and error).
constexpr const char* kStudyRunLogFileName = "study_run.log";

}  // namespace stylet
