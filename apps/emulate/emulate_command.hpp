#pragma once
/// @file
/// `stylet emulate SCENARIO (--pty | --tcp PORT)`: the bench's microcontroller, emulated, for the bench
/// driver to connect to. SCENARIO is a bench scenario; its emulator section names the plant scenario behind
/// the emulated actuators and tracker, the device's limits and the faults to inject (more with --fault).
/// Prints the device ("device: /dev/pts/N") or the port ("tcp: 127.0.0.1:PORT") on stdout's first line,
/// the emulator's events on stderr, and serves until interrupted, --duration has passed or --sessions
/// host sessions have ended.

#include <string>
#include <vector>

namespace stylet {

struct EmulateOptions {
  std::string scenario_file;
  std::vector<std::string> overrides;
  bool pty = false;
  int tcp_port = -1;                ///< >= 0: listen on 127.0.0.1 (0 picks a free port)
  std::vector<std::string> faults;  ///< added to emulator.faults
  std::string log_file;             ///< emulator.csv as it goes; empty: none
  double duration_s = 0.0;          ///< 0: until interrupted
  int sessions = 0;                 ///< exit after this many host sessions ended (TCP); 0: no limit
};

/// 0 when it ended as asked, 2 for bad input, 1 when the plant failed, 130/143 when interrupted.
int runEmulateCommand(const EmulateOptions& options);

}  // namespace stylet
