#include "apps/calibrate/calibration_command.hpp"
#include "apps/cli/commands.hpp"
#include "apps/cli/common_options.hpp"

namespace stylet {

void addCalibrateCommand(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<CalibrateOptions>();
  options->out_dir = "results/calibration";
  CLI::App* calibrate = app.add_subcommand(
      "calibrate", "Fit kappa = c tau per tendon from planar insertions (paper Sec. II-C)");
  calibrate->add_option("scenario", options->scenario_file, "Scenario with mode: calibration")
      ->required()
      ->check(CLI::ExistingFile);
  calibrate
      ->add_option("--trajectories", options->trajectories_csv,
                   "Measured paths instead of the plant: CSV tendon,tension_N,x_mm,y_mm,z_mm (tendon 1-3)")
      ->check(CLI::ExistingFile);
  calibrate->add_option("--out", options->out_dir, "Output folder")->capture_default_str();
  addOverridesOption(*calibrate, options->overrides);
  addAllowHardwareFlag(*calibrate, options->allow_hardware);
  calibrate->callback([options, &exit_code] { exit_code = runCalibrateCommand(*options); });
}

}  // namespace stylet
