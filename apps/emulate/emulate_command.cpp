#include "apps/emulate/emulate_command.hpp"

#include <csignal>
#include <cstdio>
#include <iostream>
#include <random>
#include <string>

#include "apps/emulate/emulated_plant.hpp"
#include "apps/exit_codes.hpp"
#include "apps/io/interruption.hpp"
#include "apps/run/scenario_runner.hpp"
#include "apps/scenario/scenario.hpp"
#include "hardware/bench_emulator.hpp"
#include "realtime/monotonic_clock.hpp"
#include "realtime/realtime_setup.hpp"
#include "simulation/plant_lifecycle.hpp"

namespace stylet {
namespace {

// How long a TCP client may stay connected without sending HELLO while no other connection waits.
constexpr double kSilentClientTimeoutS = 5.0;

void say(const std::string& line) { std::fprintf(stderr, "emulator: %s\n", line.c_str()); }

}  // namespace

int runEmulateCommand(const EmulateOptions& options) {
  if (options.pty == (options.tcp_port >= 0)) {
    std::cerr << "error: give exactly one of --pty and --tcp PORT\n";
    return kExitBadInput;
  }
  Scenario scenario;
  EmulatedPlant emulated;
  try {
    scenario = loadScenario(options.scenario_file, options.overrides);
    emulated = loadEmulatedPlant(scenario);
    std::mt19937_64 random(scenario.emulator.seed + 1);
    for (const std::string& text : options.faults)
      scenario.emulator.faults.push_back(parseFault(text, random));
  } catch (const ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << options.scenario_file << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  EmulatorSettings settings = scenario.emulator;
  settings.log_file = options.log_file;
  std::signal(SIGPIPE, SIG_IGN);  // a host that closes its socket is an event, not the emulator's end
  if (scenario.emulator_sched_fifo_priority > 0)  // before the plant's thread exists, which then leaves it
    say("scheduling: " + applyRealtimeSetup(scenario.emulator_sched_fifo_priority, false).scheduling);
  try {
    startPlant(*emulated.plant.plant);
    BenchEmulator emulator(*emulated.plant.plant, settings, say);
    for (const FaultEvent& f : settings.faults)
      say("will inject " + f.text + " at " + std::to_string(f.at_s) + " s after the first ENABLE");
    const double end = options.duration_s > 0.0 ? monotonicSeconds() + options.duration_s : 0.0;
    const auto stop = [&] { return interruptionRequested() || (end > 0.0 && monotonicSeconds() >= end); };
    if (options.pty) {
      PseudoTerminal pty;
      std::printf("device: %s\n", pty.slavePath().c_str());
      std::fflush(stdout);
      const std::unique_ptr<ByteLink> link = pty.takeMaster();
      say("serving " + pty.slavePath() + " (" + emulated.scenario.plant_driver + " plant behind it)");
      say("ended: " + emulator.serve(*link, stop));
    } else {
      TcpListener listener(options.tcp_port);
      std::printf("tcp: 127.0.0.1:%d\n", listener.port());
      std::fflush(stdout);
      say("listening on 127.0.0.1:" + std::to_string(listener.port()));
      int sessions = 0;
      std::unique_ptr<ByteLink> next;  // a connection that came while a silent one was served
      while (!stop() && (options.sessions == 0 || sessions < options.sessions)) {
        std::unique_ptr<ByteLink> link = next ? std::move(next) : listener.accept(0.0);
        if (!link) {
          emulator.idle(0.002);  // the device runs on with no host: watchdog, physics
          continue;
        }
        say("host connected");
        // One client at a time, but a client that sends no HELLO does not keep the device from a real host:
        // it is dropped when a newer connection comes, or after kSilentClientTimeoutS.
        const std::uint32_t hellos = emulator.hellosReceived();
        const double connected_s = monotonicSeconds();
        std::string dropped;
        const auto session_over = [&] {
          if (stop()) return true;
          if (emulator.hellosReceived() != hellos) return false;
          if (listener.pending()) dropped = "a newer connection came before this one's HELLO";
          if (monotonicSeconds() - connected_s > kSilentClientTimeoutS)
            dropped = "no HELLO within " + std::to_string(kSilentClientTimeoutS) + " s";
          return !dropped.empty();
        };
        const std::string ended = emulator.serve(*link, session_over);
        if (!dropped.empty()) {
          say("host connection dropped: " + dropped);
          if (listener.pending()) next = listener.accept(0.0);
          continue;
        }
        say("host session ended: " + ended);
        ++sessions;
      }
    }
    emulated.plant.plant->release();
  } catch (const std::exception& e) {
    std::cerr << "error: the emulator failed: " << e.what() << "\n";
    return kExitRunStopped;
  }
  return interruptionRequested() ? interruptionExitCode() : kExitOk;
}

}  // namespace stylet
