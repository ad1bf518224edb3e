#include "apps/io/child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

extern char** environ;

namespace stylet {

ChildProcess::ChildProcess(const std::filesystem::path& program, const std::vector<std::string>& argv,
                           const std::filesystem::path& working_dir, const std::filesystem::path& log_file) {
  // The child changes folder before it opens its log: both must not depend on the host's working folder.
  std::error_code ec;
  const std::filesystem::path dir = std::filesystem::absolute(working_dir, ec);
  const std::filesystem::path log = std::filesystem::absolute(log_file, ec);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t parent = getpid();
  // fork and exec rather than posix_spawn: the child asks the kernel for SIGTERM when its parent dies, so a
  // host killed outright (SIGKILL) leaves no run going on without it (the run stops safely on SIGTERM).
  // Between fork and exec only async-signal-safe calls.
  pid_ = fork();
  if (pid_ < 0) {
    const int error = errno;
    pid_ = -1;
    throw ChildProcessError("cannot start " + program.string() + ": " + std::strerror(error));
  }
  if (pid_ == 0) {
    setpgid(0, 0);
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(127);  // the parent died before the request took hold
    ::signal(SIGINT, SIG_DFL);
    ::signal(SIGTERM, SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    if (chdir(dir.c_str()) != 0) _exit(127);
    const int in = open("/dev/null", O_RDONLY);
    const int out = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in < 0 || out < 0) _exit(127);
    dup2(in, STDIN_FILENO);
    dup2(out, STDOUT_FILENO);
    dup2(out, STDERR_FILENO);
    if (in > STDERR_FILENO) close(in);
    if (out > STDERR_FILENO) close(out);
    execve(program.c_str(), args.data(), environ);
    _exit(127);
  }
  setpgid(pid_, pid_);  // also from the parent, so a signal to the group cannot race the child's own call
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept : pid_(other.pid_), ended_(other.ended_) {
  other.pid_ = -1;
}

ChildProcess::~ChildProcess() {
  if (pid_ <= 0 || ended_) return;
  ::kill(-pid_, SIGKILL);
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
}

std::optional<int> ChildProcess::poll() {
  if (pid_ <= 0 || ended_) return std::nullopt;
  int status = 0;
  if (waitpid(pid_, &status, WNOHANG) != pid_) return std::nullopt;
  ended_ = true;
  return status;
}

std::optional<int> ChildProcess::wait() {
  if (pid_ <= 0 || ended_) return std::nullopt;
  int status = 0;
  if (waitpid(pid_, &status, 0) != pid_) return std::nullopt;  // EINTR: the caller looks at why
  ended_ = true;
  return status;
}

void ChildProcess::signal(int signal) const {
  if (pid_ > 0 && !ended_) ::kill(-pid_, signal);
}

std::filesystem::path thisExecutable() {
  std::error_code ec;
  return std::filesystem::read_symlink("/proc/self/exe", ec);
}

std::string waitStatusText(int status) {
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) {
    const char* name = sigabbrev_np(WTERMSIG(status));
    return "was killed by signal " + std::to_string(WTERMSIG(status)) +
           (name ? std::string(" (SIG") + name + ")" : "");
  }
  return "ended with wait status " + std::to_string(status);
}

}  // namespace stylet
