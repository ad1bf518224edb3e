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

/// What a controller plans with: the host samples the reference preview at prediction_step_s.
struct ControllerTiming {
  int preview_length = 1;          ///< reference points update() reads: t_k, t_k + step, ...
  double prediction_step_s = 0.0;  ///< 0: the host's loop period
};

class TipController {
 public:
  virtual ~TipController() = default;
  virtual ControllerTiming timing() const = 0;
  virtual void reset() = 0;
  /// reference_preview_mm: timing().preview_length columns, prediction_step_s apart.
  virtual Command update(const Measurement& measurement, const Eigen::Matrix3Xd& reference_preview_mm,
                         ControllerReport& report) = 0;
};

}  // namespace stylet
