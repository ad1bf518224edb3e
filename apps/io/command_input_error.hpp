#pragma once
/// @file
/// What a command throws for input it cannot use (an option, a file, a folder): reported as "error: ..." with
/// exit code 2.

#include <stdexcept>

namespace stylet {

class CommandInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace stylet
