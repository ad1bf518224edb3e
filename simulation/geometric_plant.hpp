#pragma once
/// @file
/// The paper's geometric model as a plant. It takes either the virtual inputs directly (the paper's
/// simulation) or the tendon tensions through its own forward mapping, whose parameters may differ from the
/// controller's (to study calibration error).

#include <optional>

#include "controller/geometric_model.hpp"
#include "controller/tension_mapping.hpp"
#include "simulation/plant_driver.hpp"

namespace stylet {

enum class PlantInput {
  virtual_rates,    ///< apply (u_s, u_x, u_y) as commanded
  tendon_tensions,  ///< apply u_s and the forward mapping of the commanded tensions
};
std::optional<PlantInput> parsePlantInput(std::string_view name);

struct GeometricPlantSettings {
  Discretization discretization = Discretization::euler_normalized;
  TipState initial_state = makeTipState(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ());
  PlantInput input = PlantInput::virtual_rates;
  TensionMappingParameters mapping{};
  /// Substeps per advance() call, for integrating finer than the control period.
  int substeps = 1;
  /// Radius of the tube drawn along the traced path: the 15-gauge needle's outer radius.
  double tube_radius_mm = 0.915;
};

class GeometricPlant final : public PlantDriver {
 public:
  /// Throws std::invalid_argument on a non-finite or zero initial direction or substeps < 1.
  explicit GeometricPlant(const GeometricPlantSettings& settings);

  void reset() override;
  Measurement readMeasurement() override;
  void writeCommand(const Command& command) override;
  void advance(double duration_s) override;
  void release() override;
  /// The traced tip path as a tube.
  bool readShape(PlantShape& shape) override;
  std::optional<AppliedInputs> appliedInputs() const override {
    return AppliedInputs{settings_.input == PlantInput::virtual_rates,
                         settings_.input == PlantInput::tendon_tensions};
  }

  const TipState& state() const { return state_; }

 private:
  GeometricPlantSettings settings_;
  TensionMapping mapping_;
  TipState state_;
  VirtualInput applied_input_ = VirtualInput::Zero();
  Eigen::Vector3d applied_tensions_N_ = Eigen::Vector3d::Zero();
  double time_s_ = 0.0;
  double stage_position_mm_ = 0.0;
  std::vector<Eigen::Vector3d> path_mm_;  // the tip's path is the needle's centerline
};

}  // namespace stylet
