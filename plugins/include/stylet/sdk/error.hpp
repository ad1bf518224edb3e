#pragma once
/// @file
/// stylet::sdk::Error: a failed call with the status the glue returns for it. Throw it (or any
/// std::exception) from a plugin; no exception crosses the C ABI.

#include <stylet/plugin_api.h>

#include <stdexcept>
#include <string>

namespace stylet::sdk {

/// A failed call with the status the glue returns for it.
class Error : public std::runtime_error {
 public:
  Error(stylet_status status, const std::string& what) : std::runtime_error(what), status_(status) {}
  stylet_status status() const { return status_; }

 private:
  stylet_status status_;
};

}  // namespace stylet::sdk
