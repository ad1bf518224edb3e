#pragma once
/// @file
/// A folder a run writes its results into, claimed for that run: created if missing, locked (a second stylet
/// process writing into it is refused), and emptied of the result files an earlier run of this project left
/// (only those: nothing else in the folder is touched).

#include <filesystem>
#include <stdexcept>
#include <string>

namespace stylet {

/// The folder cannot be used: bad input, nothing was run (exit 2).
class RunFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// How a folder is held: by one process alone (a run: the earlier run's result files are removed), or by
/// several that share it (the shards of a study, each on runs of its own; nothing is removed). Either refuses
/// the other.
enum class FolderClaim { exclusive, shared };

class RunFolder final {
 public:
  /// Throws RunFolderError.
  explicit RunFolder(const std::filesystem::path& dir, FolderClaim claim = FolderClaim::exclusive);
  ~RunFolder();
  RunFolder(RunFolder&& other) noexcept;
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;
  RunFolder& operator=(RunFolder&&) = delete;

  const std::filesystem::path& path() const { return dir_; }

 private:
  std::filesystem::path dir_;
  int lock_fd_ = -1;
  bool remove_lock_file_ = true;  ///< exclusive: no one else holds it; shared: others may still
};

/// Whether a stylet process holds `dir` as its run folder right now.
bool runFolderIsLocked(const std::filesystem::path& dir);

/// The names of every file a stylet command writes into a run folder (logs, tables, plots, scripts).
bool isResultFileName(const std::string& name);

/// Why `name` cannot name a run folder (it is used as a file name below --out), or empty: not empty, no '/',
/// not "." or "..", printable UTF-8, at most 100 bytes.
std::string runNameProblem(const std::string& name);

}  // namespace stylet
