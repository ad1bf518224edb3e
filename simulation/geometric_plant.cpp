#include "simulation/geometric_plant.hpp"

#include <cmath>
#include <stdexcept>

namespace stylet {

std::optional<PlantInput> parsePlantInput(std::string_view name) {
  if (name == "virtual") return PlantInput::virtual_rates;
  if (name == "tensions") return PlantInput::tendon_tensions;
  return std::nullopt;
}

GeometricPlant::GeometricPlant(const GeometricPlantSettings& settings)
    : settings_(settings), mapping_(settings.mapping) {
  const Eigen::Vector3d direction = tipDirection(settings_.initial_state);
  if (!settings_.initial_state.allFinite() || direction.norm() < 1e-9) {
    throw std::invalid_argument("initial state must be finite with a non-zero direction");
  }
  if (settings_.substeps < 1) throw std::invalid_argument("substeps must be >= 1");
  if (!(settings_.tube_radius_mm >= 0.0)) throw std::invalid_argument("tube radius must be >= 0 mm");
  settings_.initial_state.tail<3>().normalize();
  reset();
}

void GeometricPlant::reset() {
  state_ = settings_.initial_state;
  applied_input_.setZero();
  applied_tensions_N_.setZero();
  time_s_ = 0.0;
  stage_position_mm_ = 0.0;
  path_mm_.assign(1, tipPosition(state_));
}

Measurement GeometricPlant::readMeasurement() {
  Measurement m;
  m.time_s = time_s_;
  m.tip_position_mm = tipPosition(state_);
  m.tip_direction = tipDirection(state_);
  m.stage_position_mm = stage_position_mm_;
  m.tendon_tensions_N = applied_tensions_N_;
  m.has_tendon_tensions = settings_.input == PlantInput::tendon_tensions;
  return m;
}

void GeometricPlant::writeCommand(const Command& command) {
  if (!command.virtual_input.allFinite() || !command.tendon_tensions_N.allFinite()) {
    throw PlantError("geometric plant: non-finite command");
  }
  if (settings_.input == PlantInput::virtual_rates) {
    applied_input_ = command.virtual_input;
    applied_tensions_N_ = command.tendon_tensions_N;
  } else {
    // Tendons only pull, up to the plant's own limit.
    applied_tensions_N_ = command.tendon_tensions_N.cwiseMax(0.0).cwiseMin(mapping_.maxTension());
    applied_input_ = mapping_.virtualInputFromTensions(command.insertionSpeed(), applied_tensions_N_);
  }
}

void GeometricPlant::advance(double duration_s) {
  if (!(std::isfinite(duration_s) && duration_s >= 0.0))
    throw PlantError("geometric plant: bad advance duration");
  const double dt = duration_s / settings_.substeps;
  for (int i = 0; i < settings_.substeps; ++i)
    state_ = stepTipState(state_, applied_input_, dt, settings_.discretization);
  if (!state_.allFinite()) throw PlantError("geometric plant: state became non-finite");
  time_s_ += duration_s;
  stage_position_mm_ += applied_input_(0) * duration_s;
  path_mm_.push_back(tipPosition(state_));
}

bool GeometricPlant::readShape(PlantShape& shape) {
  shape.clear();
  shape.centerline_mm = path_mm_;
  shape.centerline_radius_mm = settings_.tube_radius_mm;
  return true;
}

void GeometricPlant::release() {
  applied_input_.setZero();
  applied_tensions_N_.setZero();
}

}  // namespace stylet
