#pragma once
/// @file
/// Runs a helper program (gnuplot, and any later one) without a shell: an argument vector, a working folder
/// set for the child alone, its output in a log file. Names, paths and scripts are never parsed by a shell.

#include <filesystem>
#include <string>
#include <vector>

namespace stylet {

struct HelperResult {
  bool ok = false;
  bool interrupted = false;  ///< a stop was requested while it ran; the helper was terminated
  std::string problem;       ///< why it failed, for the user; empty when ok
};

/// The program's path on $PATH, or empty.
std::filesystem::path findOnPath(const std::string& program);

/// Runs argv[0] (looked up on $PATH) with argv in working_dir, stdout and stderr into log_file; waits for it.
/// An interruption request (Ctrl-C) terminates it.
HelperResult runHelperProgram(const std::vector<std::string>& argv, const std::filesystem::path& working_dir,
                              const std::filesystem::path& log_file);

}  // namespace stylet
