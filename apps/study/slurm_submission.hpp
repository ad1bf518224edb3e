#pragma once
/// @file
/// `stylet study submit STUDY --slurm`: the study as a Slurm job array. Array task I runs shard I of N
/// (`stylet study run STUDY --shard I/N`), a chunk of runs-per-task runs; `%K` keeps at most K tasks running.
/// Only the shards that hold a run without a result are submitted, so submitting again runs what is missing.
/// The study folder (on a file system the nodes share) is the only coordination; the job ids go into
/// DIR/slurm/jobs.txt for `study status`.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace stylet {

struct SlurmSubmitOptions {
  std::string study_file;
  std::string out_dir;              ///< empty: results/studies/NAME
  std::string partition;            ///< empty: the cluster's default
  std::string time_limit;           ///< per task, as sbatch --time takes it; empty: the partition's default
  int max_parallel = 0;             ///< tasks running at once (%K); 0: as many as Slurm gives
  std::uint64_t runs_per_task = 0;  ///< 0: enough that the array has at most 1000 tasks
  int cpus_per_task = 1;            ///< each task runs this many runs at once (-j)
  std::string sbatch = "sbatch";
};

/// A job `study submit` recorded.
struct SlurmJobRecord {
  std::string job_id, script, tasks;
};

/// DIR/slurm/jobs.txt, oldest first (none: no file). Throws StudyFolderError for a line that is not a record.
std::vector<SlurmJobRecord> readSlurmJobs(const std::filesystem::path& study_dir);

/// "0-9,12,15-20": Slurm's array syntax for ascending indices.
std::string slurmArrayList(const std::vector<std::uint64_t>& indices);

/// Exit 0 submitted (or nothing left to run), 1 sbatch failed (its message printed), 2 bad input.
int runStudySubmitCommand(const SlurmSubmitOptions& options);

}  // namespace stylet
