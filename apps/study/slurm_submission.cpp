#include "apps/study/slurm_submission.hpp"

#include <unistd.h>

#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "apps/exit_codes.hpp"
#include "apps/io/child_process.hpp"
#include "apps/io/helper_program.hpp"
#include "apps/study/study_check.hpp"
#include "apps/study/study_folder.hpp"
#include "apps/study/study_status.hpp"
#include "common/checked_output.hpp"
#include "common/regular_input_file.hpp"

namespace stylet {
namespace {

// Slurm's default MaxArraySize is 1001 (indices 0 to 1000).
constexpr std::uint64_t kDefaultMaxTasks = 1000;

// A word for a POSIX shell, quoted whole.
std::string shellWord(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string lastLines(const std::filesystem::path& file, std::size_t count) {
  std::ifstream in = openRegularInputFile(file);
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) lines.push_back(line);
  std::string text;
  for (std::size_t i = lines.size() > count ? lines.size() - count : 0; i < lines.size(); ++i)
    text += "  " + lines[i] + "\n";
  return text;
}

// The job id `sbatch --parsable` printed ("ID" or "ID;cluster"), or nothing.
std::optional<std::string> parsableJobId(const std::filesystem::path& log) {
  std::ifstream in = openRegularInputFile(log);
  std::string line;
  while (std::getline(in, line)) {
    const std::string id = line.substr(0, line.find(';'));
    if (!id.empty() && id.find_first_not_of("0123456789") == std::string::npos) return id;
  }
  return std::nullopt;
}

}  // namespace

std::vector<SlurmJobRecord> readSlurmJobs(const std::filesystem::path& study_dir) {
  const std::filesystem::path file = study_dir / "slurm" / "jobs.txt";
  std::vector<SlurmJobRecord> jobs;
  std::ifstream in = openRegularInputFile(file);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    std::istringstream fields(line);
    SlurmJobRecord job;
    fields >> job.job_id >> job.script >> job.tasks;
    if (job.job_id.empty() || job.job_id.find_first_not_of("0123456789") != std::string::npos ||
        job.script.empty())
      throw StudyFolderError(file.string() + ":" + std::to_string(number) +
                             ": not a job record (JOB_ID SCRIPT TASKS)");
    jobs.push_back(job);
  }
  return jobs;
}

std::string slurmArrayList(const std::vector<std::uint64_t>& indices) {
  std::string list;
  for (std::size_t i = 0; i < indices.size();) {
    std::size_t j = i;
    while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1) ++j;
    list += (list.empty() ? "" : ",") + std::to_string(indices[i]);
    if (j > i) list += "-" + std::to_string(indices[j]);
    i = j + 1;
  }
  return list;
}

namespace {

// Submits `plan` into `dir` after the jobs `after` (afterok), its used studies first; sets `job` to the
// array's id, or leaves it empty when every run has its result. Returns the exit code.
int submitStudy(const StudyPlan& plan, const std::filesystem::path& dir, const SlurmSubmitOptions& o,
                std::optional<std::string>& job) {
  const StudyDefinition& study = plan.study();
  std::string after;  // the used studies' arrays this one waits for
  for (std::size_t u = 0; u < study.uses.size(); ++u) {
    std::optional<std::string> used_job;
    if (const int code = submitStudy(plan.used(u), dir / "uses" / study.uses[u].name, o, used_job);
        code != kExitOk)
      return code;
    if (used_job) after += ":" + *used_job;
  }
  const std::uint64_t runs = plan.size();
  const std::uint64_t per_task =
      o.runs_per_task > 0 ? o.runs_per_task : (runs + kDefaultMaxTasks - 1) / kDefaultMaxTasks;
  const std::uint64_t tasks = (runs + per_task - 1) / per_task;
  std::vector<std::uint64_t> shards;
  try {
    { const StudyFolder folder(dir, plan, FolderClaim::shared); }  // records the study, or refuses another
    shards = incompleteShards(readStudyStatus(dir), tasks);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (shards.empty()) {
    std::cout << "study " << study.name << ": every run in " << dir.string()
              << " has its result; nothing to submit\n";
    return kExitOk;
  }
  std::size_t submission = 1;
  std::filesystem::path script;
  try {
    submission = readSlurmJobs(dir).size() + 1;
    std::filesystem::create_directories(dir / "slurm");
    script = dir / "slurm" / ("submit-" + std::to_string(submission) + ".sbatch");
    CheckedFile file(script);
    file << "#!/bin/bash\n"
         << "# Written by `stylet study submit`: array task I runs shard I of " << tasks << " of study "
         << shellWord(study.name) << " (" << runs << " runs, about " << per_task << " per task).\n"
         << "exec " << shellWord(thisExecutable().string()) << " study run "
         << shellWord(std::filesystem::absolute(study.file).string()) << " --out " << shellWord(dir.string())
         << " --shard \"${SLURM_ARRAY_TASK_ID}/" << tasks << "\" -j " << o.cpus_per_task << "\n";
    file.close();
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  }
  // Every option on sbatch's command line (an argument vector: paths and names are never parsed).
  const std::string array =
      slurmArrayList(shards) + (o.max_parallel > 0 ? "%" + std::to_string(o.max_parallel) : "");
  std::vector<std::string> argv = {o.sbatch,
                                   "--parsable",
                                   "--job-name=stylet-" + study.name,
                                   "--array=" + array,
                                   "--cpus-per-task=" + std::to_string(o.cpus_per_task),
                                   "--output=" + (dir / "slurm" / "task-%A_%a.log").string(),
                                   "--chdir=" + std::filesystem::current_path().string()};
  if (!after.empty()) argv.push_back("--dependency=afterok" + after);  // every used run has its result first
  if (!o.partition.empty()) argv.push_back("--partition=" + o.partition);
  if (!o.time_limit.empty()) argv.push_back("--time=" + o.time_limit);
  argv.push_back(script.string());
  const std::filesystem::path log = dir / "slurm" / ("submit-" + std::to_string(submission) + ".log");
  const HelperResult r = runHelperProgram(argv, std::filesystem::current_path(), log);
  job = r.ok ? parsableJobId(log) : std::nullopt;
  if (!job) {
    std::cerr << "error: sbatch did not take the job array" << (r.ok ? "" : " (" + r.problem + ")") << ":\n"
              << lastLines(log, 5);
    return kExitRunStopped;
  }
  try {
    std::ofstream jobs(dir / "slurm" / "jobs.txt", std::ios::app);
    jobs << *job << " " << script.filename().string() << " " << slurmArrayList(shards) << "\n";
    if (!jobs.flush()) throw OutputError((dir / "slurm" / "jobs.txt").string() + ": cannot be written");
  } catch (const std::exception& e) {
    std::cerr << "error: job " << *job << " was submitted but cannot be recorded: " << e.what() << "\n";
    return kExitRunStopped;
  }
  std::cout << "study " << study.name << ": submitted job " << *job << ", " << shards.size() << " of "
            << tasks << " array task(s) (" << runs << " runs, about " << per_task << " per task)"
            << (after.empty() ? "" : ", after job(s) " + after.substr(1)) << " into " << dir.string()
            << "\n  stylet study status " << shellWord(dir.string()) << "\n";
  return kExitOk;
}

}  // namespace

int runStudySubmitCommand(const SlurmSubmitOptions& o) {
  const std::optional<StudyPlan> plan = checkedStudyPlan(o.study_file);
  if (!plan) return kExitBadInput;
  const std::filesystem::path dir = std::filesystem::absolute(
      o.out_dir.empty() ? std::filesystem::path("results/studies") / plan->study().name
                        : std::filesystem::path(o.out_dir));
  std::optional<std::string> job;
  return submitStudy(*plan, dir, o, job);
}

}  // namespace stylet
