#include "apps/io/helper_program.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "apps/io/interruption.hpp"

extern char** environ;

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
  // The child changes folder before it opens its log: both must not depend on the host's working folder.
  std::error_code ec;
  const std::filesystem::path dir = std::filesystem::absolute(working_dir, ec);
  const std::filesystem::path log = std::filesystem::absolute(log_file, ec);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  // The child starts with default signal handling, in its own process group: a Ctrl-C reaches the host, which
  // decides to terminate the helper.
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  posix_spawnattr_setpgroup(&attributes, 0);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETPGROUP);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, program.c_str(), &actions, &attributes, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  if (spawned != 0) {
    result.problem = "cannot start " + program.string() + ": " + std::strerror(spawned);
    return result;
  }
  int status = 0;
  bool terminated = false;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      result.problem = std::string("waiting for ") + argv[0] + ": " + std::strerror(errno);
      return result;
    }
    if (interruptionRequested() && !terminated) {
      kill(pid, SIGTERM);
      terminated = true;
    }
  }
  if (terminated || interruptionRequested()) {
    result.interrupted = true;
    result.problem = argv[0] + " stopped: " + interruptionText();
    return result;
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    result.ok = true;
    return result;
  }
  result.problem = argv[0] +
                   (WIFEXITED(status) ? " exited with status " + std::to_string(WEXITSTATUS(status))
                                      : " was killed by signal " + std::to_string(WTERMSIG(status))) +
                   ", see " + log.string();
  return result;
}

}  // namespace stylet
