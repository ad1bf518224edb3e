#pragma once
/// @file
/// A configuration or a file it names that cannot be used; the message names the key path or the file.

#include <stdexcept>

namespace stylet {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace stylet
