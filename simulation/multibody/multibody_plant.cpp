#include "simulation/multibody/multibody_plant.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace stylet {

MultibodyPlant::MultibodyPlant(const MultibodyPlantSettings& settings)
    : stylet_(settings.geometry, settings.tissue, settings.solver),
      measure_path_direction_(settings.measured_direction == MeasuredDirection::path) {
  if (settings.formulation == MultibodyFormulation::dynamic) {
    if (settings.tissue.lateral_damping_N_s_per_mm2 != 0.0)
      throw std::invalid_argument("the dynamic formulation needs tissue.lateral_damping_N_s_per_mm2 = 0");
    dynamics_ = std::make_unique<DynamicStylet>(stylet_, settings.dynamics);
  }
}

void MultibodyPlant::reset() {
  stylet_.reset();
  if (dynamics_) dynamics_->reset();
  time_s_ = 0.0;
  insertion_speed_mm_per_s_ = 0.0;
}

Measurement MultibodyPlant::readMeasurement() {
  Measurement m;
  m.time_s = time_s_;
  m.tip_position_mm = stylet_.tipPosition();
  m.tip_direction = measure_path_direction_ ? stylet_.pathDirection() : stylet_.tipDirection();
  m.stage_position_mm = stylet_.stageTravelMm();
  m.tendon_tensions_N = stylet_.tensions();
  m.has_tendon_tensions = true;
  m.insertion_force_N = stylet_.insertionForce();
  m.has_insertion_force = true;
  return m;
}

void MultibodyPlant::writeCommand(const Command& command) {
  if (!std::isfinite(command.insertionSpeed()) || !command.tendon_tensions_N.allFinite())
    throw PlantError("multibody plant: non-finite command");
  insertion_speed_mm_per_s_ = command.insertionSpeed();
  stylet_.setTensions(command.tendon_tensions_N.cwiseMax(0.0));  // tendons only pull
}

void MultibodyPlant::advance(double duration_s) {
  if (!(std::isfinite(duration_s) && duration_s >= 0.0))
    throw PlantError("multibody plant: bad advance duration");
  try {
    if (dynamics_)
      dynamics_->advance(insertion_speed_mm_per_s_ * duration_s, duration_s);
    else
      stylet_.advance(insertion_speed_mm_per_s_ * duration_s, duration_s);
  } catch (const std::exception& e) {
    throw PlantError(e.what());
  }
  time_s_ += duration_s;
}

void MultibodyPlant::release() {
  insertion_speed_mm_per_s_ = 0.0;
  stylet_.setTensions(Eigen::Vector3d::Zero());
}

bool MultibodyPlant::readShape(PlantShape& shape) {
  const ChainKinematics& chain = stylet_.chain();
  const StyletGeometry& g = stylet_.geometry();
  shape.clear();
  shape.centerline_mm = stylet_.centerline();
  shape.centerline_radius_mm = g.outer_radius_mm;
  const double disk_thickness_mm = 2.0 * g.via_point_setback_fraction * g.articulated_pitch_mm;
  for (int i = 0; i < chain.linkCount(); ++i) {
    const Eigen::Quaterniond orientation(chain.linkRotation(i));
    const double length = chain.linkLengthMm(i);
    shape.bodies.push_back(
        {chain.linkOrigin(i), orientation, length, g.outer_radius_mm, ShapeBody::Kind::link});
    if (i < g.shaft_link_count) continue;
    // A routing disk either side of each joint of the articulated section: the link's two hole rows.
    for (const double along : {0.0, length - 0.5 * disk_thickness_mm}) {
      shape.bodies.push_back({chain.stationPosition(i, Eigen::Vector3d(0, 0, along)), orientation,
                              0.5 * disk_thickness_mm, g.disk_radius_mm, ShapeBody::Kind::disk});
    }
  }
  for (int j = 0; j < 3; ++j) shape.tendons_mm.push_back(stylet_.tendonRoute(j));
  return true;
}

}  // namespace stylet
