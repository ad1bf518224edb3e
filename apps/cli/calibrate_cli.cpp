#include "apps/calibrate/calibration_command.hpp"
#include "apps/cli/commands.hpp"

namespace stylet {

void addCalibrateCommand(CommandLine& cli) {
  auto o = std::make_shared<CalibrateOptions>();
  o->out_dir = "results/calibration";
  Subcommand calibrate =
      cli.add("calibrate", "Fit kappa = c tau per tendon from planar insertions (paper Sec. II-C)");
  calibrate.option("scenario", o->scenario_file, "Scenario with mode: calibration").required().existingFile();
  calibrate
      .option("--trajectories", o->trajectories_csv,
              "Measured paths instead of the plant: CSV tendon,tension_N,x_mm,y_mm,z_mm (tendon 1-3)")
      .existingFile();
  calibrate.option("--out", o->out_dir, "Output folder").showDefault();
  addOverridesOption(calibrate, o->overrides);
  addAllowHardwareFlag(calibrate, o->allow_hardware);
  calibrate.runs([o] { return runCalibrateCommand(*o); });
}

}  // namespace stylet
