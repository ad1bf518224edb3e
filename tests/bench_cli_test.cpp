// End-to-end tests of the bench: `stylet emulate` on a pseudo-terminal, `stylet run` through the bench driver
// on it, as a user runs them: the same controller binary as the simulation, every injected fault ending in
// the safe state with its reason, the device's watchdog when the host dies, Ctrl-C, and a re-arm after a
// latched fault.

#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include "apps/scenario/plugin_keys.hpp"
#include "apps/scenario/scenario.hpp"
#include "hardware/byte_link.hpp"
#include "plugins/plugin_loader.hpp"
#include "realtime/monotonic_clock.hpp"
#include "tests/cli_helpers.hpp"
#include "tests/key_range_ends.hpp"

extern char** environ;

namespace stylet {
namespace {

using test::freshDir;
using test::runStylet;
using test::summary;
namespace fs = std::filesystem;

// A short fixed target toward tendon 1: 60 mm deep in 4 s.
const std::string kBench = "scenarios/bench/fixed_target_plus_y.yaml";
const std::string kSimulated = "scenarios/multibody/closed_loop_fixed_target_plus_y.yaml";
#ifdef STYLET_SANITIZED
constexpr bool kRealTimeBuild = false;
// The sanitized build is no real-time build: a solve may take longer than a period there, so commands live
// longer and the controller gets more time; the normal build runs with the scenario's limits.
const std::string kShort =
    " --set duration_s=4 --set reference.target_mm=[0,4,60] --set outputs.plots=false"
    " --set safety.command_lifetime_periods=10 --set safety.controller_deadline_s=0.4";
#else
constexpr bool kRealTimeBuild = true;
const std::string kShort = " --set duration_s=4 --set reference.target_mm=[0,4,60] --set outputs.plots=false";
#endif

std::string readFile(const fs::path& file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// `stylet emulate SCENARIO --pty --log FILE [extra]` in the background, until stop().
class Emulator {
 public:
  Emulator(const fs::path& dir, const std::string& extra = "", bool require_device = true) : dir_(dir) {
    fs::create_directories(dir_);
    const bool tcp = extra.find("--tcp") != std::string::npos;
    const std::string line = std::string(STYLET_BINARY) + " emulate " + kBench + (tcp ? "" : " --pty") +
                             " --log " + (dir_ / "emulator.csv").string() + " " + extra + " >" +
                             (dir_ / "emulator.out").string() + " 2>" + (dir_ / "emulator.err").string();
    // exec: the shell becomes the emulator, so its pid is the emulator's.
    const std::string exec_line = "exec " + line;
    const char* argv[] = {"/bin/sh", "-c", exec_line.c_str(), nullptr};
    EXPECT_EQ(posix_spawn(&pid_, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ), 0);
    for (int i = 0; i < 200 && device_.empty(); ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(25));
      if (!require_device && waitpid(pid_, &status_, WNOHANG) == pid_) {  // it refused its settings
        pid_ = -1;
        break;
      }
      const std::string out = readFile(dir_ / "emulator.out");
      if (out.rfind("device: ", 0) == 0 && out.find('\n') != std::string::npos)
        device_ = out.substr(8, out.find('\n') - 8);
      if (out.rfind("tcp: 127.0.0.1:", 0) == 0 && out.find('\n') != std::string::npos)
        device_ = out.substr(15, out.find('\n') - 15);  // the port
    }
    if (require_device) {
      EXPECT_FALSE(device_.empty()) << readFile(dir_ / "emulator.err");
    }
  }
  ~Emulator() { stop(); }
  const std::string& device() const { return device_; }
  // Ends it (SIGTERM) unless it ended by itself; returns its stderr. One that does not end within 10 s of
  // the signal is killed, and its status says so.
  std::string stop() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      bool ended = false;
      for (int i = 0; i < 1000 && !ended; ++i) {
        ended = waitpid(pid_, &status_, WNOHANG) == pid_;
        if (!ended) std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
      if (!ended) {
        kill(pid_, SIGKILL);
        waitpid(pid_, &status_, 0);
      }
      pid_ = -1;
    }
    return readFile(dir_ / "emulator.err");
  }
  // The wait status once stopped: it exited (0, 2, 130/143 from its own handler), or a signal ended it.
  int status() const { return status_; }
  fs::path csv() const { return dir_ / "emulator.csv"; }

 private:
  fs::path dir_;
  pid_t pid_ = -1;
  int status_ = 0;
  std::string device_;
};

struct EmulatorRow {
  double time_s;
  int enabled;
  unsigned faults;
  double setpoint_tension_N[3], tension_N[3], tip_mm[3];
};

std::vector<EmulatorRow> emulatorRows(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<EmulatorRow> rows;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) v.push_back(std::stod(cell));
    if (v.size() != 15) continue;  // a row cut off by the end
    rows.push_back(
        {v[0], int(v[1]), unsigned(v[2]), {v[6], v[7], v[8]}, {v[9], v[10], v[11]}, {v[12], v[13], v[14]}});
  }
  return rows;
}

// Every row of log.csv has the header's number of cells, and the last one is step `last_step`.
void expectIntactLog(const fs::path& run, int last_step) {
  std::ifstream in(run / "log.csv");
  std::string header, line, last;
  std::getline(in, header);
  const auto cells = [](const std::string& s) { return std::count(s.begin(), s.end(), ',') + 1; };
  int rows = 0;
  while (std::getline(in, line)) {
    EXPECT_EQ(cells(line), cells(header)) << line;
    last = line;
    ++rows;
  }
  ASSERT_GT(rows, 0);
  EXPECT_EQ(std::stoi(last.substr(0, last.find(','))), last_step);
}

std::string runOn(const Emulator& emulator, const fs::path& out, const std::string& extra = "") {
  return "run " + kBench + " --out " + out.string() + kShort + " --set plant.device=" + emulator.device() +
         extra;
}

TEST(BenchCli, TheSameControllerBinaryReachesTheTargetDirectlyAndThroughTheEmulator) {
  const fs::path dir = freshDir("bench_same_binary", true);
  const auto direct = runStylet("run " + kSimulated + " --out " + (dir / "direct").string() + kShort);
  ASSERT_EQ(direct.exit_code, 0) << direct.output;
  // Under the sanitizers a solve can outlast the device's 100 ms watchdog (twice in a row in one CI run): the
  // watchdog has its own tests, so here the device waits a second there.
  Emulator emulator(dir / "emulator", kRealTimeBuild ? "" : "--set emulator.device.watchdog_ms=1000");
  const auto bench = runStylet(runOn(emulator, dir / "bench"));
  const std::string emulator_log = emulator.stop();
  ASSERT_EQ(bench.exit_code, 0) << bench.output << emulator_log;
  const auto d = summary(dir / "direct"), b = summary(dir / "bench");
  EXPECT_EQ(b["state"], "finished");
  EXPECT_EQ(d["plugins_sha256"]["controller"], b["plugins_sha256"]["controller"]);
  EXPECT_EQ(b["plugins_sha256"]["controller"].get<std::string>().size(), 64u);
  EXPECT_NE(d["plugins_sha256"]["plant_driver"], b["plugins_sha256"]["plant_driver"]);
  EXPECT_LT(d["final_error_mm"].get<double>(), 0.5);
  // The true tip (the plant behind the emulator) ends within 1 mm of the simulated run's, in the real-time
  // build: under the sanitizers host and plant run slower than real time, so a bench run there is no measure
  // of a bench (it still runs every path below).
  if (kRealTimeBuild) {
    EXPECT_LT(b["final_error_mm"].get<double>(), 0.5);
    const std::vector<EmulatorRow> rows = emulatorRows(emulator.csv());
    ASSERT_FALSE(rows.empty());
    const std::vector<double> final_direct = d["final_position_mm"];
    // At the emulator's row nearest the bench run's last step, on the device's clock. Its plant steps every
    // 5 ms; on a busy machine a step may come late by as much as the host's own loop was (its measured
    // jitter), so the nearest row is looked for within that, not within a fixed window.
    std::ifstream log(dir / "bench" / "log.csv");
    std::string line, last;
    while (std::getline(log, line)) last = line;
    const double last_time = std::stod(last.substr(last.find(',') + 1));
    const EmulatorRow* nearest = &rows.front();
    for (const EmulatorRow& r : rows)
      if (std::abs(r.time_s - last_time) < std::abs(nearest->time_s - last_time)) nearest = &r;
    const double late_s = b["realtime"]["loop_jitter_ms"]["max"].get<double>() / 1e3;
    EXPECT_LE(std::abs(nearest->time_s - last_time), 0.003 + late_s) << "loop late by " << late_s << " s";
    EXPECT_LT(std::hypot(nearest->tip_mm[0] - final_direct[0], nearest->tip_mm[1] - final_direct[1],
                         nearest->tip_mm[2] - final_direct[2]),
              1.0);
  }
  // The tracker's tip comes with its age (protocol STATE tip_age_us): its 33 ms latency plus up to a frame
  // (30 Hz) and a STATE period (5 ms) since; the simulated plant's tip is current.
  EXPECT_GE(b["final_tip_age_s"].get<double>(), 0.033 - 1e-6);
  EXPECT_LE(b["final_tip_age_s"].get<double>(), 0.033 + 1.0 / 30.0 + 0.005 + 1e-6);
  EXPECT_EQ(d["final_tip_age_s"].get<double>(), 0.0);
  // Paced by the device's clock: real time, jitter measured, no command applied twice.
  EXPECT_EQ(b["realtime"]["pacing"], "device");
  EXPECT_GE(b["wall_time_s"].get<double>(), 0.95 * b["simulated_time_s"].get<double>());
  EXPECT_EQ(b["realtime"]["loop_jitter_ms"]["steps"], b["steps"]);
  EXPECT_NE(emulator_log.find("commands applied " + std::to_string(b["steps"].get<int>()) + ", refused 0"),
            std::string::npos)
      << emulator_log;
  const std::string events = readFile(dir / "bench" / "events.log");
  for (const char* transition :
       {"configure: done", "activate: done", "release: done", "deactivate: done", "cleanup: done"})
    EXPECT_NE(events.find(transition), std::string::npos) << transition << "\n" << events;
  expectIntactLog(dir / "bench", b["steps"].get<int>());
  // stylet bench-compare says the same, from the run folders.
  fs::copy_file(emulator.csv(), dir / "bench" / "emulator.csv");
  const auto compared =
      runStylet("bench-compare " + (dir / "bench").string() + " " + (dir / "direct").string() +
                (kRealTimeBuild ? " --max-difference-mm 1" : ""));
  EXPECT_EQ(compared.exit_code, 0) << compared.output;
  EXPECT_NE(compared.output.find(" yes "), std::string::npos) << compared.output;
  EXPECT_NE(compared.output.find("tracked - sim then"), std::string::npos) << compared.output;
  fs::remove(dir / "bench" / "emulator.csv");
  const auto missing =
      runStylet("bench-compare " + (dir / "bench").string() + " " + (dir / "direct").string());
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("emulator.csv: cannot be read"), std::string::npos) << missing.output;
}

// The scenario's bench driver, configured and activated.
std::unique_ptr<PlantDriver> activeDriver(const Scenario& s) {
  auto plant = loadDriverPlugin(s.plant_driver, s.plant_config);
  plant->configure();
  plant->activate();
  return plant;
}

// The loop paces itself on the device's STATEs. A host that reads late, after the next deadline has passed
// (a stalled machine: this VM stalls 15-33 ms now and then), must start its next period with the next STATE,
// not return at once with the one it just read (the run then stopped: "plant clock did not advance").
TEST(BenchCli, AfterALateReadTheNextPeriodBeginsWithANewerState) {
  const fs::path dir = freshDir("bench_late_read", true);
  Emulator emulator(dir / "emulator");
  const Scenario s = loadScenario(kBench, {"plant.device=" + emulator.device()});
  const auto plant = activeDriver(s);
  plant->readMeasurement();
  for (int k = 0; k < 4; ++k) {
    plant->advance(s.sample_time_s);
    std::this_thread::sleep_for(std::chrono::milliseconds(70));  // past the next 50 ms deadline
    // Read until every STATE sent meanwhile is in (a read takes what has arrived, a chunk at a time).
    double late_s = plant->readMeasurement().time_s;
    for (double again_s = -1.0; again_s != late_s;) {
      again_s = late_s;
      late_s = plant->readMeasurement().time_s;
    }
    plant->advance(s.sample_time_s);
    EXPECT_GT(plant->readMeasurement().time_s, late_s) << k;
  }
  plant->deactivate();
  plant->cleanup();
  emulator.stop();
}

// The run's first step begins on a STATE that arrives after the first read was asked for, not on the one the
// host already had (up to a state period old, by the phase at which activation ended): the first command then
// follows the device's clock by the link's round trip. The last STATE before the read came during activate().
TEST(BenchCli, TheFirstReadOfARunWaitsForTheNextState) {
  const fs::path dir = freshDir("bench_first_read", true);
  Emulator emulator(dir / "emulator");
  const auto plant = activeDriver(loadScenario(kBench, {"plant.device=" + emulator.device()}));
  const double asked_s = monotonicSeconds();
  const Measurement first = plant->readMeasurement();
  EXPECT_GE(first.host_time_s, asked_s);
  plant->deactivate();
  plant->cleanup();
  emulator.stop();
}

// The tracker's last tip is compared with the simulated tip of the moment the tracker acquired it (the run's
// end less the tip's age), between the simulated run's logged steps; the column before compares it with the
// simulated tip at the end. A bench run made of a simulated one: its final tip is the simulated tip of 1.5
// steps before the end, 75 ms old.
TEST(BenchCompare, TheTrackedTipIsComparedWithTheSimulatedOneWhenTheTrackerAcquiredIt) {
  const fs::path dir = freshDir("bench_compare_tip_age", true);
  const auto r = runStylet(
      "run scenarios/multibody/closed_loop_moving_target.yaml --set duration_s=0.5 --set outputs.plots=false "
      "--out " +
      (dir / "sim").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  fs::copy(dir / "sim", dir / "bench");
  std::vector<std::vector<double>> tips;  // x, y, z of each logged step
  std::ifstream log(dir / "sim" / "log.csv");
  std::string line;
  std::getline(log, line);
  while (std::getline(log, line)) {
    std::stringstream cells(line);
    std::string cell;
    std::vector<double> row;
    for (int column = 0; column < 5 && std::getline(cells, cell, ','); ++column)
      row.push_back(std::stod(cell));
    tips.push_back({row[2], row[3], row[4]});
  }
  ASSERT_EQ(tips.size(), 11u);
  std::vector<double> tracked(3), end = tips.back();
  for (int i = 0; i < 3; ++i) tracked[static_cast<std::size_t>(i)] = 0.5 * (tips[8][i] + tips[9][i]);
  nlohmann::json bench = summary(dir / "bench");
  bench["final_tip_age_s"] = 0.075;
  bench["final_position_mm"] = tracked;
  std::ofstream(dir / "bench" / "summary.json") << bench.dump(2);
  std::ofstream(dir / "bench" / "emulator.csv")
      << "t,1,2,3,4,5,6,7,8,9,10,11,x,y,z\n"
      << "0.5,0,0,0,0,0,0,0,0,0,0,0," << end[0] << ',' << end[1] << ',' << end[2] << "\n";
  const auto compared = runStylet("bench-compare " + (dir / "bench").string() + " " + (dir / "sim").string());
  ASSERT_EQ(compared.exit_code, 0) << compared.output;
  std::stringstream row(compared.output.substr(compared.output.find("\nbench ") + 1));
  std::string name, same;
  double bench_error = 0, sim_error = 0, tracked_minus_sim = 0, tracked_then = 0, true_minus_sim = 0;
  row >> name >> same >> bench_error >> sim_error >> tracked_minus_sim >> tracked_then >> true_minus_sim;
  EXPECT_EQ(name, "bench") << compared.output;
  const double trailing = std::hypot(end[0] - tracked[0], end[1] - tracked[1], end[2] - tracked[2]);
  EXPECT_GT(trailing, 1.0);  // 75 ms at 20 mm/s
  EXPECT_NEAR(tracked_minus_sim, trailing, 0.001) << compared.output;
  EXPECT_LT(tracked_then, 0.001) << compared.output;
  EXPECT_LT(true_minus_sim, 0.001) << compared.output;
}

struct FaultCase {
  const char* name;
  const char* fault;
  const char* reason;  // in stop_reason
  double detect_s;     // how long detection may take after the fault begins (or becomes detectable)
};

class BenchFault : public ::testing::TestWithParam<FaultCase> {};

TEST_P(BenchFault, EndsInTheSafeStateWithItsReasonAndAnIntactLog) {
  const FaultCase& c = GetParam();
  const fs::path dir = freshDir(std::string("bench_fault_") + c.name, true);
  Emulator emulator(dir / "emulator", std::string("--fault ") + c.fault);
  const auto run = runStylet(runOn(emulator, dir / "run"));
  const std::string emulator_log = emulator.stop();
  EXPECT_EQ(run.exit_code, 1) << run.output << emulator_log;
  const auto s = summary(dir / "run");
  EXPECT_EQ(s["state"], "stopped");
  const std::string reason = s["stop_reason"];
  EXPECT_NE(reason.find(c.reason), std::string::npos) << reason;
  EXPECT_NE(run.output.find(c.reason), std::string::npos) << run.output;  // said on stderr too
  expectIntactLog(dir / "run", s["steps"].get<int>());
  // On the device: tensions released (setpoints 0, actuators disabled) within detection + one period.
  const std::size_t at = emulator_log.find("fault injected");
  ASSERT_NE(at, std::string::npos) << emulator_log;
  const double injected_s = std::stod(emulator_log.substr(emulator_log.rfind("t=", at) + 2));
  // A stuck load cell is found once the commanded tension leaves its held reading by more than the host's
  // tolerance (safety.tension_tolerance_N, 1 N), which the rate-limited command takes a step or two to do.
  const bool from_disagreement = std::string(c.name) == "tension_stuck";
  double detectable_s = from_disagreement ? -1.0 : injected_s, held_N = 0.0, safe_s = -1.0;
  for (const EmulatorRow& r : emulatorRows(emulator.csv())) {
    if (r.time_s < injected_s) {
      held_N = r.tension_N[0];  // tendon 1's reading when it stuck
      continue;
    }
    if (detectable_s < 0.0 && std::abs(r.setpoint_tension_N[0] - held_N) > 1.0) detectable_s = r.time_s;
    const bool released = r.enabled == 0 && r.setpoint_tension_N[0] == 0 && r.setpoint_tension_N[1] == 0 &&
                          r.setpoint_tension_N[2] == 0;
    if (released) {
      safe_s = r.time_s;
      // A plant step held up on a busy machine can log no row between the command that made the stuck cell
      // detectable and the release (the stop's reason, checked above, says it was seen): then it was
      // detectable no later than this row.
      if (detectable_s < 0.0) detectable_s = safe_s;
      break;
    }
  }
  if (std::string(c.name) != "die") {  // a dead emulator logs nothing more
    ASSERT_GE(safe_s, 0.0) << "the device never reached its safe state\n" << emulator_log;
    ASSERT_GE(detectable_s, 0.0) << "the fault never became detectable\n" << emulator_log;
    // Detection, one period, the link's round trip, and the lateness the host's own loop measured in this
    // run: on a busy machine the step that sees the fault begins late by that much.
    const double late_s = s["realtime"].contains("loop_jitter_ms")
                              ? s["realtime"]["loop_jitter_ms"]["max"].get<double>() / 1e3
                              : 0.0;
    EXPECT_LE(safe_s - detectable_s, c.detect_s + 0.05 + 0.02 + late_s)
        << emulator_log << "loop late by " << late_s << " s";
  }
}

INSTANTIATE_TEST_SUITE_P(
    EveryFault, BenchFault,
    ::testing::Values(FaultCase{"link_drop", "link_drop@1", "silent", 0.1},
                      FaultCase{"corrupt_bytes", "corrupt_bytes@1:0.05", "corrupting frames", 0.1},
                      FaultCase{"delay_frames", "delay_frames@1:0.3", "silent", 0.1},
                      FaultCase{"stale_state", "stale_state@1", "stale state", 0.1},
                      FaultCase{"clock_stop", "clock_stop@1", "clock has not advanced", 0.1},
                      FaultCase{"clock_back", "clock_back@1:0.5", "clock ran backwards", 0.1},
                      FaultCase{"clock_jump", "clock_jump@1:0.5", "clock jumped", 0.1},
                      FaultCase{"tension_stuck", "tension_stuck@0:1", "disagree with the commanded", 0.3},
                      FaultCase{"tension_overshoot", "tension_overshoot@0:1.6", "tension limit", 0.3},
                      FaultCase{"motor_stall", "motor_stall@1", "motor stall", 0.1},
                      FaultCase{"tracker_lost", "tracker_lost@1", "more than max_tip_age_s", 0.5},
                      FaultCase{"die", "die@1", "closed", 0.1}),
    [](const ::testing::TestParamInfo<FaultCase>& param) { return std::string(param.param.name); });

// The device says in its handshake how fast its tension loops follow; the host enforces that and tells the
// controller, which plans within it, so no command is clamped and none changes faster.
TEST(BenchCli, TheDevicesTensionRateReachesTheController) {
  const fs::path dir = freshDir("bench_device_rate", true);
  const std::string rate = " --set emulator.device.max_tension_rate_N_per_s=6";  // 0.3 N per 50 ms step
  Emulator emulator(dir / "emulator",
                    rate + (kRealTimeBuild ? "" : " --set emulator.device.watchdog_ms=1000"));
  const auto bench = runStylet(runOn(emulator, dir / "bench"));
  const std::string emulator_log = emulator.stop();
  ASSERT_EQ(bench.exit_code, 0) << bench.output << emulator_log;
  const std::string events = readFile(dir / "bench" / "events.log");
  EXPECT_NE(events.find("max_tension_rate_N_per_s inf -> 6"), std::string::npos) << events;
  const auto b = summary(dir / "bench");
  EXPECT_EQ(b["safety_clamped_steps"], 0);
  double largest_N = 0.0;
  for (const auto& tendon : b["tension_smoothness"]["tendons"])
    largest_N = std::max(largest_N, tendon["largest_step_change_N"].get<double>());
  EXPECT_LE(largest_N, 0.3 + 1e-9);
  EXPECT_GT(largest_N, 0.25);  // the device's bound, not the controller's own 1 N, held the change
}

TEST(BenchCli, DuplicatedFramesAreHarmlessAndNoCommandIsAppliedTwice) {
  const fs::path dir = freshDir("bench_duplicates", true);
  // Under the sanitizers a solve can outlast the 100 ms watchdog, which this test is not about.
  Emulator emulator(dir / "emulator", std::string("--fault duplicate_frames@0.5+1.5") +
                                          (kRealTimeBuild ? "" : " --set emulator.device.watchdog_ms=1000"));
  const auto run = runStylet(runOn(emulator, dir / "run"));
  const std::string emulator_log = emulator.stop();
  ASSERT_EQ(run.exit_code, 0) << run.output << emulator_log;
  const auto s = summary(dir / "run");
  EXPECT_EQ(s["state"], "finished");
  const std::string applied = "commands applied " + std::to_string(s["steps"].get<int>()) + ", refused ";
  const std::size_t at = emulator_log.find(applied);
  ASSERT_NE(at, std::string::npos) << emulator_log;
  EXPECT_GT(std::stoi(emulator_log.substr(at + applied.size())), 10) << emulator_log;  // the copies, refused
}

TEST(BenchCli, WhenTheHostDiesTheDevicesWatchdogReleasesTheTendons) {
  const fs::path dir = freshDir("bench_host_dies", true);
  Emulator emulator(dir / "emulator");
  const auto started = test::shell("(" + std::string(STYLET_BINARY) + " " + runOn(emulator, dir / "run") +
                                   " >/dev/null 2>&1 & echo $! > " + (dir / "host.pid").string() + ")");
  ASSERT_EQ(started.exit_code, 0);
  const auto loggedRows = [&] {
    std::ifstream in(dir / "run" / "log.csv");
    return std::count(std::istreambuf_iterator<char>(in), {}, '\n') - 1;
  };
  for (int i = 0; i < 200 && loggedRows() < 25; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const pid_t host = std::stoi(readFile(dir / "host.pid"));
  ASSERT_EQ(kill(host, SIGKILL), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  const std::string emulator_log = emulator.stop();
  // The firmware's command expiry (two periods) or its 100 ms watchdog, whichever fires first.
  EXPECT_NE(emulator_log.find(" latched; tensions released, stage stopped"), std::string::npos)
      << emulator_log;
  const std::vector<EmulatorRow> rows = emulatorRows(emulator.csv());
  ASSERT_FALSE(rows.empty());
  const EmulatorRow& last = rows.back();
  EXPECT_EQ(last.enabled, 0);
  EXPECT_NE(last.faults & (0x01u | 0x80u), 0u);  // watchdog or command expired
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(last.setpoint_tension_N[i], 0.0);
    EXPECT_LT(last.tension_N[i], 0.05);
  }
  // What the host logged before it died is whole.
  std::ifstream log(dir / "run" / "log.csv");
  std::string header, line;
  std::getline(log, header);
  int rows_logged = 0;
  while (std::getline(log, line)) ++rows_logged;
  EXPECT_GT(rows_logged, 20);
}

TEST(BenchCli, CtrlCIsASafeStopThatLeavesTheDeviceDisabledNotFaulted) {
  const fs::path dir = freshDir("bench_ctrl_c", true);
  Emulator emulator(dir / "emulator");
  const auto r = test::shell(std::string(STYLET_BINARY) + " " + runOn(emulator, dir / "run") +
                             " & pid=$!; sleep 1.5; kill -INT $pid; wait $pid");
  const std::string emulator_log = emulator.stop();
  EXPECT_EQ(r.exit_code, 130) << r.output;
  EXPECT_EQ(summary(dir / "run")["state"], "interrupted");
  EXPECT_TRUE(summary(dir / "run")["safe_state_reached"].get<bool>());
  const std::vector<EmulatorRow> rows = emulatorRows(emulator.csv());
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows.back().enabled, 0);
  EXPECT_EQ(rows.back().faults, 0u);
  EXPECT_NE(emulator_log.find("faults latched: none"), std::string::npos) << emulator_log;
}

TEST(BenchCli, AfterADroppedLinkTheLatchedWatchdogNeedsAPersonsRearm) {
  const fs::path dir = freshDir("bench_rearm", true);
  // Under the sanitizers a solve can outlast the device's 100 ms watchdog, and the re-armed run would latch
  // it again (one CI run did): there the device waits a second and the link stays down long enough to latch
  // it.
  Emulator emulator(dir / "emulator", kRealTimeBuild
                                          ? "--fault link_drop@1+0.3"
                                          : "--fault link_drop@1+1.5 --set emulator.device.watchdog_ms=1000");
  const auto first = runStylet(runOn(emulator, dir / "first"));
  EXPECT_EQ(first.exit_code, 1) << first.output;
  std::this_thread::sleep_for(std::chrono::milliseconds(kRealTimeBuild ? 400 : 1600));  // the link is back
  const auto second = runStylet(runOn(emulator, dir / "second"));
  EXPECT_EQ(second.exit_code, 1) << second.output;
  // The link's loss latched the watchdog or the expiry of the last command, whichever fired first.
  EXPECT_NE(second.output.find("the device has latched faults ("), std::string::npos) << second.output;
  EXPECT_NE(second.output.find("--set plant.rearm=true"), std::string::npos) << second.output;
  const auto third = runStylet(runOn(emulator, dir / "third", " --set plant.rearm=true"));
  const std::string emulator_log = emulator.stop();
  EXPECT_EQ(third.exit_code, 0) << third.output << emulator_log;
  EXPECT_NE(emulator_log.find("re-armed: "), std::string::npos) << emulator_log;
}

// Subcommands with no business moving hardware refuse the bench driver unless a person passes the flag.
TEST(BenchCli, CompareCalibrateAndSweepRefuseHardwareWithoutTheFlag) {
  const fs::path dir = freshDir("bench_refused", true);
  const std::string device = " --set plant.device=/nonexistent/tty";
  for (const std::string& line :
       {"compare tests/hardware_scenarios/bench_open_loop.yaml --out " + (dir / "compare").string() + device,
        "calibrate tests/hardware_scenarios/bench_calibration.yaml --out " + (dir / "calibrate").string() +
            device,
        "sweep " + kBench + " --vary controller.horizon=[10,20] --out " + (dir / "sweep").string() +
            device}) {
    const auto r = runStylet(line);
    EXPECT_EQ(r.exit_code, 2) << line << "\n" << r.output;
    EXPECT_NE(r.output.find("the plant is hardware"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("pass --allow-hardware"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("cannot open"), std::string::npos) << "the device was opened: " << r.output;
  }
  EXPECT_FALSE(fs::exists(dir / "compare")) << "a refused compare claims no folder";
}

// Every emulator key and every bench-driver key at each end of its documented range: the emulator refuses
// the value (exit 2, naming the key) or serves a run that ends with its reason; neither crashes or hangs.
TEST(BenchCli, EveryEmulatorAndDriverKeyAtTheEndsOfItsRange) {
  const fs::path dir = freshDir("bench_range_walk", true);
  int walked = 0;
  for (const KeySpec& key : documentedScenarioKeys()) {
    const bool emulator_key = key.path.rfind("emulator.", 0) == 0;
    if (!emulator_key &&
        !(key.path.rfind("plant.", 0) == 0 && test::appliesWhen(key, "plant.driver", "bench")))
      continue;
    for (const std::string& value : test::rangeEnds(key)) {
      const fs::path case_dir = dir / std::to_string(walked++);
      const std::string setting = " --set '" + key.path + "=" + value + "'";
      const std::string what = key.path + "=" + value;
      Emulator emulator(case_dir / "emulator", emulator_key ? setting : "", false);
      if (emulator.device().empty()) {  // refused at start
        emulator.stop();
        EXPECT_TRUE(WIFEXITED(emulator.status()) && WEXITSTATUS(emulator.status()) == 2) << what;
        EXPECT_NE(readFile(case_dir / "emulator" / "emulator.err").find(key.path), std::string::npos) << what;
        continue;
      }
      const auto run = runStylet("run " + kBench + " --out " + (case_dir / "run").string() + kShort +
                                 " --set duration_s=0.5 --set plant.device=" + emulator.device() + setting);
      const std::string log = emulator.stop();
      EXPECT_TRUE(run.exit_code == 0 || run.exit_code == 1 || run.exit_code == 2)
          << what << ": " << run.exit_code << "\n"
          << run.output;
      if (fs::exists(case_dir / "run" / "summary.json")) {
        EXPECT_NE(summary(case_dir / "run")["state"], "running") << what;
      }
      const int status = emulator.status();
      EXPECT_TRUE(WIFEXITED(status) && (WEXITSTATUS(status) == 0 || WEXITSTATUS(status) == 143))
          << what << ": the emulator ended with " << (WIFSIGNALED(status) ? "signal " : "status ")
          << (WIFSIGNALED(status) ? WTERMSIG(status) : WEXITSTATUS(status)) << "\n"
          << log;
    }
  }
  EXPECT_GT(walked, 50);
}

// A command lifetime beyond the device's validity bound (2 s) is stopped by the driver before it is sent,
// naming the key to change, not reported as the device's refusal "beyond the device's limits".
TEST(BenchCli, ACommandLifetimeBeyondTheDevicesBoundNamesTheKey) {
  const fs::path dir = freshDir("bench_lifetime", true);
  Emulator emulator(dir / "emulator");
  const auto r = runStylet(runOn(emulator, dir / "run", " --set safety.command_lifetime_periods=100"));
  const std::string emulator_log = emulator.stop();
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("beyond the 2.000000 s the device accepts"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("lower safety.command_lifetime_periods"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(tensions released, insertion stopped)"), std::string::npos) << r.output;
  EXPECT_NE(emulator_log.find("refused 0"), std::string::npos) << emulator_log;
}

// The bench cannot reset itself: a sweep on it of more than one run is refused unless a person confirms each
// run's start, and it stops at the first run not confirmed (before, each run began where the last ended).
TEST(BenchCli, ASweepOnTheBenchStartsEachRunOnlyWhenAPersonConfirms) {
  const fs::path dir = freshDir("bench_sweep_confirm", true);
  const std::string sweep =
      "sweep " + kBench + " --vary controller.horizon=[10,12,14] --allow-hardware" + kShort;
  const auto refused =
      runStylet(sweep + " --out " + (dir / "refused").string() + " --set plant.device=/nonexistent/tty");
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find("cannot reset itself"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("--confirm-start-state"), std::string::npos) << refused.output;
  EXPECT_EQ(refused.output.find("cannot open"), std::string::npos)
      << "the device was opened: " << refused.output;
  Emulator emulator(dir / "emulator");
  const auto r = test::shell("printf 'yes\\nno\\n' | " + std::string(STYLET_BINARY) + " " + sweep +
                             " --confirm-start-state --out " + (dir / "sweep").string() +
                             " --set plant.device=" + emulator.device());
  emulator.stop();
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("run 001 on bench: put the stylet at its start state"), std::string::npos)
      << r.output;
  EXPECT_NE(
      r.output.find("sweep: run 002 not started: the answer was 'no', not yes; the sweep stops here (1 of 3"),
      std::string::npos)
      << r.output;
  EXPECT_TRUE(fs::exists(dir / "sweep" / "runs" / "001" / "summary.json"));
  EXPECT_FALSE(fs::exists(dir / "sweep" / "runs" / "002"));
}

// With the flag, an open-loop profile on the bench runs through the host's safety layer: the supervisor stops
// it where it leaves the workspace, and the device ends released.
TEST(BenchCli, AnAllowedCompareOnTheBenchIsStoppedWhereTheProfileLeavesTheWorkspace) {
  const fs::path dir = freshDir("bench_compare", true);
  Emulator emulator(dir / "emulator");
  const auto r = runStylet("compare tests/hardware_scenarios/bench_open_loop.yaml --allow-hardware --out " +
                           (dir / "run").string() + " --set plant.device=" + emulator.device());
  const std::string emulator_log = emulator.stop();
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("stopped safely: bench_open_loop: tip at"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("left the workspace box"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(tensions released, insertion stopped)"), std::string::npos) << r.output;
  EXPECT_NE(emulator_log.find("refused 0"), std::string::npos) << "every command was valid: " << emulator_log;
}

// The device's clock counts from when it powered up (here 1.5 s before the run): a profile that waits a
// second must still not have inserted half a second into the run.
TEST(BenchCli, AnOpenLoopProfileOnTheBenchPlaysOnTheRunsClock) {
  const fs::path dir = freshDir("bench_compare_clock", true);
  Emulator emulator(dir / "emulator");
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  const auto r =
      runStylet("compare tests/hardware_scenarios/bench_open_loop_waits.yaml --allow-hardware --out " +
                (dir / "run").string() + " --set plant.device=" + emulator.device());
  emulator.stop();
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream csv(dir / "run" / "compare.csv");
  std::string line;
  std::getline(csv, line);
  ASSERT_EQ(line.rfind("time_s,stage_mm,", 0), 0u) << line;
  double last_time_s = -1.0, last_stage_mm = 0.0;
  while (std::getline(csv, line)) {
    const double time_s = std::stod(line), stage_mm = std::stod(line.substr(line.find(',') + 1));
    // The stage may lag its command by a state period or two; before 1 s nothing was commanded.
    if (time_s <= 1.0) {
      EXPECT_LT(std::abs(stage_mm), 0.05) << "at run time " << time_s << " s";
    }
    last_time_s = time_s, last_stage_mm = stage_mm;
  }
  EXPECT_NEAR(last_time_s, 1.5, 1e-9);
  EXPECT_GT(last_stage_mm, 7.0);  // 20 mm/s from 1 s: about 10 mm at 1.5 s (less the motor's lag)
  EXPECT_LT(last_stage_mm, 10.5);
}

// This test's process holds the port as a first host would; a second host must be refused before it sends
// anything (its handshake would end the first one's session and take the device).
TEST(BenchCli, ASecondHostOnTheSamePortIsRefusedNamingTheHolder) {
  const fs::path dir = freshDir("bench_second_host", true);
  Emulator emulator(dir / "emulator");
  {
    const std::unique_ptr<ByteLink> first_host = openSerialPort(emulator.device(), 115200);
    const auto r = runStylet("run " + kBench + " --out " + (dir / "second").string() + kShort +
                             " --set plant.device=" + emulator.device());
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("in use by another host, process " + std::to_string(getpid())), std::string::npos)
        << r.output;
  }
  // Released with its holder: the next host gets the port.
  const auto r = runStylet("run " + kBench + " --out " + (dir / "after").string() + kShort +
                           " --set plant.device=" + emulator.device());
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

// A client that connects and says nothing must not keep the emulator from the real host.
TEST(BenchCli, ASilentTcpClientDoesNotKeepTheEmulatorFromTheRealHost) {
  const fs::path dir = freshDir("bench_silent_client", true);
  Emulator emulator(dir / "emulator", "--tcp 0");
  ASSERT_FALSE(emulator.device().empty());
  const std::unique_ptr<ByteLink> silent = connectTcp("127.0.0.1", std::stoi(emulator.device()), 1.0);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the emulator is serving it now
  const auto r = runStylet(
      "run " + kBench + " --out " + (dir / "run").string() + kShort +
      " --set plant.connection=tcp --set plant.host=127.0.0.1 --set plant.port=" + emulator.device());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const std::string emulator_log = emulator.stop();
  EXPECT_NE(emulator_log.find("host connection dropped: a newer connection came before this one's HELLO"),
            std::string::npos)
      << emulator_log;
}

TEST(BenchCli, BadBenchInputIsNamed) {
  const fs::path dir = freshDir("bench_bad_input", true);
  auto r = runStylet("run " + kBench + " --out " + (dir / "a").string() + kShort);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("device: no serial port given"), std::string::npos) << r.output;
  r = runStylet("run " + kBench + " --out " + (dir / "b").string() + kShort +
                " --set plant.device=/nonexistent/tty");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/tty: cannot open"), std::string::npos) << r.output;
  r = runStylet("run " + kBench + " --out " + (dir / "c").string() + kShort + " --set plant.baud_rate=12345");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("plant.baud_rate"), std::string::npos) << r.output;
  r = runStylet("emulate scenarios/paper/fixed_target_1.yaml --pty");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("emulator.plant_scenario"), std::string::npos) << r.output;
  r = runStylet("emulate " + kBench + " --pty --fault stall@1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("unknown kind 'stall'"), std::string::npos) << r.output;
  r = runStylet("emulate " + kBench + " --pty --tcp 0");
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

}  // namespace
}  // namespace stylet

namespace stylet {
namespace {

TEST(RealtimeCli, WallClockPacingRunsASimulatedPlantInRealTimeAndReportsItsJitter) {
  const fs::path out = freshDir("realtime_wall_clock");
  const auto r =
      runStylet("run scenarios/paper/fixed_target_1.yaml --out " + out.string() +
                " --set steps=20 --set realtime.pacing=wall_clock --set realtime.sched_fifo_priority=10 "
                "--set outputs.plots=false");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto s = summary(out);
  EXPECT_EQ(s["realtime"]["pacing"], "wall_clock");
  EXPECT_GE(s["wall_time_s"].get<double>(), 0.95);  // 20 periods of 50 ms
  EXPECT_EQ(s["realtime"]["loop_jitter_ms"]["steps"], 20);
  EXPECT_EQ(s["realtime"]["deadline_misses"], 0);
  const std::string scheduling = s["realtime"]["scheduling"];
  EXPECT_TRUE(scheduling == "SCHED_FIFO priority 10" || scheduling.rfind("refused: ", 0) == 0) << scheduling;
  EXPECT_NE(readFile(out / "events.log").find("scheduling: "), std::string::npos);
  // Without pacing the same run takes a fraction of that.
  const fs::path fast = freshDir("realtime_none");
  ASSERT_EQ(runStylet("run scenarios/paper/fixed_target_1.yaml --out " + fast.string() +
                      " --set steps=20 --set outputs.plots=false")
                .exit_code,
            0);
  EXPECT_EQ(summary(fast)["realtime"]["pacing"], "none");
  EXPECT_LT(summary(fast)["wall_time_s"].get<double>(), 0.5 * s["wall_time_s"].get<double>());
}

}  // namespace
}  // namespace stylet
