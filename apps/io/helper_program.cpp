#include "apps/io/helper_program.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <sstream>

#include "apps/io/child_process.hpp"
#include "apps/io/interruption.hpp"

namespace stylet {

std::filesystem::path findOnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const std::filesystem::path candidate = std::filesystem::path(dir) / program;
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return {};
}

HelperResult runHelperProgram(const std::vector<std::string>& argv, const std::filesystem::path& working_dir,
                              const std::filesystem::path& log_file) {
  HelperResult result;
  const std::filesystem::path program = findOnPath(argv.at(0));
  if (program.empty()) {
    result.problem = argv[0] + " not found on PATH";
    return result;
  }
  std::optional<ChildProcess> child;
  try {
    child.emplace(program, argv, working_dir, log_file);
  } catch (const ChildProcessError& e) {
    result.problem = e.what();
    return result;
  }
  std::optional<int> ended;
  bool terminated = false;
  while (!(ended = child->wait())) {
    if (errno != EINTR) {
      result.problem = std::string("waiting for ") + argv[0] + ": " + std::strerror(errno);
      return result;
    }
    if (interruptionRequested() && !terminated) {
      child->signal(SIGTERM);
      terminated = true;
    }
  }
  const int status = *ended;
  std::error_code ec;
  const std::filesystem::path log = std::filesystem::absolute(log_file, ec);
  if (terminated || interruptionRequested()) {
    result.interrupted = true;
    result.problem = argv[0] + " stopped: " + interruptionText();
    return result;
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    result.ok = true;
    return result;
  }
  result.problem = argv[0] + " " + waitStatusText(status) + ", see " + log.string();
  return result;
}

}  // namespace stylet
