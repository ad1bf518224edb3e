#include "apps/compare/compare_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "apps/command/plant_guard.hpp"
#include "apps/command/scenario_batch.hpp"
#include "apps/exit_codes.hpp"
#include "apps/io/interruption.hpp"
#include "apps/io/run_folder.hpp"
#include "apps/run/gnuplot.hpp"
#include "apps/run/scenario_runner.hpp"
#include "apps/scenario/plugin_keys.hpp"
#include "apps/scenario/scenario.hpp"
#include "common/checked_output.hpp"
#include "plugins/plugin_config.hpp"
#include "simulation/geometric_plant.hpp"
#include "simulation/safe_plant.hpp"

namespace stylet {
namespace {

// Below this depth a percentage of the inserted length means little (both tips start together).
constexpr double kMinimumDepthForPercentMm = 10.0;

struct CompareResult {
  double inserted_mm = 0, final_error_mm = 0, final_percent = 0, max_error_mm = 0, max_percent = 0;
  int clamped_steps = 0;
};

void writePlots(const std::filesystem::path& dir, const std::string& name) {
  // compare.csv columns: 2 stage, 3-5 plant tip, 6-8 geometric tip, 9 error mm, 10 error %.
  CheckedFile file(dir / "compare.gp");
  std::ostream& gp = file.stream();
  const std::string title = gnuplotText(name);
  gp << "set datafile separator ','\nset terminal pngcairo size 1200,420 font 'Sans,10' noenhanced\nset "
        "grid\n"
        "set key top left\nf = 'compare.csv'\nset output 'overlay.png'\nset multiplot layout 1,2 title '"
     << title
     << " - tip paths: plant vs geometric model'\nset xlabel 'z [mm]'\nset ylabel 'x [mm]'\n"
        "plot f u 5:3 every ::1 w l lw 2 t 'plant', f u 8:6 every ::1 w l dt 2 lw 2 t 'geometric'\n"
        "set ylabel 'y [mm]'\n"
        "plot f u 5:4 every ::1 w l lw 2 t 'plant', f u 8:7 every ::1 w l dt 2 lw 2 t 'geometric'\n"
        "unset multiplot\nset output 'error.png'\nset multiplot layout 1,2 title '"
     << title
     << " - tip distance, geometric model vs plant'\nset xlabel 'insertion depth [mm]'\nset ylabel 'error "
        "[mm]'\n"
        "plot f u 2:9 every ::1 w l lw 2 t 'error'\nset ylabel 'error [% of inserted length]'\n"
        "plot f u 2:10 every ::1 w l lw 2 t 'error %', 3 w l dt 2 t '3 %'\nunset multiplot\n";
  file.close();
  const std::string problem = runGnuplot(dir, "compare.gp");
  if (!problem.empty()) std::cerr << "warning: " << name << ": no plots: " << problem << "\n";
}

// The plant runs the profile through the host's safety layer; the geometric model gets the commands as sent.
CompareResult compareOne(const Scenario& s, SafePlant& plant, const std::filesystem::path& dir) {
  plant.start();
  const Measurement start = plant.read();
  GeometricPlantSettings geometric_settings;
  geometric_settings.discretization = Discretization::exact;
  geometric_settings.input = PlantInput::tendon_tensions;
  geometric_settings.initial_state = start.tipState();
  geometric_settings.substeps = 4;
  const PluginConfiguration mapping =
      configurationOf(s.resolved["compare"]["mapping"], compareMappingKeys(), s.sample_time_s);
  geometric_settings.mapping = readTensionMapping(sdk::Config(mapping.view()), "", "compare.mapping");
  GeometricPlant geometric(geometric_settings);
  const OpenLoopProfile profile(s.open_loop_profile);

  writeFileAtomically(dir / "scenario.resolved.yaml",
                      "# " + s.source_file + " with every default filled in\n" + emitYaml(s.resolved));
  CheckedFile csv(dir / "compare.csv");
  csv << "time_s,stage_mm,plant_x_mm,plant_y_mm,plant_z_mm,geometric_x_mm,geometric_y_mm,geometric_z_mm,"
         "error_mm,error_percent_of_inserted\n";
  csv.stream().precision(10);
  CompareResult r;
  for (int step = 0;; ++step) {
    const Measurement a = plant.readChecked(), b = geometric.readMeasurement();
    const double depth = a.stage_position_mm;
    const double error = (a.tip_position_mm - b.tip_position_mm).norm();
    const double percent = std::abs(depth) > 1e-9 ? 100.0 * error / std::abs(depth) : 0.0;
    csv << step * s.sample_time_s << ',' << depth << ',' << a.tip_position_mm.x() << ','
        << a.tip_position_mm.y() << ',' << a.tip_position_mm.z() << ',' << b.tip_position_mm.x() << ','
        << b.tip_position_mm.y() << ',' << b.tip_position_mm.z() << ',' << error << ',' << percent << '\n';
    csv.flush();
    r.inserted_mm = depth, r.final_error_mm = error, r.final_percent = percent;
    r.max_error_mm = std::max(r.max_error_mm, error);
    if (std::abs(depth) >= kMinimumDepthForPercentMm) r.max_percent = std::max(r.max_percent, percent);
    if (step == s.steps) break;
    if (interruptionRequested()) throw std::runtime_error(interruptionText());
    // The profile on the run's clock (the device's counts from when it powered up).
    const LimitedCommand sent = plant.step(profile.commandAt(step * s.sample_time_s), a, s.sample_time_s);
    if (sent.clamped) ++r.clamped_steps;
    geometric.writeCommand(sent.command);
    geometric.advance(s.sample_time_s);
  }
  if (const std::string problems = plant.shutDown(); !problems.empty()) throw PlantError(problems);
  csv.close();
  if (s.plots) writePlots(dir, s.name);
  return r;
}

}  // namespace

int runCompareCommand(const CompareOptions& options) {
  std::vector<Scenario> scenarios;
  if (!prepareScenarioBatch({options.scenario_files, options.overrides, "compare", {"open_loop"}}, scenarios))
    return kExitBadInput;
  // Every plant is loaded (and refused, if it is hardware nobody asked for) before a folder is claimed.
  std::vector<LoadedPlant> plants;
  const bool loaded = loadEachScenario(scenarios, [&](const Scenario& s) {
    plants.push_back(loadScenarioPlant(s));
    if (auto refusal = hardwareRefusal(*plants.back().plant, "compare", options.allow_hardware))
      throw std::runtime_error(*refusal);
  });
  if (!loaded) return kExitBadInput;
  std::vector<RunFolder> folders;
  if (!claimRunFolders(scenarios, options.out_dir, folders)) return kExitBadInput;
  std::printf("%-30s %11s %14s %13s %12s %13s\n", "scenario", "inserted_mm", "final_error_mm",
              "final_error_%", "max_error_mm", "max_error_%");
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const Scenario& s = scenarios[i];
    const std::filesystem::path& dir = folders[i].path();
    LoadedPlant& plant = plants[i];
    CompareResult r;
    SafePlant safe(*plant.plant, s.safety);
    try {
      r = compareOne(s, safe, dir);
    } catch (const ConfigError& e) {
      std::cerr << "error: " << s.source_file << ": " << e.what() << "\n";
      return kExitBadInput;
    } catch (const std::exception& e) {
      return reportPlantStop(s.name, e, safe);
    }
    std::printf("%-30s %11.1f %14.3f %13.2f %12.3f %13.2f\n", s.name.c_str(), r.inserted_mm, r.final_error_mm,
                r.final_percent, r.max_error_mm, r.max_percent);
    std::fflush(stdout);
    if (r.clamped_steps > 0)
      std::cerr << "warning: " << s.name << ": the host's safety limits clamped " << r.clamped_steps << " of "
                << s.steps << " commands of the profile; both models got the clamped ones\n";
  }
  std::cerr << "results in " << options.out_dir
            << " (max_error_% over depths >= " << kMinimumDepthForPercentMm << " mm)\n";
  return 0;
}

}  // namespace stylet
