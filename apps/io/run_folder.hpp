#pragma once
/// @file
/// A folder a run writes its results into, claimed for that run: created if missing, locked (a second stylet
/// process writing into it is refused), and emptied of the result files an earlier run of this project wrote
/// there. What a run may write is recorded in the folder (.stylet-written) when it is claimed, and only files
/// that record names are ever removed: a file of a result's name that no run wrote (a user's log.csv), or one
/// that is an input of this command, refuses the folder before anything in it is touched.

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace stylet {

/// The folder cannot be used: bad input, nothing was run (exit 2).
class RunFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// How a folder is held: by one process alone (a run: the earlier run's result files are removed), by one
/// alone that removes nothing (a study's host: its runs have folders of their own), or by several that share
/// it (the shards of a study, each on runs of its own; nothing is removed). Each refuses the others.
enum class FolderClaim { exclusive, exclusive_keeping_files, shared };

class RunFolder final {
 public:
  /// Throws RunFolderError. `inputs`: the files the command reads (its scenario, its data), never removed.
  explicit RunFolder(const std::filesystem::path& dir, FolderClaim claim = FolderClaim::exclusive,
                     const std::vector<std::filesystem::path>& inputs = {});
  ~RunFolder();
  RunFolder(RunFolder&& other) noexcept;
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;
  RunFolder& operator=(RunFolder&&) = delete;

  const std::filesystem::path& path() const { return dir_; }
  /// Whether the claim removed the earlier run's file of this name (an earlier sweep's sweep.csv, say).
  bool removedEarlier(const std::string& name) const {
    return std::find(removed_.begin(), removed_.end(), name) != removed_.end();
  }

 private:
  /// Lets go of the folder and throws RunFolderError(why).
  [[noreturn]] void refuse(const std::string& why);

  std::filesystem::path dir_;
  int lock_fd_ = -1;
  bool remove_lock_file_ = true;      ///< exclusive: no one else holds it; shared: others may still
  std::vector<std::string> removed_;  ///< names of the earlier run's files the claim removed
};

/// Whether a stylet process holds `dir` as its run folder right now.
bool runFolderIsLocked(const std::filesystem::path& dir);

/// The names of every file a stylet command writes into a run folder (logs, tables, plots, scripts).
bool isResultFileName(const std::string& name);

/// The file in a run folder that names the result files stylet runs wrote there.
constexpr const char* kWrittenFilesRecordName = ".stylet-written";

/// Why `name` cannot name a run folder (it is used as a file name below --out), or empty: not empty, no '/',
/// not "." or "..", printable UTF-8, at most 100 bytes.
std::string runNameProblem(const std::string& name);

}  // namespace stylet
