#include "common/checked_output.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace stylet {

CheckedFile::CheckedFile(std::filesystem::path path) : path_(std::move(path)) {
  // O_NONBLOCK: a FIFO in the file's place that no one reads would block the open for ever (ENXIO instead);
  // one with a reader (`--out /dev/stdout | ...`) is written as usual, blocking again.
  fd_ = open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NONBLOCK, 0644);
  if (fd_ < 0 && errno == ENXIO) fail("is a FIFO that no one reads", 0);
  if (fd_ < 0) fail("cannot create", errno);
  const int flags = fcntl(fd_, F_GETFL);
  if (flags < 0 || fcntl(fd_, F_SETFL, flags & ~O_NONBLOCK) != 0) {
    const int error = errno;
    ::close(fd_);
    fd_ = -1;
    fail("cannot create", error);
  }
}

CheckedFile::~CheckedFile() {
  if (fd_ >= 0) ::close(fd_);  // an unchecked close only on the error paths that already threw
}

void CheckedFile::fail(const char* what, int error) {
  failure_ = path_.string() + ": " + what + (error ? std::string(": ") + std::strerror(error) : "");
  throw OutputError(failure_);
}

void CheckedFile::flush() {
  if (!failure_.empty()) throw OutputError(failure_);  // a file that lost data stays failed
  const std::string text = buffer_.str();
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd_, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("write failed", n < 0 ? errno : ENOSPC);
    done += static_cast<std::size_t>(n);
  }
  buffer_.str({});
}

void CheckedFile::close() {
  if (fd_ < 0) return;
  flush();
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail("close failed", errno);
}

void writeFileAtomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path temporary = path.string() + ".tmp";
  {
    CheckedFile file(temporary);
    file << text;
    file.close();
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) throw OutputError(path.string() + ": cannot replace: " + ec.message());
}

}  // namespace stylet
