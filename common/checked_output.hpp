#pragma once
/// @file
/// Output files whose every write is checked: a failed write, flush or close throws OutputError naming the
/// path and the reason (a full disk, a file size limit), so a run never reports success over a broken file.

#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>

namespace stylet {

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A text file written as the run goes (logs, CSV tables).
class CheckedFile final {
 public:
  /// Creates (truncates) the file. Throws OutputError.
  explicit CheckedFile(std::filesystem::path path);
  ~CheckedFile();
  CheckedFile(const CheckedFile&) = delete;
  CheckedFile& operator=(const CheckedFile&) = delete;

  /// What is written here reaches the file at flush() or close().
  std::ostream& stream() { return buffer_; }
  template <typename T>
  CheckedFile& operator<<(const T& value) {
    buffer_ << value;
    return *this;
  }
  /// Writes what was put in so far; throws OutputError (and stays failed) when the file cannot take it.
  void flush();
  /// Flushes and closes; throws OutputError. Idempotent.
  void close();
  const std::filesystem::path& path() const { return path_; }

 private:
  [[noreturn]] void fail(const char* what, int error);
  std::filesystem::path path_;
  int fd_ = -1;
  std::ostringstream buffer_;
  std::string failure_;
};

/// Writes text to path through a temporary file in the same folder and a rename, so readers see the old or
/// the new content, never a partial one. Throws OutputError.
void writeFileAtomically(const std::filesystem::path& path, const std::string& text);

}  // namespace stylet
