#pragma once
/// @file
/// A program started without a shell: an argument vector, a working folder set for the child alone, standard
/// input from /dev/null, standard output and error into a log file, its own process group (a Ctrl-C at the
/// terminal reaches the host, which decides what its children do) and default SIGINT/SIGTERM handling.

#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace stylet {

class ChildProcessError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ChildProcess final {
 public:
  /// Starts `program` (a path) with `argv` (argv[0] is the name it sees). Throws ChildProcessError.
  ChildProcess(const std::filesystem::path& program, const std::vector<std::string>& argv,
               const std::filesystem::path& working_dir, const std::filesystem::path& log_file);
  ~ChildProcess();  ///< a child still running is killed (SIGKILL to its group) and reaped
  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ChildProcess& operator=(ChildProcess&&) = delete;

  pid_t pid() const { return pid_; }
  /// The wait status once the child has ended, without blocking.
  std::optional<int> poll();
  /// Blocks until the child ends and gives its wait status, or nothing when a signal interrupted the wait.
  std::optional<int> wait();
  /// Sends `signal` to the child's process group (its own children too).
  void signal(int signal) const;

 private:
  pid_t pid_ = -1;
  bool ended_ = false;
};

/// The running executable's path (/proc/self/exe), or empty when it cannot be read.
std::filesystem::path thisExecutable();

/// "exited with status N" or "was killed by signal N (SIGSEGV)".
std::string waitStatusText(int status);

}  // namespace stylet
