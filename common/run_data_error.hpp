#pragma once
/// @file
/// A run folder's file (log.csv, shapes.csv) that is missing, cut off or malformed; the message names the
/// file and line.

#include <stdexcept>

namespace stylet {

class RunDataError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace stylet
