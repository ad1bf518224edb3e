#include "simulation/geometric_plant.hpp"

#include <gtest/gtest.h>

namespace stylet {
namespace {

TEST(GeometricPlant, TensionInputUsesThePlantsOwnMapping) {
  GeometricPlantSettings settings;
  settings.input = PlantInput::tendon_tensions;
  settings.mapping.tendon_curves.fill(TendonCurvatureCurve::linear(2 * 3.7e-4));  // a stiffer-bending plant
  GeometricPlant plant(settings);
  Command c;
  c.virtual_input << 20.0, 99.0, 99.0;  // ignored by a tension plant
  c.tendon_tensions_N << 5.0, 0.0, 0.0;
  plant.writeCommand(c);
  plant.advance(0.05);
  const Measurement m = plant.readMeasurement();
  // Tendon 1 gives kappa_x = 2 * 3.7e-4 * 5 = 3.7e-3 1/mm, so u_x = 0.074 rad/s and d turns toward +y.
  EXPECT_NEAR(m.tip_direction.y(), 0.074 * 0.05, 1e-6);
  EXPECT_NEAR(m.time_s, 0.05, 1e-15);
  EXPECT_NEAR(m.stage_position_mm, 1.0, 1e-12);
  EXPECT_TRUE(m.has_tendon_tensions);
}

TEST(GeometricPlant, ReleaseStopsEverything) {
  GeometricPlant plant(GeometricPlantSettings{});
  Command c;
  c.virtual_input << 20.0, 1.0, 0.0;
  plant.writeCommand(c);
  plant.release();
  plant.advance(1.0);
  EXPECT_LT(plant.readMeasurement().tip_position_mm.norm(), 1e-15);
}

TEST(GeometricPlant, RejectsNonFiniteCommandsAndBadSettings) {
  GeometricPlant plant(GeometricPlantSettings{});
  Command c;
  c.virtual_input(1) = std::nan("");
  EXPECT_THROW(plant.writeCommand(c), PlantError);
  GeometricPlantSettings bad;
  bad.initial_state.tail<3>().setZero();
  EXPECT_THROW(GeometricPlant{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace stylet
