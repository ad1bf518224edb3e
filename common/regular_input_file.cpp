#include "common/regular_input_file.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>

namespace stylet {

std::string regularInputFileProblem(const std::filesystem::path& file) {
  struct stat info {};
  if (stat(file.c_str(), &info) != 0)
    return errno == ENOENT ? "no such file" : std::string("cannot be read: ") + std::strerror(errno);
  if (S_ISDIR(info.st_mode)) return "is a folder, not a file";
  if (!S_ISREG(info.st_mode)) return "is not a regular file (a FIFO, a device or a socket)";
  return {};
}

std::ifstream openRegularInputFile(const std::filesystem::path& file, std::ios::openmode mode) {
  std::ifstream in;
  if (regularInputFileProblem(file).empty())
    in.open(file, mode);
  else
    in.setstate(std::ios::failbit);  // a stream never opened is otherwise good: `!in` must hold
  return in;
}

}  // namespace stylet
