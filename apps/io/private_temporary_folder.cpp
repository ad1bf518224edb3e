#include "apps/io/private_temporary_folder.hpp"

#include <stdlib.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace stylet {

PrivateTemporaryFolder::PrivateTemporaryFolder(const std::string& prefix) {
  std::error_code ec;
  const std::filesystem::path base = std::filesystem::temp_directory_path(ec);
  if (ec) throw std::runtime_error("no temporary folder ($TMPDIR or /tmp): " + ec.message());
  const std::string pattern = (base / (prefix + "-XXXXXX")).string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  if (mkdtemp(name.data()) == nullptr)
    throw std::runtime_error(pattern + ": cannot create a temporary folder: " + std::strerror(errno));
  path_ = name.data();
}

PrivateTemporaryFolder::~PrivateTemporaryFolder() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

}  // namespace stylet
