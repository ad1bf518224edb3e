#include "plugins/abi_conversion.hpp"

namespace stylet {

stylet_measurement toAbi(const Measurement& m) {
  stylet_measurement out{};
  out.struct_size = sizeof(out);
  out.time_s = m.time_s;
  out.host_time_s = m.host_time_s;
  for (int i = 0; i < 3; ++i) {
    out.tip_position_mm[i] = m.tip_position_mm(i);
    out.tip_direction[i] = m.tip_direction(i);
    out.tendon_tension_N[i] = m.tendon_tensions_N(i);
  }
  out.stage_position_mm = m.stage_position_mm;
  out.insertion_force_N = m.insertion_force_N;
  out.sequence = m.sequence;
  out.applied_command_sequence = m.applied_command_sequence;
  out.tip_age_s = m.tip_age_s;
  out.valid_fields = STYLET_MEASURED_TIP_POSITION | STYLET_MEASURED_TIP_DIRECTION |
                     STYLET_MEASURED_STAGE_POSITION | STYLET_MEASURED_TIP_AGE |
                     (m.has_tendon_tensions ? static_cast<uint32_t>(STYLET_MEASURED_TENDON_TENSIONS) : 0u) |
                     (m.has_insertion_force ? static_cast<uint32_t>(STYLET_MEASURED_INSERTION_FORCE) : 0u);
  return out;
}

Measurement fromAbi(const stylet_measurement& m) {
  Measurement out;
  out.time_s = m.time_s;
  out.host_time_s = m.host_time_s;
  out.sequence = m.sequence;
  out.applied_command_sequence = m.applied_command_sequence;
  out.tip_position_mm = Eigen::Vector3d(m.tip_position_mm);
  out.tip_direction = Eigen::Vector3d(m.tip_direction);
  out.tendon_tensions_N = Eigen::Vector3d(m.tendon_tension_N);
  out.stage_position_mm = m.stage_position_mm;
  out.has_tendon_tensions = (m.valid_fields & STYLET_MEASURED_TENDON_TENSIONS) != 0;
  out.has_insertion_force = (m.valid_fields & STYLET_MEASURED_INSERTION_FORCE) != 0;
  if (out.has_insertion_force) out.insertion_force_N = m.insertion_force_N;
  // A 4.0-4.5 side never sets the bit (and may not have the member): its tip is as old as time_s.
  if ((m.valid_fields & STYLET_MEASURED_TIP_AGE) != 0 && STYLET_HAS_MEMBER(&m, stylet_measurement, tip_age_s))
    out.tip_age_s = m.tip_age_s;
  return out;
}

stylet_command toAbi(const Command& c) {
  stylet_command out{};
  out.struct_size = sizeof(out);
  out.sequence = c.sequence;
  out.valid_until_s = c.valid_until_s;
  out.insertion_speed_mm_per_s = c.virtual_input(0);
  out.bend_rate_rad_per_s[0] = c.virtual_input(1);
  out.bend_rate_rad_per_s[1] = c.virtual_input(2);
  for (int i = 0; i < 3; ++i) out.tendon_tension_N[i] = c.tendon_tensions_N(i);
  return out;
}

Command fromAbi(const stylet_command& c) {
  Command out;
  out.sequence = c.sequence;
  out.valid_until_s = c.valid_until_s;
  out.virtual_input << c.insertion_speed_mm_per_s, c.bend_rate_rad_per_s[0], c.bend_rate_rad_per_s[1];
  out.tendon_tensions_N = Eigen::Vector3d(c.tendon_tension_N);
  return out;
}

}  // namespace stylet
