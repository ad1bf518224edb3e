#pragma once
/// @file
/// What flows between the host, the controller and the plant in one sample period. Units: mm, s, rad, N.

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <string>

#include "controller/geometric_model.hpp"

namespace stylet {

struct Measurement {
  double time_s = 0.0;                         ///< the plant's (device's) clock when acquired
  double host_time_s = 0.0;                    ///< the host's monotonic clock when received
  std::uint64_t sequence = 0;                  ///< counts measurements from 1
  std::uint64_t applied_command_sequence = 0;  ///< the last command the plant applied
  Eigen::Vector3d tip_position_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d tip_direction = Eigen::Vector3d::UnitZ();
  double tip_age_s =
      0.0;  ///< how long before time_s the tip was acquired (a tracker's latency; 0: at time_s)
  double stage_position_mm = 0.0;
  Eigen::Vector3d tendon_tensions_N = Eigen::Vector3d::Zero();
  bool has_tendon_tensions = false;
  double insertion_force_N = 0.0;  ///< axial force the stage pushes with, if the plant measures it
  bool has_insertion_force = false;

  TipState tipState() const { return makeTipState(tip_position_mm, tip_direction); }
};

/// Both representations of one command: the virtual inputs (u_s, u_x, u_y) and the physical ones
/// (insertion speed u_s and three tendon tensions).
struct Command {
  std::uint64_t sequence = 0;  ///< strictly increasing from 1, set by the host
  double valid_until_s = std::numeric_limits<double>::infinity();  ///< plant clock; refused after it
  VirtualInput virtual_input = VirtualInput::Zero();
  Eigen::Vector3d tendon_tensions_N = Eigen::Vector3d::Zero();

  double insertionSpeed() const { return virtual_input(0); }
  static Command stop() { return {}; }
};

struct ControllerReport {
  std::uint32_t solver_status = 0;
  std::string status_name;
  std::uint32_t iterations = 0;
  bool tensions_unreachable = false;
  bool tension_saturated = false;
  bool solver_failed = false;  ///< the controller found no converged solution this step
  double cost = 0.0;
};

}  // namespace stylet
