// `stylet study`: studies whose table does not depend on -j, order or interruptions, that resume, that lose
// one run (not the study) to a crashing or hung run, and bad study files refused before anything runs.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "tests/cli_helpers.hpp"

namespace {

namespace fs = std::filesystem;

using ::stylet::test::Result;
using ::stylet::test::runStylet;

std::string slurp(const fs::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A folder holding `study` (as study.yaml) and a short closed loop of the paper's geometric model.
fs::path studyDir(const std::string& name, const std::string& study) {
  const fs::path dir = ::stylet::test::freshDir("study_" + name, true);
  std::ofstream(dir / "loop.yaml") << slurp(fs::path(STYLET_SOURCE_DIR) /
                                            "scenarios/paper/fixed_target_1.yaml")
                                   << "\n";
  std::ofstream(dir / "study.yaml") << study;
  return dir;
}

// 2 horizons x 4 noise levels x 2 replicates on 30-step runs: 16 runs of a few tens of ms each.
const std::string kNoiseStudy = R"(format: stylet-study/1
scenarios: [loop.yaml]
set: {steps: 30, sensor.type: gaussian}
factors:
  - {key: controller.horizon, values: [3, 5]}
  - {key: sensor.position_noise_std_mm, distribution: log_uniform, low: 0.01, high: 0.5}
sampling: {method: latin_hypercube, samples: 4}
replicates: {count: 2, seed_keys: [sensor.seed]}
success: {final_error_mm: {at_most: 150}}
)";

std::size_t lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

TEST(Study, TheTableIsTheSameWhateverTheNumberOfJobs) {
  const fs::path dir = studyDir("jobs", kNoiseStudy);
  const Result one =
      runStylet("study run " + (dir / "study.yaml").string() + " -j 1 --out " + (dir / "j1").string());
  ASSERT_EQ(one.exit_code, 0) << one.output;
  const Result two =
      runStylet("study run " + (dir / "study.yaml").string() + " -j 2 --out " + (dir / "j2").string());
  ASSERT_EQ(two.exit_code, 0) << two.output;
  const std::string table = slurp(dir / "j1/runs.csv");
  EXPECT_EQ(lines(table), 17u) << table;
  EXPECT_EQ(table, slurp(dir / "j2/runs.csv"));
  EXPECT_NE(
      table.find("run,scenario,sample,replicate,seed,controller.horizon,sensor.position_noise_std_mm,state,"
                 "success,final_error_mm"),
      std::string::npos)
      << table;
  EXPECT_NE(table.find(",finished,true,"), std::string::npos);
  // The report: all runs, then each level of the grid factor and quintiles of the drawn one.
  const Result report = runStylet("study report " + (dir / "j1").string() + " --no-plots");
  ASSERT_EQ(report.exit_code, 0) << report.output;
  const std::string summary = slurp(dir / "j1/study_summary.csv");
  EXPECT_NE(summary.find("\nall,all,16,16,1,"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\ncontroller.horizon,3,8,"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\ncontroller.horizon,5,8,"), std::string::npos) << summary;
  EXPECT_EQ(runStylet("study report " + dir.string()).exit_code, 2);  // not a study folder
  // Sharded run folders, each with its resolved scenario carrying the run's values.
  const std::string resolved = slurp(dir / "j2/runs/0000/0000015/scenario.resolved.yaml");
  EXPECT_NE(resolved.find("horizon: 5"), std::string::npos) << resolved;
}

// Starts `stylet study run DIR/study.yaml -j 2 --out DIR/OUT`, waits until its runs.csv holds `lines_wanted`
// lines (at most a minute), sends `signal` and returns the host's wait status.
int signalStudyHost(const fs::path& dir, const std::string& out_name, std::size_t lines_wanted, int signal) {
  const pid_t host = fork();
  if (host == 0) {
    const std::string out = (dir / out_name).string(), study = (dir / "study.yaml").string();
    execl(STYLET_BINARY, "stylet", "study", "run", study.c_str(), "-j", "2", "--out", out.c_str(), nullptr);
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline &&
         lines(slurp(dir / out_name / "runs.csv")) < lines_wanted)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  kill(host, signal);
  int status = 0;
  waitpid(host, &status, 0);
  return status;
}

TEST(Study, KilledAndStartedAgainItFinishesWithTheUninterruptedTable) {
  const fs::path dir = studyDir("resume", kNoiseStudy);
  const Result whole =
      runStylet("study run " + (dir / "study.yaml").string() + " -j 2 --out " + (dir / "whole").string());
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  // SIGKILL of the host once a few runs have finished: no chance to tidy up.
  signalStudyHost(dir, "cut", 5, SIGKILL);
  const std::size_t rows_when_killed = lines(slurp(dir / "cut/runs.csv"));
  ASSERT_GE(rows_when_killed, 5u);
  ASSERT_LT(rows_when_killed, 17u) << "the study ended before it was killed; make it longer";
  const Result again =
      runStylet("study run " + (dir / "study.yaml").string() + " -j 2 --out " + (dir / "cut").string());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("already finished"), std::string::npos) << again.output;
  EXPECT_EQ(slurp(dir / "cut/runs.csv"), slurp(dir / "whole/runs.csv"));
}

TEST(Study, ARunDoesNotOutliveAHostKilledOutright) {
  const fs::path dir = studyDir("orphan",
                                "format: stylet-study/1\nscenarios: [loop.yaml]\n"
                                "set: {steps: 100000, realtime.pacing: wall_clock}\n");
  const pid_t host = fork();
  if (host == 0) {
    const std::string out = (dir / "out").string(), study = (dir / "study.yaml").string();
    execl(STYLET_BINARY, "stylet", "study", "run", study.c_str(), "--out", out.c_str(), nullptr);
    _exit(127);
  }
  const fs::path run = dir / "out/runs/0000/0000000";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline && !fs::exists(run / "log.csv"))
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  kill(host, SIGKILL);
  int status = 0;
  waitpid(host, &status, 0);
  // The kernel sends the run SIGTERM when its host dies: it stops safely and says so.
  std::string state = "running";
  const auto stop_deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (std::chrono::steady_clock::now() < stop_deadline && state == "running") {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    state = ::stylet::test::summary(run).value("state", "running");
  }
  EXPECT_EQ(state, "interrupted");
}

TEST(Study, CtrlCStopsTheRunsSafelyWritesTheTableAndTheStudyResumes) {
  const fs::path dir = studyDir("sigint", kNoiseStudy);
  const int status = signalStudyHost(dir, "out", 4, SIGINT);
  ASSERT_TRUE(WIFEXITED(status));
  const std::string table = slurp(dir / "out/runs.csv");
  if (lines(table) == 17u) GTEST_SKIP() << "the study ended before the signal";
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_EQ(table.rfind("run,scenario", 0), 0u) << table;
  // No run of the study outlives its host.
  EXPECT_NE(::stylet::test::shell("pgrep -f stylet_cli_test_study_sigin[t]/out").exit_code, 0);
  const Result again =
      runStylet("study run " + (dir / "study.yaml").string() + " -j 1 --out " + (dir / "out").string());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  const Result fresh =
      runStylet("study run " + (dir / "study.yaml").string() + " -j 2 --out " + (dir / "fresh").string());
  ASSERT_EQ(fresh.exit_code, 0) << fresh.output;
  EXPECT_EQ(slurp(dir / "out/runs.csv"), slurp(dir / "fresh/runs.csv"));
}

TEST(Study, AChangedStudyFileIsRefusedInTheFolderOfTheOldOne) {
  const fs::path dir = studyDir("changed", kNoiseStudy);
  ASSERT_EQ(
      runStylet("study run " + (dir / "study.yaml").string() + " --out " + (dir / "out").string()).exit_code,
      0);
  std::ofstream(dir / "study.yaml", std::ios::app) << "seed: 3\n";
  const Result r =
      runStylet("study run " + (dir / "study.yaml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("holds the results of another study"), std::string::npos) << r.output;
}

TEST(Study, ACrashingPluginOrAHungRunCostsThatRunAlone) {
  const std::string aborts =
      std::string(STYLET_TEST_PLUGIN_DIR) + "/libstylet_controller_test_aborts_after_3.so";
  const fs::path dir = studyDir("crash",
                                "format: stylet-study/1\nscenarios: [bare.yaml]\n"
                                "factors:\n  - {key: controller.plugin, values: [bilinear_mpc, " +
                                    aborts + "]}\n");
  // A scenario that gives the controller no keys of its own: both plugins take it.
  std::ofstream(dir / "bare.yaml") << "steps: 30\nplant: {driver: geometric, input: virtual}\n"
                                      "reference: {type: fixed, target_mm: [5, -15, 150]}\n";
  const Result r =
      runStylet("study run " + (dir / "study.yaml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  const std::string table = slurp(dir / "out/runs.csv");
  EXPECT_NE(table.find("\n0,bare.yaml,0,0,0,bilinear_mpc,finished,true,"), std::string::npos) << table;
  EXPECT_NE(table.find(",crashed,false,"), std::string::npos) << table;
  EXPECT_NE(table.find("SIGABRT"), std::string::npos) << table;

  // A run longer than run_timeout_s is stopped (safely: it gets SIGTERM first) and counted as timed out; 4 s
  // leaves a run under the sanitizers time to start and install its signal handlers.
  const fs::path slow = studyDir("timeout",
                                 "format: stylet-study/1\nscenarios: [loop.yaml]\n"
                                 "set: {steps: 100000, realtime.pacing: wall_clock}\nrun_timeout_s: 4\n");
  const auto start = std::chrono::steady_clock::now();
  const Result t =
      runStylet("study run " + (slow / "study.yaml").string() + " --out " + (slow / "out").string());
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(30));
  EXPECT_EQ(t.exit_code, 1) << t.output;
  EXPECT_NE(slurp(slow / "out/runs.csv").find(",timeout,false,"), std::string::npos)
      << slurp(slow / "out/runs.csv");
  EXPECT_EQ(::stylet::test::summary(slow / "out/runs/0000/0000000")["state"], "interrupted");
}

TEST(Study, BadStudyFilesAreRefusedWithTheirLineAndNothingRuns) {
  struct Case {
    std::string name, body, expected;
  };
  const std::string head = "format: stylet-study/1\nscenarios: [loop.yaml]\n";
  std::string billion = head + "factors:\n";
  for (int f = 0; f < 9; ++f)
    billion += "  - {key: controller.position_weight_" + std::to_string(f) +
               ", values: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]}\n";
  const std::vector<Case> cases = {
      {"unknown_key", head + "factorz: []\n", "study.yaml:3:1: factorz: unknown key"},
      {"no_such_key", head + "factors:\n  - {key: plant.no_such_key, values: [1, 2]}\n",
       "study.yaml:4: factor plant.no_such_key (the first run's values): "},
      {"out_of_range",
       head + "set: {sensor.type: gaussian}\nfactors:\n"
              "  - {key: sensor.position_noise_std_mm, distribution: normal, mean: 0.1, "
              "standard_deviation: 0.1}\nsampling: {samples: 100}\n",
       "study.yaml:5: factor sensor.position_noise_std_mm (with sensor.position_noise_std_mm = -"},
      {"bad_distribution",
       head + "factors:\n  - {key: controller.horizon, distribution: log_uniform, low: 0, high: 3}\n"
              "sampling: {samples: 3}\n",
       "needs finite 0 < low < high"},
      {"billion", billion, "the study plans 1000000000 runs"},
      {"no_such_path_metric", head + "metrics: [final_error_mm, tip_path.curvature]\n",
       "study.yaml:3:27: metrics[1]: no tip path metric tip_path.curvature (there are "},
  };
  for (const Case& c : cases) {
    const fs::path dir = studyDir("bad_" + c.name, c.body);
    for (const std::string& out : std::vector<std::string>{"", " --out " + (dir / "out").string()}) {
      const Result r = runStylet("study " + std::string(out.empty() ? "validate " : "run ") +
                                 (dir / "study.yaml").string() + out);
      EXPECT_EQ(r.exit_code, 2) << c.name << "\n" << r.output;
      EXPECT_NE(r.output.find(c.expected), std::string::npos) << c.name << "\n" << r.output;
      EXPECT_FALSE(fs::exists(dir / "out")) << c.name;
    }
  }
}

// Three shards' hosts at once on one folder (as a job array's tasks on a shared file system): each claims
// its own runs, and the last to end merges every row into the whole study's table.
TEST(Study, ShardsRunTogetherIntoOneFolderAndGiveTheWholeStudysTable) {
  const fs::path dir = studyDir("shards", kNoiseStudy);
  const std::string study = (dir / "study.yaml").string();
  const Result whole = runStylet("study run " + study + " -j 2 --out " + (dir / "whole").string());
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  std::string line = "";
  for (int shard = 0; shard < 3; ++shard)
    line += std::string(STYLET_BINARY) + " study run " + study + " -j 1 --out " + (dir / "sharded").string() +
            " --shard " + std::to_string(shard) + "/3 > " +
            (dir / ("shard" + std::to_string(shard))).string() + ".log 2>&1 & ";
  const Result together = ::stylet::test::shell(line + "wait");
  ASSERT_EQ(together.exit_code, 0) << together.output;
  for (int shard = 0; shard < 3; ++shard)
    EXPECT_TRUE(fs::exists(dir / "sharded/shards" / ("shard-" + std::to_string(shard) + "-of-3.csv")));
  EXPECT_EQ(slurp(dir / "sharded/runs.csv"), slurp(dir / "whole/runs.csv"));
  const Result status = runStylet("study status " + (dir / "sharded").string());
  EXPECT_EQ(status.exit_code, 0) << status.output;
  EXPECT_NE(status.output.find("with a result  16 (finished 16)"), std::string::npos) << status.output;
  // A lost run: the status says so, and that nothing is going that would bring it back.
  fs::remove_all(dir / "sharded/runs/0000/0000005");
  const Result missing = runStylet("study status " + (dir / "sharded").string());
  EXPECT_EQ(missing.exit_code, 1) << missing.output;
  EXPECT_NE(missing.output.find("not run        1"), std::string::npos) << missing.output;
  EXPECT_EQ(runStylet("study status " + dir.string()).exit_code, 2);  // not a study folder
}

TEST(Study, AShardOutOfRangeOrMalformedIsRefusedBeforeAnythingRuns) {
  const fs::path dir = studyDir("bad_shard", kNoiseStudy);
  for (const std::string shard : {"3/3", "0/17", "0/0", "1/", "a/3", "-1/3", "2"}) {
    const Result r = runStylet("study run " + (dir / "study.yaml").string() + " --out " +
                               (dir / "out").string() + " --shard " + shard);
    EXPECT_EQ(r.exit_code, 2) << shard << "\n" << r.output;
    EXPECT_NE(r.output.find("--shard"), std::string::npos) << shard << "\n" << r.output;
    EXPECT_FALSE(fs::exists(dir / "out")) << shard;
  }
}

// sbatch and squeue stand-ins on PATH: what `study submit` asks of Slurm, and what `study status` reads
// back. (scripts/slurm_study_test.sh does the same against a real Slurm.)
TEST(Study, SubmitAsksSlurmForAJobArrayOfTheShardsThatAreNotDone) {
  const fs::path dir = studyDir("submit", kNoiseStudy);
  fs::create_directories(dir / "bin");
  std::ofstream(dir / "bin/sbatch") << "#!/bin/sh\nprintf '%s\\n' \"$@\" > "
                                    << (dir / "sbatch_args.txt").string() << "\necho '4242;cluster'\n";
  std::ofstream(dir / "bin/squeue") << "#!/bin/sh\nprintf 'PENDING\\nPENDING\\nRUNNING\\n'\n";
  fs::permissions(dir / "bin/sbatch", fs::perms::owner_all);
  fs::permissions(dir / "bin/squeue", fs::perms::owner_all);
  const std::string path = "PATH=" + (dir / "bin").string() + ":$PATH ";
  const std::string submit = path + STYLET_BINARY + " study submit " + (dir / "study.yaml").string() +
                             " --out " + (dir / "out").string();
  EXPECT_EQ(::stylet::test::shell(submit + " --runs-per-task 5").exit_code, 2);  // no scheduler named
  const Result r = ::stylet::test::shell(submit +
                                         " --slurm --runs-per-task 5 --max-parallel 2 --partition short "
                                         "--time 0:10:00");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("submitted job 4242, 4 of 4 array task(s)"), std::string::npos) << r.output;
  const std::string args = slurp(dir / "sbatch_args.txt");
  for (const std::string& expected : std::vector<std::string>{
           "--parsable\n", "--array=0-3%2\n", "--partition=short\n", "--time=0:10:00\n",
           "--cpus-per-task=1\n", "--output=" + (dir / "out/slurm/task-%A_%a.log").string() + "\n",
           (dir / "out/slurm/submit-1.sbatch").string() + "\n"})
    EXPECT_NE(args.find(expected), std::string::npos) << expected << " in\n" << args;
  EXPECT_EQ(slurp(dir / "out/slurm/jobs.txt"), "4242 submit-1.sbatch 0-3\n");
  const Result queued =
      ::stylet::test::shell(path + STYLET_BINARY + " study status " + (dir / "out").string());
  EXPECT_EQ(queued.exit_code, 3) << queued.output;  // still going
  EXPECT_NE(queued.output.find("3 task(s) in the queue (PENDING 2, RUNNING 1)"), std::string::npos)
      << queued.output;
  // The script as the array's tasks run it: four shards, then the whole table, and nothing left to submit.
  for (int task = 0; task < 4; ++task) {
    const Result t = ::stylet::test::shell("SLURM_ARRAY_TASK_ID=" + std::to_string(task) + " bash " +
                                           (dir / "out/slurm/submit-1.sbatch").string());
    ASSERT_EQ(t.exit_code, 0) << t.output;
  }
  const Result whole =
      runStylet("study run " + (dir / "study.yaml").string() + " --out " + (dir / "whole").string());
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  EXPECT_EQ(slurp(dir / "out/runs.csv"), slurp(dir / "whole/runs.csv"));
  const Result again = ::stylet::test::shell(submit + " --slurm --runs-per-task 5");
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("nothing to submit"), std::string::npos) << again.output;
  // One run lost: only its shard goes back; a refusing sbatch is an error with its own words.
  fs::remove_all(dir / "out/runs/0000/0000012");
  ASSERT_EQ(::stylet::test::shell(submit + " --slurm --runs-per-task 5").exit_code, 0);
  EXPECT_NE(slurp(dir / "sbatch_args.txt").find("--array=3\n"), std::string::npos);
  std::ofstream(dir / "bin/sbatch")
      << "#!/bin/sh\necho 'sbatch: error: invalid partition name' >&2\nexit 1\n";
  const Result refused = ::stylet::test::shell(submit + " --slurm --partition nope");
  EXPECT_EQ(refused.exit_code, 1) << refused.output;
  EXPECT_NE(refused.output.find("sbatch: error: invalid partition name"), std::string::npos)
      << refused.output;
  EXPECT_EQ(lines(slurp(dir / "out/slurm/jobs.txt")), 2u);
}

// tip_path.* metrics, computed by the study host from each run's log.csv: the shipped tissue-paths study,
// whose soft-tissue path bends more the deeper it goes while the phantom's keeps one curvature.
TEST(Study, TipPathMetricsComeFromEachRunsLog) {
  const fs::path out = ::stylet::test::freshDir("study_tip_path", true);
  const Result r = runStylet("study run " + std::string(STYLET_SOURCE_DIR) +
                             "/scenarios/studies/tissue_paths.yaml -j 2 --out " + (out / "study").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::istringstream table(slurp(out / "study/runs.csv"));
  std::string header, row;
  std::getline(table, header);
  ASSERT_EQ(header.rfind("run,scenario,sample,replicate,seed,plant.tissue.young_modulus_N_mm2,state,success,"
                         "tip_path.curvature_ratio_halves,tip_path.circle_rms_mm,",
                         0),
            0u)
      << header;
  std::vector<double> ratio, residual;
  while (std::getline(table, row)) {
    std::vector<std::string> fields;
    std::stringstream cells(row);
    for (std::string cell; std::getline(cells, cell, ',');) fields.push_back(cell);
    ASSERT_GE(fields.size(), 10u) << row;
    EXPECT_EQ(fields[6], "finished") << row;
    ratio.push_back(std::stod(fields[8]));
    residual.push_back(std::stod(fields[9]));
  }
  ASSERT_EQ(ratio.size(), 4u);
  for (std::size_t i = 1; i < ratio.size(); ++i) {
    EXPECT_LT(ratio[i], ratio[i - 1]);
    EXPECT_LT(residual[i], residual[i - 1]);
  }
  EXPECT_GT(ratio.front(), 1.5);         // E = 0.02: nearly twice the curvature over the second half
  EXPECT_NEAR(ratio.back(), 1.0, 0.05);  // the phantom: one curvature, as the paper's model has it
  EXPECT_LT(residual.back(), 0.05);
}

// The default folder (results/studies/NAME) and any --out are relative to where the command runs, not to
// each run's own folder (the runs work in theirs).
TEST(Study, ARelativeStudyFolderIsTheCallersNotTheRunsOwn) {
  const fs::path dir = studyDir("relative", kNoiseStudy);
  const Result r =
      ::stylet::test::shell("cd " + dir.string() + " && " + STYLET_BINARY + " study run study.yaml -j 2 && " +
                            STYLET_BINARY + " study run study.yaml --out relative/out -j 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const fs::path& table : {dir / "results/studies/study/runs.csv", dir / "relative/out/runs.csv"}) {
    const std::string rows = slurp(table);
    EXPECT_EQ(lines(rows), 17u) << table << "\n" << rows;
    EXPECT_EQ(rows.find("no_summary"), std::string::npos) << rows;
  }
  EXPECT_FALSE(fs::exists(dir / "results/studies/study/runs/0000/0000000/results"));
}

// A study of calibrations (stylet calibrate runs, their fit in summary.json) feeds a study of closed loops:
// each loop takes the calibration.yaml of the calibration run at its own tissue (matched), the used study
// runs first into uses/NAME/, both resume, and a change of the used study file refuses the folder.
// loops.yaml uses calibrations.yaml (two stylet calibrate runs of a short multibody calibration, at two
// tissues): each loop takes the calibration.yaml of the run at its own tissue. Returns calibrations.yaml's
// text.
std::string writeStudiesThatUseCalibrations(const fs::path& dir) {
  std::ofstream(dir / "calibrate.yaml") << "mode: calibration\nplant: {driver: multibody}\n"
                                           "calibration: {tension_levels_N: [1, 2, 3], insertion_mm: 60, "
                                           "tendons: [1]}\n";
  const std::string calibrations = R"(format: stylet-study/1
scenarios: [calibrate.yaml]
factors:
  - {key: plant.tissue.young_modulus_N_mm2, values: [0.05, 0.19]}
metrics: [tendon_1.curvature_per_tension_per_mm_N, tendon_1.r_squared, tendon_1.top_level.curvature_ratio_halves]
)";
  std::ofstream(dir / "calibrations.yaml") << calibrations;
  std::ofstream(dir / "loops.yaml")
      << "format: stylet-study/1\nuses: {calibration: calibrations.yaml}\nscenarios: [" +
             std::string(STYLET_SOURCE_DIR) +
             "/scenarios/multibody/closed_loop_fixed_target_plus_y.yaml]\n"
             R"(set: {duration_s: 0.2}
factors:
  - {key: plant.tissue.young_modulus_N_mm2, values: [0.19, 0.05]}
  - key: controller.mapping.calibration_file
    from: {study: calibration, file: calibration.yaml, match: [plant.tissue.young_modulus_N_mm2]}
)";
  return calibrations;
}

TEST(Study, AStudyUsesAnotherStudysCalibrationsMatchedByTissueAndResumesWithThem) {
  const fs::path dir = ::stylet::test::freshDir("study_uses", true);
  const std::string calibrations = writeStudiesThatUseCalibrations(dir);
  const std::string run =
      "study run " + (dir / "loops.yaml").string() + " -j 2 --out " + (dir / "out").string();
  const Result first = runStylet(run);
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const std::string used = slurp(dir / "out/uses/calibration/runs.csv");
  ASSERT_EQ(lines(used), 3u) << used;
  std::istringstream used_rows(used);
  std::string header, soft, phantom;
  std::getline(used_rows, header);
  std::getline(used_rows, soft);
  std::getline(used_rows, phantom);
  EXPECT_NE(soft.find(",0.05,finished,true,"), std::string::npos) << used;
  // c from the fit: a softer tissue bends more per newton.
  const auto c_of = [](const std::string& row) {
    return std::stod(row.substr(row.find(",finished,true,") + 15));
  };
  EXPECT_GT(c_of(soft), 1.2 * c_of(phantom)) << used;
  EXPECT_GT(c_of(phantom), 2e-4) << used;
  const std::string table = slurp(dir / "out/runs.csv");
  EXPECT_NE(table.find(",0.19,uses/calibration/runs/0000/0000001/calibration.yaml,finished,"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find(",0.05,uses/calibration/runs/0000/0000000/calibration.yaml,finished,"),
            std::string::npos)
      << table;
  // Each loop was given that file, absolute (the runs work in their own folders).
  EXPECT_NE(slurp(dir / "out/runs/0000/0000000/scenario.resolved.yaml")
                .find((dir / "out/uses/calibration/runs/0000/0000001/calibration.yaml").string()),
            std::string::npos);

  const Result again = runStylet(run);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("study calibrations: 2 runs, 2 already finished"), std::string::npos)
      << again.output;
  EXPECT_NE(again.output.find("study loops: 2 runs, 2 already finished"), std::string::npos) << again.output;
  EXPECT_EQ(slurp(dir / "out/runs.csv"), table);

  // The used study changed: its calibrations are no longer the ones the loops ran with.
  std::ofstream(dir / "calibrations.yaml") << calibrations << "seed: 3\n";
  const Result changed = runStylet(run);
  EXPECT_EQ(changed.exit_code, 2) << changed.output;
  EXPECT_NE(changed.output.find("holds the results of another study"), std::string::npos) << changed.output;
}

// Submitting a study that uses another submits the used study's array first and makes this one's wait for
// it (afterok); a shard of this study refuses to start before the used study is complete.
TEST(Study, SubmitSendsAUsedStudyFirstAndTheStudyAfterIt) {
  const fs::path dir = ::stylet::test::freshDir("study_uses_submit", true);
  writeStudiesThatUseCalibrations(dir);
  fs::create_directories(dir / "bin");
  // Job ids 101, 102, ...; each call's arguments appended to sbatch_args.txt, then "--".
  const std::string count = (dir / "count").string(), args_file = (dir / "sbatch_args.txt").string();
  std::ofstream(dir / "bin/sbatch") << "#!/bin/sh\nn=$(cat " << count
                                    << " 2>/dev/null || echo 100)\nn=$((n + 1))\n"
                                    << "echo $n > " << count << "\nprintf '%s\\n' \"$@\" -- >> " << args_file
                                    << "\necho $n\n";
  fs::permissions(dir / "bin/sbatch", fs::perms::owner_all);
  const Result r =
      ::stylet::test::shell("PATH=" + (dir / "bin").string() + ":$PATH " + STYLET_BINARY + " study submit " +
                            (dir / "loops.yaml").string() + " --slurm --out " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string args = slurp(dir / "sbatch_args.txt");
  const std::size_t second = args.find("--\n");
  ASSERT_NE(second, std::string::npos) << args;
  EXPECT_LT(args.find("--job-name=stylet-calibrations\n"), second) << args;
  EXPECT_EQ(args.find("--dependency"), args.find("--dependency=afterok:101\n")) << args;
  EXPECT_GT(args.find("--dependency=afterok:101\n"), second) << args;
  EXPECT_NE(
      r.output.find("submitted job 102, 2 of 2 array task(s) (2 runs, about 1 per task), after job(s) 101"),
      std::string::npos)
      << r.output;
  // The loops' task before the calibrations' has run: refused, nothing run.
  const Result early =
      ::stylet::test::shell("SLURM_ARRAY_TASK_ID=0 bash " + (dir / "out/slurm/submit-1.sbatch").string());
  EXPECT_EQ(early.exit_code, 1) << early.output;
  EXPECT_NE(early.output.find("uses calibration, which is not complete"), std::string::npos) << early.output;
  for (const fs::path& script :
       {dir / "out/uses/calibration/slurm/submit-1.sbatch", dir / "out/slurm/submit-1.sbatch"}) {
    for (const char* task : {"0", "1"}) {
      const Result t =
          ::stylet::test::shell(std::string("SLURM_ARRAY_TASK_ID=") + task + " bash " + script.string());
      ASSERT_EQ(t.exit_code, 0) << t.output;
    }
  }
  EXPECT_EQ(lines(slurp(dir / "out/runs.csv")), 3u);
  EXPECT_EQ(slurp(dir / "out/runs.csv").find("no_summary"), std::string::npos);
}

// Refined factors (one at a time from their first level) give the report's convergence section; a paired
// variable with a derived key gives its paired table.
TEST(Study, RefinementsGiveAConvergenceReportAndAPairedVariableAPairedTable) {
  const fs::path dir = studyDir("refined", R"(format: stylet-study/1
scenarios: [loop.yaml]
set: {steps: 20}
factors:
  - {key: controller.horizon, values: [3, 6, 12], refinement: {ratio: 2}}
  - {key: controller.solver.max_evaluations, values: [200, 400], refinement: {ratio: 2, group: solver}}
metrics: [final_error_mm]
convergence: {metrics: [final_position_mm.0, final_position_mm.1, final_position_mm.2]}
)");
  const Result refined =
      runStylet("study run " + (dir / "study.yaml").string() + " -j 2 --out " + (dir / "refined").string());
  ASSERT_EQ(refined.exit_code, 0) << refined.output;
  EXPECT_EQ(lines(slurp(dir / "refined/runs.csv")), 1u + 1u + 2u + 1u);  // the base, two, one
  const Result report = runStylet("study report " + (dir / "refined").string() + " --no-plots");
  ASSERT_EQ(report.exit_code, 0) << report.output;
  EXPECT_NE(report.output.find("controller.horizon (ratio 2, discretisation)"), std::string::npos)
      << report.output;
  EXPECT_NE(report.output.find("order from levels 0-2"), std::string::npos) << report.output;
  EXPECT_NE(report.output.find("all solver factors: the estimated errors sum to"), std::string::npos)
      << report.output;
  const std::string convergence = slurp(dir / "refined/convergence.csv");
  EXPECT_EQ(lines(convergence), 1u + 2u + 2u) << convergence;  // header, two factors, two group sums
  EXPECT_NE(convergence.find("controller.horizon,discretisation,2,3; 6; 12,"), std::string::npos)
      << convergence;

  std::ofstream(dir / "paired.yaml") << R"(format: stylet-study/1
scenarios: [loop.yaml]
set: {steps: 40}
factors:
  - {name: side, values: [1, -1]}
  - {name: lateral_mm, values: [5, 15]}
derived:
  reference.target_mm: [0, side * lateral_mm, 150]
paired: side
metrics: [final_error_mm, final_position_mm.1]
)";
  const Result paired =
      runStylet("study run " + (dir / "paired.yaml").string() + " -j 2 --out " + (dir / "paired").string());
  ASSERT_EQ(paired.exit_code, 0) << paired.output;
  EXPECT_NE(slurp(dir / "paired/runs/0000/0000001/scenario.resolved.yaml").find("target_mm: [0, 15, 150]"),
            std::string::npos);
  EXPECT_NE(slurp(dir / "paired/runs.csv").find("run,scenario,sample,replicate,seed,side,lateral_mm,state"),
            std::string::npos);
  const Result paired_report = runStylet("study report " + (dir / "paired").string() + " --no-plots");
  ASSERT_EQ(paired_report.exit_code, 0) << paired_report.output;
  // The tip ends on the target's side: its y is the larger at +y in both pairs.
  EXPECT_NE(paired_report.output.find("final_position_mm.1"), std::string::npos) << paired_report.output;
  EXPECT_NE(slurp(dir / "paired/paired.csv").find("all,final_position_mm.1,2,"), std::string::npos);
  EXPECT_NE(slurp(dir / "paired/paired.csv").find(",2\n"), std::string::npos)
      << slurp(dir / "paired/paired.csv");

  // A derived value that is no number is refused at validate, naming its line and the variables' values.
  std::ofstream(dir / "nan.yaml") << "format: stylet-study/1\nscenarios: [loop.yaml]\nfactors:\n"
                                     "  - {name: depth_mm, values: [100, 300]}\nderived:\n"
                                     "  reference.target_mm: [0, sqrt(200 - depth_mm), depth_mm]\n";
  const Result nan = runStylet("study validate " + (dir / "nan.yaml").string());
  EXPECT_EQ(nan.exit_code, 2) << nan.output;
  EXPECT_NE(
      nan.output.find("nan.yaml:6: derived reference.target_mm: 'sqrt(200 - depth_mm)' is not a number, with "
                      "depth_mm = 300 (run 1)"),
      std::string::npos)
      << nan.output;
  // A derived value the scenario refuses is found at validate too, at the run with the extreme value.
  std::ofstream(dir / "range.yaml") << "format: stylet-study/1\nscenarios: [loop.yaml]\nfactors:\n"
                                       "  - {name: depth_mm, values: [100, 1e8, 120]}\nderived:\n"
                                       "  reference.target_mm: [0, 0, depth_mm]\n";
  const Result range = runStylet("study validate " + (dir / "range.yaml").string());
  EXPECT_EQ(range.exit_code, 2) << range.output;
  EXPECT_NE(range.output.find("range.yaml:6: derived reference.target_mm (run 1's values): "),
            std::string::npos)
      << range.output;
}

}  // namespace
