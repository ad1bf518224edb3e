#include "apps/io/run_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <string_view>
#include <vector>

#include "common/regular_input_file.hpp"

namespace stylet {
namespace {

constexpr const char* kLockFileName = ".stylet.lock";

constexpr std::array<std::string_view, 34> kResultFiles = {"log.csv",
                                                           "timing.csv",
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
                                                           "sweep_summary.csv",
                                                           "sweep.csv"};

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

std::vector<std::string> allResultFileNames() { return {kResultFiles.begin(), kResultFiles.end()}; }

// The names the folder's record holds; none when there is no record. Only result names count: a record
// edited to name a user's file cannot make a run remove it.
std::vector<std::string> readWrittenFilesRecord(const std::filesystem::path& dir) {
  std::ifstream in = openRegularInputFile(dir / kWrittenFilesRecordName);
  std::vector<std::string> names;
  for (std::string line; names.size() <= kResultFiles.size() && std::getline(in, line);)
    if (isResultFileName(line)) names.push_back(line);
  return names;
}

// Written whole under another name and renamed into place: a record is never half written.
void writeWrittenFilesRecord(const std::filesystem::path& dir, const std::vector<std::string>& names) {
  const std::filesystem::path record = dir / kWrittenFilesRecordName;
  const std::filesystem::path temporary = dir / (std::string(kWrittenFilesRecordName) + ".tmp");
  {
    std::ofstream out(temporary, std::ios::trunc);
    out << "# result files stylet runs wrote into this folder; a run removes only these\n";
    for (const std::string& name : names) out << name << "\n";
    out.close();
    if (!out) throw RunFolderError(temporary.string() + ": cannot be written");
  }
  std::error_code ec;
  std::filesystem::rename(temporary, record, ec);
  if (ec) throw RunFolderError(record.string() + ": cannot be written: " + ec.message());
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
  return std::find(kResultFiles.begin(), kResultFiles.end(), name) != kResultFiles.end();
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

RunFolder::RunFolder(const std::filesystem::path& dir, FolderClaim claim,
                     const std::vector<std::filesystem::path>& inputs)
    : dir_(dir), remove_lock_file_(claim != FolderClaim::shared) {
  std::error_code ec;
  if (std::filesystem::exists(dir, ec) && !std::filesystem::is_directory(dir, ec))
    throw RunFolderError(dir.string() + ": exists and is not a folder");
  std::filesystem::create_directories(dir, ec);
  if (ec) throw RunFolderError(dir.string() + ": cannot create the folder: " + ec.message());
  const std::filesystem::path lock = dir / kLockFileName;
  lock_fd_ = open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0)
    throw RunFolderError(dir.string() + ": cannot write into the folder: " + std::strerror(errno));
  if (flock(lock_fd_, (claim == FolderClaim::shared ? LOCK_SH : LOCK_EX) | LOCK_NB) != 0) {
    const int error = errno;
    close(lock_fd_);
    lock_fd_ = -1;
    const std::string holder = claim != FolderClaim::shared
                                   ? ": another stylet run is writing into this folder"
                                   : ": a stylet process that holds it alone is writing into this folder";
    throw RunFolderError(
        dir.string() +
        (error == EWOULDBLOCK ? holder : ": cannot lock the folder: " + std::string(std::strerror(error))));
  }
  if (claim != FolderClaim::exclusive) return;
  // Every check first: a refused folder is left as it was.
  const std::vector<std::string> recorded = readWrittenFilesRecord(dir);
  std::vector<std::filesystem::path> earlier;
  for (auto it = std::filesystem::directory_iterator(dir, ec);
       !ec && it != std::filesystem::directory_iterator(); it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (!isResultFileName(name)) continue;
    for (const auto& input : inputs) {
      std::error_code same_ec;
      if (std::filesystem::equivalent(it->path(), input, same_ec))
        refuse(it->path().string() + " is an input of this command (" + input.string() +
               "), and the run would replace it: copy it elsewhere or choose another output folder");
    }
    if (std::find(recorded.begin(), recorded.end(), name) == recorded.end())
      refuse(it->path().string() + " was not written by a stylet run into this folder (" +
             kWrittenFilesRecordName + " does not name it), and the run would replace it: move it away or " +
             "choose another output folder");
    earlier.push_back(it->path());
  }
  if (ec) refuse(dir.string() + ": cannot list the folder: " + ec.message());
  // Before anything is written, and for every result name: the folder is a run's from here on. Each file of a
  // result's name that comes into it later came from this run or from the commands that add to a run's
  // folder (`stylet video`, the emulator's log that scripts/run_on_emulator.sh copies in), so a later claim
  // may replace it; a run killed outright leaves the record too.
  writeWrittenFilesRecord(dir, allResultFileNames());
  for (const auto& file : earlier) {
    std::filesystem::remove(file, ec);
    if (ec) refuse(file.string() + ": cannot remove the earlier run's file: " + ec.message());
    removed_.push_back(file.filename().string());
  }
}

void RunFolder::refuse(const std::string& why) {
  std::error_code ec;
  std::filesystem::remove(dir_ / kLockFileName, ec);  // held alone: no one else is using it
  close(lock_fd_);
  lock_fd_ = -1;
  throw RunFolderError(why);
}

RunFolder::RunFolder(RunFolder&& other) noexcept
    : dir_(std::move(other.dir_)),
      lock_fd_(other.lock_fd_),
      remove_lock_file_(other.remove_lock_file_),
      removed_(std::move(other.removed_)) {
  other.lock_fd_ = -1;
}

RunFolder::~RunFolder() {
  if (lock_fd_ < 0) return;
  std::error_code ec;
  if (remove_lock_file_) std::filesystem::remove(dir_ / kLockFileName, ec);
  close(lock_fd_);
}

}  // namespace stylet
