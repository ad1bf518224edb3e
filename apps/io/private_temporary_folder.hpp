#pragma once
/// @file
/// A folder of the process's own below $TMPDIR (mkdtemp: a new name, mode 0700), removed with what it holds
/// when the object goes. A fixed name in a shared temporary folder could be a link someone planted to a
/// file of the user's, which writing the log would then overwrite.

#include <filesystem>
#include <string>

namespace stylet {

class PrivateTemporaryFolder final {
 public:
  /// Creates $TMPDIR/PREFIX-XXXXXX. Throws std::runtime_error naming the folder it could not make.
  explicit PrivateTemporaryFolder(const std::string& prefix);
  ~PrivateTemporaryFolder();
  PrivateTemporaryFolder(const PrivateTemporaryFolder&) = delete;
  PrivateTemporaryFolder& operator=(const PrivateTemporaryFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace stylet
