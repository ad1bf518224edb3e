// The command never lies: hostile names run no shell, failed writes and interruptions are never success,
// run folders hold one run's files, and every failure is a clear exit code (0, 1, 2, 130, 143).

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "apps/scenario/plugin_keys.hpp"
#include "tests/cli_helpers.hpp"
#include "tests/key_range_ends.hpp"

namespace {

namespace fs = std::filesystem;

using ::stylet::test::Result;
using ::stylet::test::runStylet;
using ::stylet::test::shell;
using ::stylet::test::summary;

std::string quoted(const std::string& text) {
  std::string q = "'";
  for (char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

fs::path freshDir(const std::string& name) { return ::stylet::test::freshDir("robust_" + name, true); }

std::string slurp(const fs::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(NoShell, QuotesDollarsBackticksAndSpacesInNamesAndPathsRunNothing) {
  const fs::path dir = freshDir("shell");
  const std::string hostile = "it's $(touch pwned1) `touch pwned2` \"q\" ;touch pwned3";
  std::ofstream(dir / "scenario.yaml") << "name: " << nlohmann::json(hostile).dump()
                                       << "\nsteps: 5\nreference: {type: fixed, target_mm: [0, 0, 10]}\n";
  const fs::path out = dir / "o';touch pwned4;' $(touch pwned5)";
  const Result r =
      runStylet("run " + quoted((dir / "scenario.yaml").string()) + " --out " + quoted(out.string()));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const char* name : {"pwned1", "pwned2", "pwned3", "pwned4", "pwned5"}) {
    EXPECT_FALSE(fs::exists(dir / name)) << name;
    EXPECT_FALSE(fs::exists(fs::current_path() / name)) << name;
    EXPECT_FALSE(fs::exists(out / name)) << name;
  }
  EXPECT_TRUE(fs::exists(out / "log.csv"));
  if (!shell("command -v gnuplot").output.empty()) {
    EXPECT_TRUE(fs::exists(out / "path_3d.png")) << r.output;
  }
}

TEST(NoShell, PlotsAreDrawnIntoARelativeOutputFolder) {
  if (shell("command -v gnuplot").output.empty()) GTEST_SKIP() << "gnuplot is not installed";
  // A folder two levels below the working folder: a log path taken relative to the wrong folder misses it.
  const fs::path relative = fs::path("build") / "robustness_relative_out";
  fs::remove_all(relative);
  const fs::path out = fs::absolute(relative);
  const Result r =
      runStylet("run scenarios/paper/fixed_target_1.yaml --set steps=5 --out " + relative.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("no plots"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(out / "path_3d.png"));
}

TEST(CheckedOutput, AFileSizeLimitIsAFailureNamingTheFileNeverSuccess) {
  const fs::path out = freshDir("fsize");
  // 16 KB: the resolved scenario and the first summary fit, the log of 2000 steps does not.
  const Result r =
      shell("trap '' XFSZ; ulimit -f 16; " + std::string(STYLET_BINARY) +
            " run scenarios/paper/fixed_target_1.yaml --set steps=2000 --set outputs.plots=false --out " +
            out.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("log.csv: write failed: File too large"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find(" ok\n"), std::string::npos) << r.output;
  const auto s = summary(out);  // written atomically: whole, and says why the run ended
  EXPECT_EQ(s["state"], "stopped");
  EXPECT_NE(s["stop_reason"].get<std::string>().find("File too large"), std::string::npos);
}

TEST(OwnFolders, ARunFolderKeepsNoFileOfAnEarlierRun) {
  const fs::path out = freshDir("stale");
  ASSERT_EQ(
      runStylet("run scenarios/multibody/default_insertion.yaml --set duration_s=1 --out " + out.string())
          .exit_code,
      0);
  ASSERT_TRUE(fs::exists(out / "twist.csv"));
  std::ofstream(out / "my_notes.txt") << "keep me";
  ASSERT_EQ(
      runStylet("run scenarios/paper/fixed_target_1.yaml --set steps=5 --set outputs.plots=false --out " +
                out.string())
          .exit_code,
      0);
  EXPECT_FALSE(fs::exists(out / "twist.csv")) << "the multibody run's file survived";
  EXPECT_FALSE(fs::exists(out / "shape.png"));
  EXPECT_FALSE(fs::exists(out / "insertion_force.png"));
  EXPECT_TRUE(fs::exists(out / "my_notes.txt")) << "only the project's own files are removed";
  EXPECT_EQ(summary(out)["scenario"], "fixed_target_1");
}

TEST(OwnFolders, ASecondRunIntoALockedFolderIsRefused) {
  const fs::path out = freshDir("lock");
  const int fd = open((out / ".stylet.lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(flock(fd, LOCK_EX | LOCK_NB), 0);  // as a running stylet holds it
  const Result r = runStylet("run scenarios/paper/fixed_target_1.yaml --set steps=5 --out " + out.string());
  close(fd);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("another stylet run is writing into this folder"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "log.csv"));
}

TEST(OwnFolders, AnOutputPathThatIsAFileIsBadInputForEverySubcommand) {
  const fs::path dir = freshDir("outfile");
  std::ofstream(dir / "file") << "x";
  const std::string out = " --out " + (dir / "file").string();
  EXPECT_EQ(runStylet("run scenarios/paper/fixed_target_1.yaml" + out).exit_code, 2);
  EXPECT_EQ(runStylet("compare scenarios/multibody/open_loop_one_tendon.yaml" + out).exit_code, 2);
  EXPECT_EQ(runStylet("calibrate scenarios/multibody/calibration.yaml" + out).exit_code, 2);
  EXPECT_EQ(runStylet("sweep scenarios/paper/fixed_target_1.yaml" + out).exit_code, 2);
}

TEST(OwnFolders, TwoScenariosOfOneNameAreRefusedByEverySubcommand) {
  const fs::path dir = freshDir("names");
  fs::create_directories(dir / "a");
  fs::create_directories(dir / "b");
  for (const char* sub : {"a", "b"})
    std::ofstream(dir / sub / "same.yaml")
        << "mode: open_loop\nsteps: 2\nopen_loop: {profile: [[0, 10, 0, 0, 0]]}\n";
  const std::string files = " " + (dir / "a/same.yaml").string() + " " + (dir / "b/same.yaml").string();
  for (const char* command : {"run", "validate", "compare"}) {
    const std::string out = std::string(command) == "validate" ? "" : " --out " + (dir / "out").string();
    const Result r = runStylet(std::string(command) + files + out);
    EXPECT_EQ(r.exit_code, 2) << command << ": " << r.output;
    EXPECT_NE(r.output.find("two scenarios are named same"), std::string::npos)
        << command << ": " << r.output;
  }
}

TEST(SilentNonsense, AControllerThatNeverConvergesEndsAsFailedNotOk) {
  const fs::path out = freshDir("unconverged");
  std::ofstream(out / "s.yaml")
      << "steps: 20\nreference: {type: fixed, target_mm: [0, 0, 10]}\ncontroller: {plugin: "
      << STYLET_TEST_PLUGIN_DIR << "/libstylet_controller_test_never_converges.so}\n";
  const Result r =
      runStylet("run " + (out / "s.yaml").string() + " --set outputs.plots=false --out " + out.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("failed: s: the controller found no converged solution on 20 of 20 steps"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(summary(out)["state"], "failed");
}

TEST(SilentNonsense, CalibrationRefusesStraightPathsAndWritesNothing) {
  const fs::path out = freshDir("straight");
  std::ofstream csv(out / "straight.csv");
  csv << "tendon,tension_N,x_mm,y_mm,z_mm\n";
  for (int level = 1; level <= 3; ++level)
    for (int k = 0; k <= 10; ++k) csv << "1," << level << ",0,0," << 10 * k << "\n";
  csv.close();
  const fs::path result = out / "result";
  const Result r = runStylet("calibrate scenarios/multibody/calibration.yaml --trajectories " +
                             (out / "straight.csv").string() + " --out " + result.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("tendon 1: the paths do not bend with tension"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(result / "calibration.yaml"));
}

TEST(SilentNonsense, CalibrationRefusesTendonsThatBendTheWrongWay) {
  const fs::path out = freshDir("mirrored");
  std::ofstream csv(out / "mirrored.csv");
  csv << "tendon,tension_N,x_mm,y_mm,z_mm\n";
  // Arcs of curvature 1e-3 tau: tendon 1 bends toward +y as it should, tendon 2 also toward +y (it must bend
  // 120 degrees counterclockwise of tendon 1).
  for (int tendon = 1; tendon <= 2; ++tendon)
    for (int level = 1; level <= 3; ++level)
      for (int k = 0; k <= 20; ++k) {
        const double kappa = 1e-3 * level, s = 7.5 * k;
        csv << tendon << ',' << level << ",0," << (1 - std::cos(kappa * s)) / kappa << ','
            << std::sin(kappa * s) / kappa << "\n";
      }
  csv.close();
  const Result r = runStylet("calibrate scenarios/multibody/calibration.yaml --trajectories " +
                             (out / "mirrored.csv").string() + " --out " + (out / "result").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("tendon 2 bends 0 degrees from tendon 1, expected 120"), std::string::npos)
      << r.output;
}

// Starts stylet with arguments, returns its pid; its output goes to log.
pid_t start(const std::vector<std::string>& arguments, const fs::path& log,
            const std::string& path_prefix = "") {
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    if (!path_prefix.empty()) setenv("PATH", (path_prefix + ":" + getenv("PATH")).c_str(), 1);
    std::vector<char*> argv{const_cast<char*>(STYLET_BINARY)};
    for (const auto& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(STYLET_BINARY, argv.data());
    _exit(127);
  }
  return pid;
}

// Waits up to timeout for the process; its exit code, or -1 if it had to be killed.
int waitExit(pid_t pid, std::chrono::seconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  int status = 0;
  while (std::chrono::steady_clock::now() < end) {
    if (waitpid(pid, &status, WNOHANG) == pid)
      return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return -1;
}

void waitForFile(const fs::path& file) {
  for (int i = 0; i < 500 && !fs::exists(file); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
}

TEST(Signals, CtrlCStopsARunAtAStepWithItsLogAndExit130) {
  const fs::path out = freshDir("sigint");
  // Paced in real time, so the run is surely going when the signal comes (unpaced it can finish first).
  const pid_t pid = start({"run", "scenarios/multibody/default_insertion.yaml", "--set", "duration_s=8",
                           "--set", "realtime.pacing=wall_clock", "--out", out.string()},
                          out.parent_path() / "stylet_robust_sigint.log");
  waitForFile(out / "log.csv");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(pid, SIGINT);
  EXPECT_EQ(waitExit(pid, std::chrono::seconds(20)), 130);
  const auto s = summary(out);
  EXPECT_EQ(s["state"], "interrupted");
  EXPECT_EQ(s["stop_reason"], "interrupted by SIGINT");
  EXPECT_GT(s["steps"].get<int>(), 0);
  const std::string log = slurp(out / "log.csv");
  EXPECT_EQ(log.back(), '\n') << "the log ends with a whole row";
}

TEST(Signals, SigtermGives143AndAHelperProgramDoesNotHoldTheRun) {
  const fs::path out = freshDir("sigterm");
  // A gnuplot that never ends: the run must still stop when asked.
  const fs::path bin = out / "bin";
  fs::create_directories(bin);
  std::ofstream(bin / "gnuplot") << "#!/bin/sh\nsleep 600\n";
  fs::permissions(bin / "gnuplot", fs::perms::owner_all);
  const pid_t pid =
      start({"run", "scenarios/paper/fixed_target_1.yaml", "--set", "steps=5", "--out", out.string()},
            out.parent_path() / "stylet_robust_sigterm.log", bin.string());
  waitForFile(out / "plots.gp");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(pid, SIGTERM);
  EXPECT_EQ(waitExit(pid, std::chrono::seconds(20)), 143);
}

// The emulated bench sends its plant only tensions and the insertion speed: a plant configured for virtual
// inputs would never bend. validate and emulate refuse it, naming the key.
TEST(SilentNonsense, APlantThatAppliesNoTensionsBehindTheEmulatedBenchIsRefused) {
  const fs::path dir = freshDir("virtual_plant_behind_bench");
  const auto plant = [&](const std::string& input) {
    const fs::path file = dir / (input + ".yaml");
    std::ofstream(file) << "plant:\n  driver: geometric\n  input: " << input
                        << "\nreference:\n  type: fixed\n  target_mm: [0, 10, 100]\nsteps: 10\n";
    return " --set emulator.plant_scenario=" + file.string();
  };
  const std::string bench = "scenarios/bench/fixed_target_plus_y.yaml";
  for (const std::string& command : {"validate " + bench, "emulate " + bench + " --pty --duration 0.2"}) {
    const Result r = runStylet(command + plant("virtual"));
    EXPECT_EQ(r.exit_code, 2) << command << "\n" << r.output;
    EXPECT_NE(
        r.output.find("emulator.plant_scenario: " + (dir / "virtual.yaml").string() +
                      " (plant.driver geometric) is configured to apply virtual inputs, not tendon tensions"),
        std::string::npos)
        << r.output;
  }
  const Result ok = runStylet("validate " + bench + plant("tensions"));
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
}

// bench-compare compares two runs of one experiment that both finished; it printed numbers with exit 0 for a
// run that stopped, one that was killed (summary still "running") and a pair of different scenarios.
TEST(SilentNonsense, BenchCompareRefusesRunsThatDidNotFinishOrAreNotTheSameExperiment) {
  const fs::path dir = freshDir("bench_compare_refusals");
  const auto run = [&](const std::string& name, const std::string& scenario, const std::string& duration_s) {
    const Result r =
        runStylet("run scenarios/multibody/" + scenario + ".yaml --set duration_s=" + duration_s +
                  " --set outputs.plots=false --out " + (dir / name).string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return dir / name;
  };
  const fs::path bench = run("bench", "closed_loop_fixed_target_plus_y", "0.2");
  const fs::path sim = run("sim", "closed_loop_fixed_target_plus_y", "0.2");
  const fs::path other_target = run("minus_y", "closed_loop_fixed_target_minus_y", "0.2");
  const fs::path longer = run("longer", "closed_loop_fixed_target_plus_y", "0.3");
  {  // the emulator's record of the true tip at the bench run's last step (the bench run's own final tip)
    std::string line, last;
    for (std::ifstream log(bench / "log.csv"); std::getline(log, line);) last = line;
    const nlohmann::json b = summary(bench);
    std::ofstream(bench / "emulator.csv")
        << "t,1,2,3,4,5,6,7,8,9,10,11,x,y,z\n"
        << std::stod(last.substr(last.find(',') + 1)) << ",0,0,0,0,0,0,0,0,0,0,0,"
        << b["final_position_mm"][0] << ',' << b["final_position_mm"][1] << ',' << b["final_position_mm"][2]
        << "\n";
  }
  const auto compare = [&](const fs::path& sim_run) {
    return runStylet("bench-compare " + bench.string() + " " + sim_run.string());
  };
  Result r = compare(sim);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = compare(other_target);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("followed different references (reference.target_mm[1]"), std::string::npos)
      << r.output;
  r = compare(longer);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("not the same experiment"), std::string::npos) << r.output;
  const std::string finished = slurp(sim / "summary.json");
  for (const auto& [state, message] :
       {std::pair{"stopped", "the run stopped"}, std::pair{"running", "the run was killed or is still going"},
        std::pair{"failed", "the run failed"}}) {
    nlohmann::json changed = nlohmann::json::parse(finished);
    changed["state"] = state;
    std::ofstream(sim / "summary.json") << changed.dump(2);
    r = compare(sim);
    EXPECT_EQ(r.exit_code, 2) << state << "\n" << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
  }
}

// Every sensor key at each end of its documented range: the run refuses the value (exit 2, saying why) or
// runs and ends with its state, never a crash, a hang or a summary left "running".
TEST(KeyRangeWalk, EverySensorKeyAtTheEndsOfItsRange) {
#ifdef STYLET_SANITIZED
  GTEST_SKIP()
      << "the camera renders of this walk take 5 minutes under the sanitizers; it runs in the normal build";
#endif
  const fs::path dir = freshDir("sensor_range_walk");
  int walked = 0;
  for (const stylet::KeySpec& key : stylet::documentedScenarioKeys()) {
    if (key.path.rfind("sensor.", 0) != 0) continue;
    for (const std::string type : {"gaussian", "camera"}) {
      if (!stylet::test::appliesWhen(key, "sensor.type", type)) continue;
      const std::string scenario = type == "camera"
                                       ? "scenarios/camera/closed_loop_fixed_target_plus_y.yaml"
                                       : "scenarios/multibody/closed_loop_fixed_target_plus_y.yaml";
      for (const std::string& value : stylet::test::rangeEnds(key)) {
        const fs::path out = dir / ("run_" + std::to_string(walked++));
        const Result r =
            shell("timeout 300 " + std::string(STYLET_BINARY) + " run " + scenario +
                  " --set sensor.type=" + type + " --set duration_s=0.2 --set outputs.plots=false --set " +
                  quoted(key.path + "=" + value) + " --out " + out.string());
        const std::string what = type + " " + key.path + "=" + value + "\n" + r.output;
        EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1 || r.exit_code == 2) << r.exit_code << " " << what;
        if (r.exit_code == 2) {  // the key, or the one it conflicts with, by file and line
          EXPECT_NE(r.output.find(scenario + ":"), std::string::npos) << what;
          EXPECT_NE(r.output.find("sensor."), std::string::npos) << what;
        }
        if (fs::exists(out / "summary.json")) {
          EXPECT_NE(summary(out)["state"], "running") << what;
        }
      }
    }
  }
  EXPECT_GT(walked, 40);
}

// The same for the estimator's keys, over a noisy sensor.
TEST(KeyRangeWalk, EveryEstimatorKeyAtTheEndsOfItsRange) {
  const fs::path dir = freshDir("estimator_range_walk");
  const std::string scenario = "scenarios/multibody/closed_loop_fixed_target_plus_y.yaml";
  int walked = 0;
  for (const stylet::KeySpec& key : stylet::documentedScenarioKeys()) {
    if (key.path.rfind("estimator.", 0) != 0) continue;
    for (const std::string& value : stylet::test::rangeEnds(key)) {
      const fs::path out = dir / ("run_" + std::to_string(walked++));
      const Result r = shell("timeout 300 " + std::string(STYLET_BINARY) + " run " + scenario +
                             " --set sensor.type=gaussian --set sensor.position_noise_std_mm=0.03 --set "
                             "estimator.type=model --set duration_s=0.5 --set outputs.plots=false --set " +
                             quoted(key.path + "=" + value) + " --out " + out.string());
      const std::string what = key.path + "=" + value + "\n" + r.output;
      EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1 || r.exit_code == 2) << r.exit_code << " " << what;
      if (r.exit_code == 2) {
        EXPECT_NE(r.output.find("estimator."), std::string::npos) << what;
      }
      if (fs::exists(out / "summary.json")) {
        EXPECT_NE(summary(out)["state"], "running") << what;
      }
    }
  }
  EXPECT_GE(walked, 10);
}

// The exit codes a user's script may see (docs/architecture.md): anything else is a crash, and 124 here a
// hang past the minute every one of these inputs is refused or run within.
bool knownExitCode(int code) { return code == 0 || code == 1 || code == 2 || code == 130 || code == 143; }

// Runs `arguments` under a minute's timeout; its exit code must be a known one, and no summary.json below
// `out` may say running.
void expectKnownEnd(const std::string& arguments, const fs::path& out) {
  const Result r = shell("timeout 60 " + std::string(STYLET_BINARY) + " " + arguments);
  EXPECT_TRUE(knownExitCode(r.exit_code)) << r.exit_code << ": stylet " << arguments << "\n" << r.output;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(out, ec); it != fs::recursive_directory_iterator(); ++it)
    if (it->path().filename() == "summary.json") {
      EXPECT_NE(summary(it->path().parent_path()).value("state", ""), "running") << arguments;
    }
}

class EveryBrokenScenario : public ::testing::TestWithParam<const char*> {};

const char* const kCorpusCommands[] = {"run",
                                       "validate",
                                       "compare",
                                       "calibrate",
                                       "sweep --vary controller.horizon=[8]",
                                       "emulate --pty --duration 0.2"};

// Each subcommand that reads a scenario, on every file of the broken-scenario corpus. Under the sanitizers
// (several times slower) each subcommand takes every third file, offset by its place in the list, so each
// file still meets two subcommands there; the loader itself reads every file under the sanitizers in
// ScenarioLoader.EveryBrokenScenarioGivesItsMessage.
TEST_P(EveryBrokenScenario, EndsWithAKnownExitCodeAndNoSummarySayingRunning) {
  const std::string command = GetParam();
  const fs::path dir = freshDir("broken_corpus_" + command.substr(0, command.find(' ')));
#ifdef STYLET_SANITIZED
  constexpr int kStride = 3;
#else
  constexpr int kStride = 1;
#endif
  const int offset =
      static_cast<int>(std::find(std::begin(kCorpusCommands), std::end(kCorpusCommands), command) -
                       std::begin(kCorpusCommands)) %
      kStride;
  int files = 0, index = 0;
  std::vector<fs::path> corpus;
  for (const auto& entry : fs::directory_iterator("tests/broken_scenarios"))
    if (entry.path().extension() == ".yaml") corpus.push_back(entry.path());
  std::sort(corpus.begin(), corpus.end());
  for (const fs::path& file : corpus) {
    if (index++ % kStride != offset) continue;
    const fs::path out = dir / std::to_string(files++);
    std::string line = command + " " + quoted(file.string());
    if (command.rfind("emulate", 0) != 0 && command.rfind("validate", 0) != 0)
      line += " --out " + out.string();
    expectKnownEnd(line, out);
  }
  EXPECT_GT(files, 70 / kStride);
}

INSTANTIATE_TEST_SUITE_P(Subcommands, EveryBrokenScenario, ::testing::ValuesIn(kCorpusCommands));

// The subcommands that read run folders, images and videos, on broken ones of each.
TEST(ExitCodes, FolderImageAndVideoCommandsOnBrokenInputsEndWithAKnownCode) {
  const fs::path dir = freshDir("broken_folders");
  fs::create_directories(dir / "empty");
  fs::create_directories(dir / "garbage");
  std::ofstream(dir / "garbage" / "summary.json") << "{\"state\": \"finished\", \"final_error_mm\": [";
  std::ofstream(dir / "garbage" / "log.csv") << "step,time_s\n1,2,3\n\x01\x02";
  std::ofstream(dir / "garbage" / "shapes.csv") << "not,a,shape\n";
  std::ofstream(dir / "garbage" / "scenario.resolved.yaml") << "a: [1, 2\n";
  std::ofstream(dir / "garbage" / "frame.png") << "\x89PNG\r\n\x1a\n truncated";
  std::ofstream(dir / "garbage" / "video.mp4") << "ftypisom but nothing else";
  std::ofstream(dir / "a_file") << "x";
  const std::string camera = " --camera scenarios/camera/calibrated/bench_cameras.yaml";
  for (const std::string input : {"empty", "garbage", "a_file", "missing"}) {
    const std::string in = (dir / input).string();
    const fs::path out = dir / ("out_" + input);
    for (const std::string& line :
         {"video " + in + " --out " + (out / "v.mp4").string(), "summarize " + in + " " + in,
          "bench-compare " + in + " " + in, "track " + in + camera + " --out " + (out / "t.csv").string(),
          "track " + in + "/video.mp4" + camera + " --out " + (out / "t.csv").string(),
          "camera-calibrate --images " + in + " --reference " + in + "/frame.png" +
              " --reference-corner-mm 0,0,0 --reference-u 1,0,0 --reference-v 0,1,0 --out " +
              (out / "c.yaml").string()})
      expectKnownEnd(line, out);
  }
}

TEST(BoundedWork, AHugeSweepIsRefusedBeforeAnythingIsLoaded) {
  const fs::path out = freshDir("huge_sweep");
  const std::string values = "[1, 2, 3, 4, 5, 6, 7, 8, 9, 10]";
  const std::string vary = " --vary 'steps=" + values + "' --vary 'controller.horizon=" + values +
                           "' --vary 'sensor.seed=" + values +
                           "' --vary 'controller.solver.max_evaluations=" + values +
                           "' --vary 'safety.max_depth_mm=" + values + "'";
  const auto begin = std::chrono::steady_clock::now();
  const Result r = runStylet("sweep scenarios/paper/fixed_target_1.yaml" + vary + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("the sweep has 100000 combinations, beyond the limit of 10000"), std::string::npos)
      << r.output;
  EXPECT_LT(std::chrono::steady_clock::now() - begin, std::chrono::seconds(10));
}

TEST(BoundedWork, TheShapeOutputOfALongRunIsBounded) {
  const fs::path out = freshDir("long_shape");
  const Result r = runStylet(
      "run scenarios/paper/fixed_target_1.yaml --set steps=3000 --set outputs.plots=false "
      "--set outputs.max_shape_points=20000 --out " +
      out.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const auto s = summary(out);
  EXPECT_EQ(s["centerline_truncated_at_points"], 20000);
  // 20000 points, plus the final shape of 3001 points, at most.
  EXPECT_LT(fs::file_size(out / "centerline.csv"), 23001u * 80u);
}

TEST(CheckedOutput, AFailedWriteToStandardOutputIsNotSuccess) {
  EXPECT_EQ(shell(std::string(STYLET_BINARY) + " schema > /dev/full").exit_code, 1);
  EXPECT_EQ(shell(std::string(STYLET_BINARY) + " plugins > /dev/full").exit_code, 1);
}

TEST(ExitCodes, AFifoAsAScenarioIsRefusedNotWaitedOn) {
  const fs::path dir = freshDir("fifo");
  ASSERT_EQ(mkfifo((dir / "scenario.yaml").c_str(), 0644), 0);
  const auto begin = std::chrono::steady_clock::now();
  const Result r = runStylet("validate " + (dir / "scenario.yaml").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("not a regular file"), std::string::npos) << r.output;
  EXPECT_LT(std::chrono::steady_clock::now() - begin, std::chrono::seconds(10));
}

TEST(ExitCodes, ASymlinkLoopOnThePluginPathIsListedNotACrash) {
  const fs::path dir = freshDir("symlink_loop");
  fs::create_symlink(dir / "libstylet_driver_loop.so", dir / "libstylet_driver_loop.so");
  const Result r = shell("STYLET_PLUGIN_PATH=" + dir.string() + " " + STYLET_BINARY + " plugins");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("refused  " + (dir / "libstylet_driver_loop.so").string()), std::string::npos)
      << r.output;
}

}  // namespace
