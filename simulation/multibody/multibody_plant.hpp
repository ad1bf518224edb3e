#pragma once
/// @file
/// The multibody stylet as a plant: it applies the physical part of each command (insertion speed and the
/// three tendon tensions), holds it over the sample period, and measures the tip, the stage and the tensions.

#include <memory>

#include "simulation/multibody/dynamic_stylet.hpp"
#include "simulation/multibody/quasi_static_stylet.hpp"
#include "simulation/plant_driver.hpp"

namespace stylet {

/// What the plant reports as the tip direction.
enum class MeasuredDirection {
  path,      ///< the direction the tip has been cutting along (a tracker's estimate from tip positions)
  tip_link,  ///< the tip link's axis, which also swings with tension at rest
};

enum class MultibodyFormulation {
  quasi_static,  ///< one equilibrium per stage increment
  dynamic,       ///< Simbody integrates the same stylet with inertia (the cross-check)
};

struct MultibodyPlantSettings {
  MeasuredDirection measured_direction = MeasuredDirection::path;
  MultibodyFormulation formulation = MultibodyFormulation::quasi_static;
  DynamicSettings dynamics;
  StyletGeometry geometry;
  TissueParameters tissue;
  QuasiStaticSettings solver;
};

class MultibodyPlant final : public PlantDriver {
 public:
  /// Throws std::invalid_argument on non-physical settings.
  explicit MultibodyPlant(const MultibodyPlantSettings& settings);

  void reset() override;
  Measurement readMeasurement() override;
  void writeCommand(const Command& command) override;
  void advance(double duration_s) override;
  void release() override;
  /// The links, the routing disks of the articulated section, and the three tendons' routes.
  bool readShape(PlantShape& shape) override;
  std::vector<double> articulatedTwist() override { return stylet_.articulatedTwist(); }
  std::optional<AppliedInputs> appliedInputs() const override { return AppliedInputs{false, true}; }

  const QuasiStaticStylet& stylet() const { return stylet_; }

 private:
  QuasiStaticStylet stylet_;
  std::unique_ptr<DynamicStylet> dynamics_;  ///< the dynamic formulation, integrating stylet_
  double time_s_ = 0.0;
  double insertion_speed_mm_per_s_ = 0.0;
  bool measure_path_direction_ = true;
};

}  // namespace stylet
