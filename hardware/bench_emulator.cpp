#include "hardware/bench_emulator.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <random>
#include <stdexcept>

#include "hardware/monotonic_clock.hpp"

namespace stylet {

struct BenchEmulator::Impl {
  Impl(PlantDriver& plant, const EmulatorSettings& settings, EmulatorEvents sink)
      : s(settings),
        events(std::move(sink)),
        actuators(plant, settings.dynamics),
        random(settings.seed),
        started(settings.faults.size(), false) {
    firmware = std::make_unique<BenchFirmware>(
        s.device, actuators, [this](const std::uint8_t* bytes, std::size_t size) { outgoing(bytes, size); },
        [this](std::uint64_t time_us, const std::string& what) { say(1e-6 * double(time_us), "firmware: " + what); });
    if (!s.log_file.empty()) {
      log = std::fopen(s.log_file.c_str(), "w");
      if (log == nullptr) throw std::runtime_error(s.log_file + ": cannot create the emulator log");
      std::fprintf(log,
                   "time_s,enabled,faults,setpoint_speed_mm_per_s,motor_mm,stage_mm,setpoint_tension_1_N,"
                   "setpoint_tension_2_N,setpoint_tension_3_N,tension_1_N,tension_2_N,tension_3_N,tip_x_mm,"
                   "tip_y_mm,tip_z_mm\n");
    }
    start_s = monotonicSeconds();
  }
  ~Impl() {
    if (log != nullptr) std::fclose(log);
  }

  double deviceS() const { return monotonicSeconds() - start_s; }
  void say(double t, const std::string& what) {
    char stamp[32];
    std::snprintf(stamp, sizeof(stamp), "t=%.3f s: ", t);
    if (events) events(stamp + what);
  }
  // Fault time counts from the first ENABLE, so that "@3" lands three seconds into a run.
  const FaultEvent* active(FaultKind kind) const {
    if (first_enable_s < 0.0) return nullptr;
    const double t = deviceS() - first_enable_s;
    for (const FaultEvent& f : s.faults)
      if (f.kind == kind && f.activeAt(t)) return &f;
    return nullptr;
  }
  void corrupt(std::vector<std::uint8_t>& bytes) {
    const FaultEvent* f = active(FaultKind::corrupt_bytes);
    if (f == nullptr) return;
    std::bernoulli_distribution flip(f->value);
    for (std::uint8_t& b : bytes)
      if (flip(random)) b ^= static_cast<std::uint8_t>(1u << (random() % 8));
  }
  void outgoing(const std::uint8_t* data, std::size_t size) {
    if (link == nullptr || active(FaultKind::link_drop)) return;
    std::vector<std::uint8_t> bytes(data, data + size);
    corrupt(bytes);
    const int copies = active(FaultKind::duplicate_frames) ? 2 : 1;
    for (int c = 0; c < copies; ++c) {
      if (const FaultEvent* delay = active(FaultKind::delay_frames))
        delayed.push_back({deviceS() + delay->value, bytes});
      else
        writeNow(bytes);
    }
  }
  void writeNow(const std::vector<std::uint8_t>& bytes) {
    try {
      link->write(bytes.data(), bytes.size(), 0.0);
    } catch (const LinkError& e) {
      // A UART loses what nobody reads; a socket that fails has lost its host.
      if (std::string(e.what()).find("took no bytes") == std::string::npos) ended = e.what();
    }
  }
  void incoming(const std::uint8_t* data, std::size_t size) {
    if (active(FaultKind::link_drop)) return;
    std::vector<std::uint8_t> bytes(data, data + size);
    corrupt(bytes);
    const auto now_us = static_cast<std::uint64_t>(1e6 * deviceS());
    firmware->receive(bytes.data(), bytes.size(), now_us);
    if (active(FaultKind::duplicate_frames)) firmware->receive(bytes.data(), bytes.size(), now_us);
  }
  void applyFaults() {
    if (first_enable_s < 0.0 && firmware->enabled()) {
      first_enable_s = deviceS();
      say(first_enable_s, "enabled by the host; fault times count from here");
    }
    if (first_enable_s < 0.0) return;
    const double t = deviceS() - first_enable_s;
    for (std::size_t i = 0; i < s.faults.size(); ++i) {
      const bool on = s.faults[i].activeAt(t);
      if (on != started[i]) say(deviceS(), std::string(on ? "fault injected: " : "fault over: ") + s.faults[i].text);
      started[i] = on;
    }
    if (active(FaultKind::die)) {
      say(deviceS(), "the emulator dies now (nothing released)");
      std::fflush(nullptr);
      std::_Exit(70);
    }
    firmware->freezeState(active(FaultKind::stale_state) != nullptr);
    const FaultEvent* stuck = active(FaultKind::tension_stuck);
    for (int i = 0; i < 3; ++i) actuators.stickLoadCell(i, stuck != nullptr && int(stuck->value) == i + 1);
    const FaultEvent* overshoot = active(FaultKind::tension_overshoot);
    actuators.setTensionGain(overshoot != nullptr ? overshoot->value : 1.0);
    actuators.stallMotor(active(FaultKind::motor_stall) != nullptr);
  }
  void logRow() {
    if (log == nullptr) return;
    const ActuatorTruth& t = actuators.truth();
    std::fprintf(log, "%.6f,%d,%u,%.6g,%.6f,%.6f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f\n", t.time_s,
                 firmware->enabled() ? 1 : 0, firmware->faults(), t.setpoint_speed_mm_per_s, t.motor_position_mm,
                 t.stage_position_mm, t.setpoint_tension_N[0], t.setpoint_tension_N[1], t.setpoint_tension_N[2],
                 t.tension_N[0], t.tension_N[1], t.tension_N[2], t.tip_mm[0], t.tip_mm[1], t.tip_mm[2]);
    std::fflush(log);
  }
  // One pass of the device's loop: faults, firmware (watchdog, state), delayed frames, physics; then waits for
  // bytes until the next thing is due.
  std::string cycle() {
    applyFaults();
    firmware->tick(static_cast<std::uint64_t>(1e6 * deviceS()));
    while (!delayed.empty() && delayed.front().due_s <= deviceS()) {
      if (link != nullptr && !active(FaultKind::link_drop)) writeNow(delayed.front().bytes);
      delayed.pop_front();
    }
    const double period = 1e-3 * s.device.state_period_ms;
    if (deviceS() >= next_physics_s) {
      actuators.step(period);
      logRow();
      next_physics_s += period;
      if (deviceS() > next_physics_s + 20 * period) {  // far behind (a slow plant): catch up, say so once
        if (!behind_reported) say(deviceS(), "the plant runs slower than real time; its steps fall behind");
        behind_reported = true;
      }
    }
    const double wait_s = std::clamp(next_physics_s - deviceS(), 0.0, 1e-3);
    if (link == nullptr) {
      sleepUntilSeconds(monotonicSeconds() + wait_s);
      return {};
    }
    std::uint8_t buffer[512];
    try {
      const std::size_t got = link->read(buffer, sizeof(buffer), wait_s);
      if (got > 0) incoming(buffer, got);
    } catch (const LinkError& e) {
      return e.what();
    }
    return ended;
  }

  EmulatorSettings s;
  EmulatorEvents events;
  EmulatedActuators actuators;
  std::unique_ptr<BenchFirmware> firmware;
  ByteLink* link = nullptr;
  std::mt19937_64 random;
  std::vector<bool> started;
  struct Delayed {
    double due_s;
    std::vector<std::uint8_t> bytes;
  };
  std::deque<Delayed> delayed;
  std::FILE* log = nullptr;
  std::string ended;
  double start_s = 0.0, next_physics_s = 0.0, first_enable_s = -1.0;
  bool behind_reported = false;
};

BenchEmulator::BenchEmulator(PlantDriver& plant, const EmulatorSettings& settings, EmulatorEvents events)
    : impl_(std::make_unique<Impl>(plant, settings, std::move(events))) {}

BenchEmulator::~BenchEmulator() = default;

std::string BenchEmulator::serve(ByteLink& link, const std::function<bool()>& stop) {
  impl_->link = &link;
  impl_->ended.clear();
  impl_->delayed.clear();
  std::string why;
  while (why.empty()) {
    if (stop && stop()) why = "stopped";
    else why = impl_->cycle();
  }
  impl_->link = nullptr;
  return why;
}

void BenchEmulator::idle(double duration_s) {
  const double end = monotonicSeconds() + duration_s;
  while (monotonicSeconds() < end) impl_->cycle();
}

}  // namespace stylet
