#pragma once
/// @file
/// A controller, seen from the host: measurement and reference preview in, command out.
/// update() throws ControllerError when the controller cannot give a usable command.

#include <Eigen/Core>
#include <stdexcept>

#include "simulation/run_types.hpp"

namespace stylet {

class ControllerError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class TipController {
 public:
  virtual ~TipController() = default;
  /// Number of reference points (at t_k, t_k + Ts, ...) update() needs.
  virtual int previewLength() const = 0;
  virtual void reset() = 0;
  /// reference_preview_mm: previewLength() columns.
  virtual Command update(const Measurement& measurement, const Eigen::Matrix3Xd& reference_preview_mm,
                         ControllerReport& report) = 0;
};

}  // namespace stylet
