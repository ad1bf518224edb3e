#include "apps/study/study_status.hpp"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "apps/exit_codes.hpp"
#include "apps/io/helper_program.hpp"
#include "apps/io/private_temporary_folder.hpp"
#include "apps/io/run_folder.hpp"
#include "apps/study/slurm_submission.hpp"
#include "apps/study/study_folder.hpp"
#include "apps/study/study_plan.hpp"
#include "common/regular_input_file.hpp"

namespace stylet {
namespace {

std::string countsText(const std::map<std::string, std::uint64_t>& counts) {
  std::string text;
  for (const auto& [state, n] : counts) text += (text.empty() ? "" : ", ") + state + " " + std::to_string(n);
  return text.empty() ? "" : " (" + text + ")";
}

// The tasks of the recorded jobs that squeue still lists, by state (PENDING, RUNNING, ...); a problem when
// squeue cannot be asked.
struct QueueState {
  std::map<std::string, std::uint64_t> tasks;
  std::string problem;
};

QueueState askSqueue(const std::vector<SlurmJobRecord>& jobs) {
  QueueState state;
  if (jobs.empty()) return state;
  std::optional<PrivateTemporaryFolder> folder;
  try {
    folder.emplace("stylet-squeue");
  } catch (const std::exception& e) {
    state.problem = e.what();
    return state;
  }
  const std::filesystem::path log = folder->path() / "squeue.log";
  for (const auto& job : jobs) {  // one at a time: squeue refuses a whole list for one id it has forgotten
    const HelperResult r =
        runHelperProgram({"squeue", "--noheader", "--array", "--jobs=" + job.job_id, "--format=%T"},
                         std::filesystem::current_path(), log);
    std::ifstream in = openRegularInputFile(log);
    std::string line;
    std::vector<std::string> lines;
    while (std::getline(in, line))
      if (!line.empty()) lines.push_back(line);
    if (!r.ok) {
      // A job squeue has forgotten (ended long ago) has no task going: that is no problem.
      const bool forgotten = !lines.empty() && lines.front().find("Invalid job id") != std::string::npos;
      if (!forgotten) {
        state.problem = r.problem + (lines.empty() ? "" : ": " + lines.front());
        break;
      }
      continue;
    }
    for (const auto& task : lines) ++state.tasks[task];
  }
  return state;
}

}  // namespace

std::uint64_t StudyStatus::resultCount() const {
  std::uint64_t n = 0;
  for (const auto& [state, count] : results) n += count;
  return n;
}

StudyStatus readStudyStatus(const std::filesystem::path& dir) {
  const StudyRecord record = readStudyRecord(dir);
  if (record.state_column == 0)
    throw StudyFolderError((dir / "study.json").string() +
                           ": written by a stylet before 0.11; run `stylet study run` on the folder once");
  StudyStatus status;
  status.study = record.study;
  status.runs = record.runs;
  status.has_result.assign(record.runs, false);
  for (std::uint64_t i = 0; i < record.runs; ++i) {
    const std::filesystem::path run_dir = studyRunDirectory(dir, i);
    const std::optional<std::string> row = readRunRow(run_dir);
    const std::string state = row ? rowState(*row, record.state_column) : "";
    if (isRunResultState(state)) {
      ++status.results[state];
      status.has_result[i] = true;
    } else if (runIsClaimed(run_dir) || runFolderIsLocked(run_dir)) {
      ++status.running;
    } else if (!state.empty()) {
      ++status.to_rerun[state];
    } else {
      ++status.not_run;
    }
  }
  return status;
}

std::vector<std::uint64_t> incompleteShards(const StudyStatus& status, std::uint64_t count) {
  std::vector<std::uint64_t> shards;
  for (std::uint64_t s = 0; s < count; ++s) {
    const RunRange range = shardRange(status.runs, s, count);
    for (std::uint64_t i = range.begin; i < range.end; ++i) {
      if (!status.has_result[i]) {
        shards.push_back(s);
        break;
      }
    }
  }
  return shards;
}

int runStudyStatusCommand(const std::string& study_dir) {
  StudyStatus status;
  std::vector<SlurmJobRecord> jobs;
  try {
    status = readStudyStatus(study_dir);
    jobs = readSlurmJobs(study_dir);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  }
  std::uint64_t to_rerun = 0;
  for (const auto& [state, n] : status.to_rerun) to_rerun += n;
  std::cout << "study " << status.study << " in " << study_dir << ": " << status.runs << " runs\n"
            << "  with a result  " << status.resultCount() << countsText(status.results) << "\n"
            << "  running        " << status.running << "\n"
            << "  to run again   " << to_rerun << countsText(status.to_rerun) << "\n"
            << "  not run        " << status.not_run << "\n";
  const QueueState queue = askSqueue(jobs);
  std::uint64_t queued = 0;
  for (const auto& [state, n] : queue.tasks) queued += n;
  if (!jobs.empty()) {
    std::cout << "slurm: job(s)";
    for (const auto& job : jobs) std::cout << " " << job.job_id;
    if (!queue.problem.empty())
      std::cout << ": squeue cannot be asked (" << queue.problem << ")\n";
    else
      std::cout << ": " << (queued ? std::to_string(queued) + " task(s) in the queue" : "none in the queue")
                << countsText(queue.tasks) << "\n";
  }
  if (status.resultCount() == status.runs) return kExitOk;
  return status.running > 0 || queued > 0 ? 3 : kExitRunStopped;
}

}  // namespace stylet
