#include "apps/study/study_runner.hpp"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <list>
#include <optional>
#include <thread>

#include "apps/exit_codes.hpp"
#include "apps/io/child_process.hpp"
#include "apps/io/interruption.hpp"
#include "apps/io/run_folder.hpp"
#include "apps/study/run_outcome.hpp"
#include "apps/study/runs_table.hpp"
#include "apps/study/study_check.hpp"
#include "apps/study/study_folder.hpp"
#include "apps/study/tip_path_metrics.hpp"
#include "apps/video/run_log.hpp"
#include "common/checked_output.hpp"
#include "common/csv_field.hpp"
#include "common/regular_input_file.hpp"

namespace stylet {
namespace {

using Clock = std::chrono::steady_clock;

// A run still going this long after SIGTERM (its own safe stop) is killed.
constexpr std::chrono::seconds kTerminationGrace{10};

int coreCount() {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof(set), &set) == 0) return std::max(1, CPU_COUNT(&set));
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

// The metric paths read from a summary: the study's metrics, then each criterion's.
std::vector<std::string> pathsToRead(const StudyDefinition& study) {
  std::vector<std::string> paths = study.metrics;
  for (const auto& c : study.success) paths.push_back(c.metric);
  return paths;
}

std::string scenarioLabel(const StudyDefinition& study, std::size_t scenario) {
  // Relative to the study file: the table reads the same on every machine that holds the study.
  const std::filesystem::path base = std::filesystem::absolute(study.file).parent_path();
  return study.scenarios.at(scenario).lexically_relative(base).string();
}

std::string lastLineOf(const std::filesystem::path& file) {
  std::ifstream in = openRegularInputFile(file);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last.size() > 300 ? last.substr(0, 300) : last;
}

// The tip_path.* values among `paths`, from the run's log.csv (left empty when it cannot be read).
void fillTipPathMetrics(const std::filesystem::path& dir, const std::vector<std::string>& paths,
                        std::vector<std::optional<std::string>>& values) {
  if (std::none_of(paths.begin(), paths.end(), isTipPathMetric)) return;
  std::vector<Eigen::Vector3d> path_mm;
  try {
    for (const LoggedStep& step : readRunLog(dir / "log.csv")) path_mm.push_back(step.tip_mm);
  } catch (const std::exception&) {
    return;  // no log, or a cut one: the metrics stay empty, as a summary's missing field does
  }
  const TipPathMetrics metrics = tipPathMetrics(path_mm);
  const std::size_t prefix = std::string(kTipPathMetricPrefix).size();
  for (std::size_t i = 0; i < paths.size(); ++i) {
    if (!isTipPathMetric(paths[i])) continue;
    if (const std::optional<double> value = metrics.byName(paths[i].substr(prefix)))
      values[i] = roundTripText(*value);
  }
}

// What the run came to, from its exit status and its own summary.
RunOutcome outcomeOf(const StudyDefinition& study, const std::filesystem::path& dir,
                     std::optional<int> status, bool timed_out) {
  RunOutcome o;
  const std::vector<std::string> paths = pathsToRead(study);
  const std::optional<SummaryFields> fields = readSummaryFields(dir, paths);
  std::vector<std::optional<std::string>> values(paths.size());
  if (fields) values = fields->values;
  fillTipPathMetrics(dir, paths, values);
  const int code = status && WIFEXITED(*status) ? WEXITSTATUS(*status) : -1;
  if (timed_out) {
    o.state = "timeout";
    o.reason = "still running after run_timeout_s = " + roundTripText(study.run_timeout_s) + " s";
  } else if (code == kExitBadInput) {
    o.state = "bad_input";
    o.reason = lastLineOf(dir / kStudyRunLogFileName);
  } else if (code == 130 || code == 143) {
    o.state = "interrupted";
    o.reason = code == 130 ? "interrupted by SIGINT" : "interrupted by SIGTERM";
  } else if ((code == kExitOk || code == kExitRunStopped) && fields && !fields->state.empty() &&
             fields->state != "running") {
    o.state = fields->state;
    o.reason = fields->stop_reason;
  } else {
    o.state = fields ? "crashed" : "no_summary";
    o.reason = "stylet run " + (status ? waitStatusText(*status) : std::string("could not be waited for")) +
               "; see " + (dir / kStudyRunLogFileName).string();
  }
  o.metrics.assign(values.begin(), values.begin() + static_cast<long>(study.metrics.size()));
  const std::vector<std::optional<std::string>> criteria(
      values.begin() + static_cast<long>(study.metrics.size()), values.end());
  const bool ran = isRunResultState(o.state);
  o.success = ran && meetsCriteria(study.success, o.state, criteria);
  return o;
}

std::string rowText(const StudyDefinition& study, const PlannedRun& run, const RunOutcome& o) {
  std::string row = std::to_string(run.index) + "," + csvField(scenarioLabel(study, run.scenario)) + "," +
                    std::to_string(run.sample) + "," + std::to_string(run.replicate) + "," +
                    std::to_string(run.seed);
  for (const auto& value : run.factor_values) row += "," + csvField(value);
  row += "," + o.state + "," + (o.success ? "true" : "false");
  for (const auto& m : o.metrics) row += "," + csvField(m.value_or(""));
  row += "," + csvField(o.reason) + "\n";
  return row;
}

void writeRowFile(const std::filesystem::path& dir, const std::string& row) {
  const std::filesystem::path temporary = dir / (std::string(kStudyRowFileName) + ".tmp");
  CheckedFile file(temporary);
  file << row;
  file.close();
  std::filesystem::rename(temporary, dir / kStudyRowFileName);
}

// The row a run that came to a result left (finished, stopped or failed: what the scenario does with these
// values), or none (to be run): its summary and its row must say the same (a run that finished just as it
// was interrupted has a summary that says finished and a row that says interrupted).
std::optional<std::string> finishedRow(const StudyDefinition& study, const std::filesystem::path& dir) {
  const std::optional<SummaryFields> fields = readSummaryFields(dir, {});
  if (!fields || !isRunResultState(fields->state)) return std::nullopt;
  const std::optional<std::string> row = readRunRow(dir);
  if (!row || rowState(*row, rowStateColumn(study)) != fields->state) return std::nullopt;
  return *row + "\n";
}

// A run of a host that was killed gets SIGTERM from the kernel (ChildProcess) and stops; until its process
// has ended it still holds its folder's lock. Waits (at most `limit`) for the lock to be free.
void waitForFolderLock(const std::filesystem::path& dir, std::chrono::seconds limit) {
  const auto deadline = Clock::now() + limit;
  while (Clock::now() < deadline && runFolderIsLocked(dir))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
}

// Held while runs.csv is rebuilt: hosts of shards that end together take turns, so the last to write has
// read every row written before it began.
class TableLock final {
 public:
  explicit TableLock(const std::filesystem::path& study_dir)
      : fd_(open((study_dir / ".stylet-runs-table.lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644)) {
    if (fd_ < 0 || flock(fd_, LOCK_EX) != 0)
      throw OutputError((study_dir / ".stylet-runs-table.lock").string() + ": cannot be locked");
  }
  ~TableLock() { close(fd_); }
  TableLock(const TableLock&) = delete;
  TableLock& operator=(const TableLock&) = delete;

 private:
  int fd_;
};

// runs.csv from every run folder's row, in run order, replaced whole (a reader never sees half a table).
void writeRunsTable(const StudyPlan& plan, const StudyFolder& folder) {
  const TableLock lock(folder.path());
  const std::filesystem::path temporary =
      folder.runsTable().string() + "." + std::to_string(static_cast<long>(getpid())) + ".tmp";
  {
    CheckedFile table(temporary);
    table << runsTableHeader(plan.study());
    for (std::uint64_t i = 0; i < plan.size(); ++i) {
      std::ifstream in = openRegularInputFile(folder.runDirectory(i) / kStudyRowFileName);
      std::string row;
      if (in && std::getline(in, row) && !row.empty()) table << row << '\n';
      if (i % 4096 == 4095) table.flush();
    }
    table.close();
  }
  std::filesystem::rename(temporary, folder.runsTable());
}

std::string durationText(double seconds) {
  if (!(seconds >= 0) || seconds > 1e7) return "-";
  const long s = static_cast<long>(seconds + 0.5);
  char buffer[32];
  if (s >= 3600) {
    std::snprintf(buffer, sizeof(buffer), "%ldh%02ldm", s / 3600, (s / 60) % 60);
  } else if (s >= 60) {
    std::snprintf(buffer, sizeof(buffer), "%ldm%02lds", s / 60, s % 60);
  } else {
    std::snprintf(buffer, sizeof(buffer), "%lds", s);
  }
  return buffer;
}

class Progress {
 public:
  Progress(std::uint64_t total, std::uint64_t skipped, bool bar)
      : total_(total), done_(skipped), skipped_(skipped), bar_(bar), start_(Clock::now()) {}
  void ended(const PlannedRun& run, const RunOutcome& o) {
    ++done_;
    if (!o.success) ++unsuccessful_;
    if (!isRunResultState(o.state)) ++failed_;
    if (!bar_) {
      std::fprintf(stderr, "run %llu %s%s  [%llu/%llu done, %llu failed]\n",
                   static_cast<unsigned long long>(run.index), o.state.c_str(),
                   o.reason.empty() ? "" : (": " + o.reason).c_str(), static_cast<unsigned long long>(done_),
                   static_cast<unsigned long long>(total_), static_cast<unsigned long long>(failed_));
    }
    draw(false);
  }
  void draw(bool force) {
    if (!bar_) return;
    const auto now = Clock::now();
    if (!force && now - last_draw_ < std::chrono::milliseconds(200)) return;
    last_draw_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double rate = elapsed > 0 ? static_cast<double>(done_ - skipped_) / elapsed : 0.0;
    const double eta = rate > 0 ? static_cast<double>(total_ - done_) / rate : -1.0;
    constexpr int kWidth = 30;
    const int filled =
        total_ ? static_cast<int>(kWidth * static_cast<double>(done_) / static_cast<double>(total_)) : kWidth;
    std::fprintf(stderr, "\r[%s%s] %llu/%llu runs  %llu failed  %llu unsuccessful  %.2f runs/s  ETA %s   ",
                 std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(kWidth - filled), '.').c_str(),
                 static_cast<unsigned long long>(done_), static_cast<unsigned long long>(total_),
                 static_cast<unsigned long long>(failed_), static_cast<unsigned long long>(unsuccessful_),
                 rate, durationText(eta).c_str());
    std::fflush(stderr);
  }
  void finish() {
    if (bar_) std::fprintf(stderr, "\n");
  }
  std::uint64_t failed() const { return failed_; }

 private:
  std::uint64_t total_, done_, skipped_, failed_ = 0, unsuccessful_ = 0;
  bool bar_;
  Clock::time_point start_, last_draw_{};
};

struct ActiveRun {
  PlannedRun run;
  std::filesystem::path dir;
  RunClaim claim;
  ChildProcess child;
  Clock::time_point started;
  std::optional<Clock::time_point> terminated;  ///< when SIGTERM or SIGINT was sent
  bool timed_out = false;
};

bool studyIsComplete(const StudyPlan& plan, const std::filesystem::path& dir) {
  for (std::uint64_t i = 0; i < plan.size(); ++i)
    if (!finishedRow(plan.study(), studyRunDirectory(dir, i))) return false;
  return true;
}

// The studies this one uses, each into DIR/uses/NAME, before its own runs: their files are its values. A
// shard's host does not run them (its shards' hosts would race); they must be complete.
int runUsedStudies(const StudyPlan& plan, const StudyFolder& folder, const StudyRunOptions& options) {
  const StudyDefinition& study = plan.study();
  for (std::size_t u = 0; u < study.uses.size(); ++u) {
    const std::filesystem::path dir = folder.path() / "uses" / study.uses[u].name;
    if (options.shard_count > 1) {
      if (studyIsComplete(plan.used(u), dir)) continue;
      std::cerr << "error: study " << study.name << " uses " << study.uses[u].name
                << ", which is not complete in " << dir.string()
                << ": run it first (study run without --shard, or study submit)\n";
      return kExitRunStopped;
    }
    StudyRunOptions used = options;
    used.out_dir = dir;
    if (const int code = runStudy(plan.used(u), used); code != kExitOk) {
      std::cerr << "study " << study.name << ": the study it uses, " << study.uses[u].name
                << ", did not complete (exit " << code << "); its runs wait for it\n";
      return code;
    }
  }
  return kExitOk;
}

}  // namespace

std::string runsTableHeader(const StudyDefinition& study) {
  std::string header = "run,scenario,sample,replicate,seed";
  for (const auto& key : study.factorKeys()) header += "," + csvField(key);
  header += ",state,success";
  for (const auto& m : study.metrics) header += "," + csvField(m);
  return header + ",reason\n";
}

int runStudy(const StudyPlan& plan, const StudyRunOptions& options) {
  const StudyDefinition& study = plan.study();
  const bool sharded = options.shard_count > 1;
  RunRange range;
  try {
    range = shardRange(plan.size(), options.shard_index, options.shard_count);
  } catch (const std::invalid_argument&) {
    std::cerr << "error: --shard " << options.shard_index << "/" << options.shard_count << ": the study has "
              << plan.size() << " runs; a shard I/N needs 0 <= I < N <= " << plan.size() << "\n";
    return kExitBadInput;
  }
  std::optional<StudyFolder> folder;
  try {
    folder.emplace(options.out_dir, plan,
                   sharded ? FolderClaim::shared : FolderClaim::exclusive_keeping_files);
  } catch (const StudyFolderError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  }
  const std::filesystem::path program =
      options.stylet_program.empty() ? thisExecutable() : options.stylet_program;
  const std::size_t jobs = static_cast<std::size_t>(options.jobs > 0 ? options.jobs : coreCount());
  installInterruptionHandlers();
  std::vector<std::string> commands;  // run or calibrate, per scenario
  try {
    for (std::size_t i = 0; i < study.scenarios.size(); ++i)
      commands.push_back(studyScenarioCommand(plan, i));
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (const int code = runUsedStudies(plan, *folder, options); code != kExitOk) return code;

  // The runs a stopped study already finished keep their rows; the table starts with them.
  std::uint64_t skipped = 0;
  std::optional<CheckedFile> table;
  const std::string shard_name =
      "shard-" + std::to_string(options.shard_index) + "-of-" + std::to_string(options.shard_count);
  try {
    std::filesystem::path streamed = folder->runsTable();
    if (sharded) {
      std::filesystem::create_directories(folder->path() / "shards");
      streamed = folder->path() / "shards" / (shard_name + ".csv");
    }
    table.emplace(streamed);
    *table << runsTableHeader(study);
    for (std::uint64_t i = range.begin; i < range.end; ++i) {
      if (const auto row = finishedRow(study, folder->runDirectory(i))) {
        *table << *row;
        ++skipped;
      }
    }
    table->flush();
  } catch (const OutputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  }
  std::cerr << "study " << study.name << ": " << plan.size() << " runs";
  if (sharded)
    std::cerr << "; shard " << options.shard_index << "/" << options.shard_count << ": runs " << range.begin
              << " to " << range.end - 1;
  if (skipped) std::cerr << ", " << skipped << " already finished";
  std::cerr << ", " << jobs << " at a time, into " << folder->path().string() << "\n";

  Progress progress(range.size(), skipped, options.progress_bar);
  std::list<ActiveRun> active;
  std::uint64_t next = range.begin, elsewhere = 0;
  bool output_failed = false;
  const auto timeout = std::chrono::duration<double>(study.run_timeout_s);
  while (true) {
    // Start runs while there is room and no stop was asked for.
    while (!interruptionRequested() && !output_failed && active.size() < jobs && next < range.end) {
      const std::uint64_t index = next++;
      const std::filesystem::path dir = folder->runDirectory(index);
      std::error_code ec;
      std::filesystem::create_directories(dir, ec);
      std::optional<RunClaim> claim;
      try {
        claim.emplace(dir);
      } catch (const StudyFolderError& e) {
        std::cerr << "error: " << e.what() << "\n";
        output_failed = true;
        break;
      }
      if (!claim->held()) {  // another host of this study runs it
        ++elsewhere;
        continue;
      }
      if (finishedRow(study, dir)) continue;
      PlannedRun run = plan.run(index);
      for (std::size_t at : run.study_folder_paths) {  // a used study's file, relative to this study's folder
        const std::size_t equals = run.overrides[at].find('=');
        run.overrides[at] = run.overrides[at].substr(0, equals + 1) +
                            (folder->path() / run.overrides[at].substr(equals + 1)).string();
      }
      std::vector<std::string> argv = {"stylet", commands[run.scenario],
                                       study.scenarios[run.scenario].string(), "--out", dir.string()};
      for (const auto& o : run.overrides) {
        argv.push_back("--set");
        argv.push_back(o);
      }
      waitForFolderLock(dir, kTerminationGrace * 3);
      std::filesystem::remove(dir / kStudyRowFileName, ec);
      try {
        ChildProcess child(program, argv, dir, dir / kStudyRunLogFileName);
        active.push_back(
            {std::move(run), dir, std::move(*claim), std::move(child), Clock::now(), std::nullopt, false});
      } catch (const ChildProcessError& e) {
        std::cerr << "error: " << e.what() << "\n";
        output_failed = true;
      }
    }
    if (active.empty()) break;
    bool any_ended = false;
    for (auto it = active.begin(); it != active.end();) {
      const std::optional<int> status = it->child.poll();
      const auto now = Clock::now();
      if (!status) {
        if (!it->terminated && (interruptionRequested() || now - it->started > timeout)) {
          it->timed_out = !interruptionRequested();
          it->child.signal(interruptionRequested() ? SIGINT : SIGTERM);  // the run stops safely and says so
          it->terminated = now;
        } else if (it->terminated && now - *it->terminated > kTerminationGrace) {
          it->child.signal(SIGKILL);
        }
        ++it;
        continue;
      }
      any_ended = true;
      const RunOutcome o = outcomeOf(study, it->dir, status, it->timed_out);
      const std::string row = rowText(study, it->run, o);
      try {
        writeRowFile(it->dir, row);
        *table << row;
        table->flush();
      } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        output_failed = true;
      }
      progress.ended(it->run, o);
      it = active.erase(it);
    }
    if (!any_ended) {
      progress.draw(false);
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
  progress.finish();
  try {
    table->close();
    writeRunsTable(plan, *folder);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitRunStopped;
  }
  if (interruptionRequested()) {
    std::cerr << "study " << study.name << ": " << interruptionText() << "; run it again to finish it\n";
    return interruptionExitCode();
  }
  if (output_failed) return kExitRunStopped;
  if (elsewhere)
    std::cerr << "study " << study.name << ": " << elsewhere << " run(s) were being run by another host\n";
  std::cerr << "study " << study.name << ": results in " << folder->runsTable().string() << "\n";
  return progress.failed() ? kExitRunStopped : kExitOk;
}

}  // namespace stylet
