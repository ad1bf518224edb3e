#include "apps/io/run_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <string_view>
#include <vector>

namespace stylet {
namespace {

constexpr const char* kLockFileName = ".stylet.lock";

constexpr std::array<std::string_view, 32> kResultFiles = {"log.csv",
                                                           "events.log",
                                                           "emulator.csv",
                                                           "emulator.log",
                                                           "summary.json",
                                                           "summary.json.tmp",
                                                           "scenario.resolved.yaml",
                                                           "centerline.csv",
                                                           "twist.csv",
                                                           "shapes.csv",
                                                           "video.mp4",
                                                           "video.mp4.partial.mp4",
                                                           "plots.gp",
                                                           "plots.gp.log",
                                                           "path_3d.png",
                                                           "error.png",
                                                           "virtual_inputs.png",
                                                           "tensions.png",
                                                           "insertion_force.png",
                                                           "shape.png",
                                                           "twist.png",
                                                           "compare.csv",
                                                           "compare.gp",
                                                           "compare.gp.log",
                                                           "overlay.png",
                                                           "calibration.yaml",
                                                           "curvature_fits.csv",
                                                           "paths.csv",
                                                           "calibration.gp",
                                                           "calibration.gp.log",
                                                           "calibration.png",
                                                           "sweep_summary.csv"};

// Length of the UTF-8 sequence starting at s[i], or 0 if it is not valid.
std::size_t utf8Length(const std::string& s, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = byte(i);
  std::size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(i + k) >> 6) != 0x2) return 0;
  }
  if (n == 2 && c < 0xC2) return 0;  // overlong
  return n;
}

}  // namespace

bool runFolderIsLocked(const std::filesystem::path& dir) {
  const std::filesystem::path lock = dir / kLockFileName;
  const int fd = open(lock.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;  // no run holds it (a run removes its lock file when it lets go)
  const bool locked = flock(fd, LOCK_EX | LOCK_NB) != 0;
  close(fd);
  return locked;
}

bool isResultFileName(const std::string& name) {
  for (std::string_view known : kResultFiles) {
    if (name == known) return true;
  }
  return name == "sweep.csv";
}

std::string runNameProblem(const std::string& name) {
  if (name.empty()) return "is empty";
  if (name == "." || name == "..") return "is '" + name + "'";
  if (name.size() > 100) return "is longer than 100 bytes";
  for (std::size_t i = 0; i < name.size();) {
    const std::size_t n = utf8Length(name, i);
    if (n == 0) return "is not valid UTF-8";
    const unsigned char c = static_cast<unsigned char>(name[i]);
    if (n == 1 && (c < 0x20 || c == 0x7F)) return "holds a control character";
    if (n == 1 && c == '/') return "holds a '/'";
    i += n;
  }
  return {};
}

RunFolder::RunFolder(const std::filesystem::path& dir, FolderClaim claim)
    : dir_(dir), remove_lock_file_(claim == FolderClaim::exclusive) {
  std::error_code ec;
  if (std::filesystem::exists(dir, ec) && !std::filesystem::is_directory(dir, ec))
    throw RunFolderError(dir.string() + ": exists and is not a folder");
  std::filesystem::create_directories(dir, ec);
  if (ec) throw RunFolderError(dir.string() + ": cannot create the folder: " + ec.message());
  const std::filesystem::path lock = dir / kLockFileName;
  lock_fd_ = open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0)
    throw RunFolderError(dir.string() + ": cannot write into the folder: " + std::strerror(errno));
  if (flock(lock_fd_, (claim == FolderClaim::exclusive ? LOCK_EX : LOCK_SH) | LOCK_NB) != 0) {
    const int error = errno;
    close(lock_fd_);
    lock_fd_ = -1;
    const std::string holder = claim == FolderClaim::exclusive
                                   ? ": another stylet run is writing into this folder"
                                   : ": a stylet process that holds it alone is writing into this folder";
    throw RunFolderError(
        dir.string() +
        (error == EWOULDBLOCK ? holder : ": cannot lock the folder: " + std::string(std::strerror(error))));
  }
  if (claim == FolderClaim::shared) return;
  std::vector<std::filesystem::path> earlier;
  for (auto it = std::filesystem::directory_iterator(dir, ec);
       !ec && it != std::filesystem::directory_iterator(); it.increment(ec)) {
    if (isResultFileName(it->path().filename().string())) earlier.push_back(it->path());
  }
  if (ec) throw RunFolderError(dir.string() + ": cannot list the folder: " + ec.message());
  for (const auto& file : earlier) {
    std::filesystem::remove(file, ec);
    if (ec) throw RunFolderError(file.string() + ": cannot remove the earlier run's file: " + ec.message());
  }
}

RunFolder::RunFolder(RunFolder&& other) noexcept
    : dir_(std::move(other.dir_)), lock_fd_(other.lock_fd_), remove_lock_file_(other.remove_lock_file_) {
  other.lock_fd_ = -1;
}

RunFolder::~RunFolder() {
  if (lock_fd_ < 0) return;
  std::error_code ec;
  if (remove_lock_file_) std::filesystem::remove(dir_ / kLockFileName, ec);
  close(lock_fd_);
}

}  // namespace stylet
