#include "simulation/multibody/dynamic_stylet.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "simulation/multibody/multibody_plant.hpp"

namespace stylet {
namespace {

// The tip after depth_mm at 20 mm/s with 3 N on tendon 1, quasi-static and dynamic at mass_scale.
struct Pair {
  Eigen::Vector3d quasi_static, dynamic;
};
Pair insert(double depth_mm, double mass_scale) {
  QuasiStaticStylet reference(StyletGeometry{}, TissueParameters{}, QuasiStaticSettings{});
  QuasiStaticStylet integrated(StyletGeometry{}, TissueParameters{}, QuasiStaticSettings{});
  DynamicSettings settings;
  settings.mass_scale = mass_scale;
  DynamicStylet dynamics(integrated, settings);
  reference.setTensions(Eigen::Vector3d(3.0, 0.0, 0.0));
  integrated.setTensions(Eigen::Vector3d(3.0, 0.0, 0.0));
  for (double travelled = 0.0; travelled < depth_mm - 1e-9; travelled += 1.0) {
    reference.advance(1.0, 0.05);
    dynamics.advance(1.0, 0.05);
  }
  EXPECT_GT(dynamics.integratorSteps(), 0);
  return {reference.tipPosition(), integrated.tipPosition()};
}

TEST(DynamicStylet, AgreesWithTheQuasiStaticStyletOnAShortInsertion) {
  // The real stylet's masses: its bending modes (1e4-1e6 rad/s) follow the 20 mm/s stage at once.
  const Pair tips = insert(5.0, 1.0);
  EXPECT_GT(tips.quasi_static.y(), 0.02);  // it did bend
  EXPECT_LT((tips.dynamic - tips.quasi_static).norm(), 1e-4);
}

TEST(DynamicStylet, InertiaShowsWhenTheMassesAreScaledUp) {
  // A million times heavier, the stylet lags the stage: the comparison can see dynamics where they matter.
  const Pair real = insert(5.0, 1.0), heavy = insert(5.0, 1e6);
  EXPECT_GT((heavy.dynamic - heavy.quasi_static).norm(), 10.0 * (real.dynamic - real.quasi_static).norm());
}

TEST(DynamicStylet, RejectsBadSettings) {
  QuasiStaticStylet stylet(StyletGeometry{}, TissueParameters{}, QuasiStaticSettings{});
  DynamicSettings settings;
  settings.mass_scale = 0.0;
  EXPECT_THROW(DynamicStylet(stylet, settings), std::invalid_argument);
  MultibodyPlantSettings plant;
  plant.formulation = MultibodyFormulation::dynamic;
  plant.tissue.lateral_damping_N_s_per_mm2 = 0.1;  // the dynamic formulation has no tissue damping
  EXPECT_THROW(MultibodyPlant{plant}, std::invalid_argument);
}

TEST(DynamicStylet, RunsAsThePlantsFormulation) {
  MultibodyPlantSettings settings;
  settings.formulation = MultibodyFormulation::dynamic;
  MultibodyPlant plant(settings);
  Command command;
  command.virtual_input << 20.0, 0.0, 0.0;
  command.tendon_tensions_N << 0.0, 3.0, 3.0;
  plant.writeCommand(command);
  plant.advance(0.1);
  const Measurement m = plant.readMeasurement();
  EXPECT_NEAR(m.stage_position_mm, 2.0, 1e-12);
  EXPECT_LT(m.tip_position_mm.y(), 0.0);  // tendons 2 and 3 bend toward -y
  plant.reset();
  EXPECT_NEAR(plant.readMeasurement().tip_position_mm.norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace stylet
