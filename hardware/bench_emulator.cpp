#include "hardware/bench_emulator.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <mutex>
#include <random>
#include <stdexcept>
#include <thread>

#include "realtime/monotonic_clock.hpp"

namespace stylet {

namespace {

// The firmware's view of actuators that the physics thread steps: every call under their lock.
class LockedActuators final : public BenchActuators {
 public:
  LockedActuators(EmulatedActuators& actuators, std::mutex& mutex) : actuators_(actuators), mutex_(mutex) {}
  void apply(const ActuatorSetpoint& setpoint, std::uint64_t now_us) override {
    const std::lock_guard<std::mutex> lock(mutex_);
    actuators_.apply(setpoint, now_us);
  }
  void safeStop(std::uint64_t now_us) override {
    const std::lock_guard<std::mutex> lock(mutex_);
    actuators_.safeStop(now_us);
  }
  ActuatorReadings read() override {
    const std::lock_guard<std::mutex> lock(mutex_);
    return actuators_.read();
  }

 private:
  EmulatedActuators& actuators_;
  std::mutex& mutex_;
};

}  // namespace

struct BenchEmulator::Impl {
  Impl(PlantDriver& plant_driver, const EmulatorSettings& settings, EmulatorEvents sink)
      : s(settings),
        events(std::move(sink)),
        plant(plant_driver),
        actuators(plant_driver, settings.dynamics),
        locked(actuators, mutex),
        random(settings.seed),
        started(settings.faults.size(), false) {
    firmware = std::make_unique<BenchFirmware>(
        s.device, locked, [this](const std::uint8_t* bytes, std::size_t size) { outgoing(bytes, size); },
        [this](std::uint64_t time_us, const std::string& what) {
          say(1e-6 * double(time_us), "firmware: " + what);
        });
    if (!s.log_file.empty()) {
      log = std::fopen(s.log_file.c_str(), "w");
      if (log == nullptr) throw std::runtime_error(s.log_file + ": cannot create the emulator log");
      std::fprintf(log,
                   "time_s,enabled,faults,setpoint_speed_mm_per_s,motor_mm,stage_mm,setpoint_tension_1_N,"
                   "setpoint_tension_2_N,setpoint_tension_3_N,tension_1_N,tension_2_N,tension_3_N,tip_x_mm,"
                   "tip_y_mm,tip_z_mm\n");
    }
    start_s = monotonicSeconds();
    physics = std::thread([this] { runPhysics(); });
  }
  ~Impl() {
    stop_physics = true;
    physics.join();
    if (log != nullptr) std::fclose(log);
  }

  // The plant's thread: a step every state period at absolute deadlines; the plant is advanced outside the
  // lock, so the firmware is never kept waiting by it.
  void runPhysics() {
    // Below the firmware's loop: as on a microcontroller, where the link's interrupts preempt the control
    // task, the plant's computation never holds back a STATE or an ACK (raising niceness needs no privilege).
    sched_param normal{};
    pthread_setschedparam(pthread_self(), SCHED_OTHER, &normal);  // never real-time, even if the loop is
    setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), 10);
    const double period = 1e-3 * s.device.state_period_ms;
    double physics_s = start_s;  // how far the plant has come, on the host's clock
    try {
      while (!stop_physics) {
        sleepUntilSeconds(physics_s + period);
        // A plant slower than real time catches up in longer steps (up to ten periods), so the actuators'
        // state stays close to the device's clock.
        const double dt = std::clamp(monotonicSeconds() - physics_s, period, 10.0 * period);
        physics_s += dt;
        if (monotonicSeconds() > physics_s + 10.0 * period && !behind_reported) {
          behind_reported = true;
          say(deviceS(), "the plant runs slower than real time; its steps fall behind");
        }
        Command command;
        {
          const std::lock_guard<std::mutex> lock(mutex);
          command = actuators.beginStep(dt);
        }
        plant.writeCommand(command);
        plant.advance(dt);
        const Measurement after = plant.readMeasurement();
        ActuatorTruth truth;
        {
          const std::lock_guard<std::mutex> lock(mutex);
          actuators.finishStep(after);
          truth = actuators.truth();
        }
        logRow(truth);  // outside the lock: a slow disk must not hold back the firmware
      }
    } catch (const std::exception& e) {
      const std::lock_guard<std::mutex> lock(mutex);
      physics_error = std::string("the plant failed: ") + e.what();
    }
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
      if (on != started[i])
        say(deviceS(), std::string(on ? "fault injected: " : "fault over: ") + s.faults[i].text);
      started[i] = on;
    }
    if (active(FaultKind::die)) {
      say(deviceS(), "the emulator dies now (nothing released)");
      std::fflush(nullptr);
      std::_Exit(70);
    }
    firmware->freezeState(active(FaultKind::stale_state) != nullptr);
    const FaultEvent* back = active(FaultKind::clock_back);
    const FaultEvent* jump = active(FaultKind::clock_jump);
    firmware->distortClock(
        active(FaultKind::clock_stop) != nullptr,
        static_cast<std::int64_t>(1e6 * ((jump ? jump->value : 0.0) - (back ? back->value : 0.0))));
    const std::lock_guard<std::mutex> lock(mutex);
    const FaultEvent* stuck = active(FaultKind::tension_stuck);
    for (int i = 0; i < 3; ++i) actuators.stickLoadCell(i, stuck != nullptr && int(stuck->value) == i + 1);
    const FaultEvent* overshoot = active(FaultKind::tension_overshoot);
    actuators.setTensionGain(overshoot != nullptr ? overshoot->value : 1.0);
    actuators.stallMotor(active(FaultKind::motor_stall) != nullptr);
    actuators.loseTracker(active(FaultKind::tracker_lost) != nullptr);
  }
  void logRow(const ActuatorTruth& t) {
    if (log == nullptr) return;
    std::fprintf(log, "%.6f,%d,%u,%.6g,%.6f,%.6f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f\n", t.time_s,
                 enabled_now.load() ? 1 : 0, faults_now.load(), t.setpoint_speed_mm_per_s,
                 t.motor_position_mm, t.stage_position_mm, t.setpoint_tension_N[0], t.setpoint_tension_N[1],
                 t.setpoint_tension_N[2], t.tension_N[0], t.tension_N[1], t.tension_N[2], t.tip_mm[0],
                 t.tip_mm[1], t.tip_mm[2]);
    std::fflush(log);
  }
  // One pass of the device's loop: faults, firmware (watchdog, state), delayed frames; then waits for bytes
  // until the next thing is due (the next STATE, or a millisecond for the watchdog).
  std::string cycle() {
    {
      const std::lock_guard<std::mutex> lock(mutex);
      if (!physics_error.empty()) throw PlantError(physics_error);
    }
    applyFaults();
    // What arrived while this loop was held up (it shares the machine; a microcontroller takes bytes in an
    // interrupt) is received before the watchdog looks, so a late loop does not take its host for silent.
    if (link != nullptr) {
      if (std::string why = receive(0.0); !why.empty()) return why;
    }
    firmware->tick(static_cast<std::uint64_t>(1e6 * deviceS()));
    enabled_now = firmware->enabled();
    faults_now = firmware->faults();
    while (!delayed.empty() && delayed.front().due_s <= deviceS()) {
      if (link != nullptr && !active(FaultKind::link_drop)) writeNow(delayed.front().bytes);
      delayed.pop_front();
    }
    double wait_s = std::clamp(1e-6 * double(firmware->nextStateDueUs()) - deviceS(), 0.0, 1e-3);
    if (!delayed.empty()) wait_s = std::min(wait_s, std::max(0.0, delayed.front().due_s - deviceS()));
    if (link == nullptr) {
      sleepUntilSeconds(monotonicSeconds() + wait_s);
      return {};
    }
    if (std::string why = receive(wait_s); !why.empty()) return why;
    return ended;
  }
  // Reads what arrives within wait_s, and all that is waiting, into the firmware; the link's error if it
  // failed.
  std::string receive(double wait_s) {
    std::uint8_t buffer[512];
    try {
      for (std::size_t got = sizeof(buffer); got == sizeof(buffer); wait_s = 0.0) {
        got = link->read(buffer, sizeof(buffer), wait_s);
        if (got > 0) incoming(buffer, got);
      }
    } catch (const LinkError& e) {
      return e.what();
    }
    return {};
  }

  EmulatorSettings s;
  EmulatorEvents events;
  PlantDriver& plant;
  EmulatedActuators actuators;
  std::mutex mutex;  // guards actuators, physics_error and the log between the two threads
  LockedActuators locked;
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
  double start_s = 0.0, first_enable_s = -1.0;
  std::atomic<bool> behind_reported{false}, stop_physics{false}, enabled_now{false};
  std::atomic<std::uint32_t> faults_now{0};
  std::string physics_error;
  std::thread physics;  // last: started once everything above exists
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
    if (stop && stop())
      why = "stopped";
    else
      why = impl_->cycle();
  }
  impl_->link = nullptr;
  const BenchFirmware& f = *impl_->firmware;
  char text[260], faults[120];
  sbp_describe_faults(f.faults(), faults, sizeof(faults));
  std::snprintf(text, sizeof(text), "commands applied %u, refused %u; faults latched: %s",
                f.commandsApplied(), f.commandsRefused(), faults);
  impl_->say(impl_->deviceS(), text);
  return why;
}

std::uint32_t BenchEmulator::hellosReceived() const { return impl_->firmware->hellosReceived(); }

void BenchEmulator::idle(double duration_s) {
  const double end = monotonicSeconds() + duration_s;
  while (monotonicSeconds() < end) impl_->cycle();
}

}  // namespace stylet
