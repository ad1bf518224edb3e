#include "apps/calibrate/calibration_command.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "apps/calibrate/calibration_settings.hpp"
#include "apps/calibrate/calibration_summary.hpp"
#include "apps/calibrate/trajectory_csv.hpp"
#include "apps/command/plant_guard.hpp"
#include "apps/command/scenario_batch.hpp"
#include "apps/exit_codes.hpp"
#include "apps/io/interruption.hpp"
#include "apps/io/run_folder.hpp"
#include "apps/run/gnuplot.hpp"
#include "apps/run/scenario_runner.hpp"
#include "apps/scenario/scenario.hpp"
#include "common/checked_output.hpp"
#include "controller/calibration_fit.hpp"
#include "plugins/calibration_file.hpp"
#include "simulation/safe_plant.hpp"

namespace stylet {
namespace {

// Below this every level's curvature counts as straight (a path radius beyond 1 km).
constexpr double kStraightCurvaturePerMm = 1e-6;
constexpr std::size_t kMinimumPathPoints = 4;

// The tendons to calibrate, 0-based, from their numbers 1-3.
std::vector<int> tendonIndices(const CalibrationSettings& s) {
  std::vector<int> tendons;
  for (double number : s.tendon_numbers) {
    const int tendon = static_cast<int>(std::lround(number)) - 1;
    if (number != tendon + 1.0 || std::find(tendons.begin(), tendons.end(), tendon) != tendons.end())
      throw std::invalid_argument("calibration.tendons: expected distinct whole numbers 1, 2 or 3");
    tendons.push_back(tendon);
  }
  return tendons;
}

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", value);
  return text;
}

// A level the host would clamp would be recorded as a level it is not: refused before anything moves.
void checkAgainstLimits(const CalibrationSettings& s, const SafetyLimits& limits) {
  for (double level : s.levels_N) {
    if (level > limits.max_tension_N)
      throw std::invalid_argument("calibration.tension_levels_N: " + number(level) +
                                  " N is above safety.max_tension_N = " + number(limits.max_tension_N) +
                                  " N (raise the limit in the scenario to calibrate beyond it)");
  }
  if (s.speed_mm_per_s > limits.max_insertion_speed_mm_per_s)
    throw std::invalid_argument("calibration.insertion_speed_mm_per_s: " + number(s.speed_mm_per_s) +
                                " mm/s is above safety.max_insertion_speed_mm_per_s = " +
                                number(limits.max_insertion_speed_mm_per_s) + " mm/s");
}

// One planar insertion per tendon and level through the host's safety layer, the plant reset before each,
// the tip sampled every spacing_mm of stage travel.
std::vector<CalibrationPath> runInsertions(SafePlant& plant, const CalibrationSettings& s) {
  const bool show_progress = isatty(fileno(stderr)) != 0;  // a log file gets no carriage-return updates
  std::vector<CalibrationPath> paths;
  if (!plant.capabilities().can_reset)
    throw std::runtime_error(
        "calibration insertions need a plant that resets itself between them; record the "
        "paths on the bench and give them with --trajectories");
  plant.start();
  const double dt = s.spacing_mm / s.speed_mm_per_s;
  const int samples = static_cast<int>(std::floor(s.insertion_mm / s.spacing_mm + 1e-9));
  for (int tendon : tendonIndices(s)) {
    for (double level : s.levels_N) {
      if (interruptionRequested()) throw std::runtime_error(interruptionText());
      if (show_progress) std::fprintf(stderr, "\rcalibrating: tendon %d at %.2f N   ", tendon + 1, level);
      plant.reset();
      Command command;
      command.virtual_input(0) = s.speed_mm_per_s;
      command.tendon_tensions_N(tendon) = level;
      CalibrationPath path{tendon, level, {}};
      for (int k = 0; k <= samples; ++k) {
        const Measurement measured = plant.readChecked();
        if (k * s.spacing_mm >= s.skip_depth_mm - 1e-9) path.points_mm.push_back(measured.tip_position_mm);
        if (k == samples) break;
        if (plant.step(command, measured, dt).clamped)  // the device's own limits are lower
          throw SafetyStop("the safety layer clamped the calibration command (tendon " +
                           std::to_string(tendon + 1) + " at " + number(level) +
                           " N): the path would not be at its level");
      }
      plant.driver().release();  // a failure here throws: the caller reports it
      paths.push_back(std::move(path));
    }
  }
  if (show_progress) std::fprintf(stderr, "\n");
  if (const std::string problems = plant.shutDown(); !problems.empty()) throw PlantError(problems);
  return paths;
}

struct LevelResult {
  double tension_N, curvature_per_mm, rms_mm;
  bool in_fit;
};
struct TendonResult {
  int tendon;
  std::vector<LevelResult> levels;
  ProportionalFit fit;
  double linear_up_to_N = 0.0;  ///< the highest level before the first one outside the tolerance
  bool nonlinear_found = false;
  double direction_rad = 0.0;  ///< mean direction the paths bend toward in the x-y plane
};

// The direction in the x-y plane the tendon's paths end up displaced toward, averaged over its levels.
double meanBendingDirection(const std::vector<CalibrationPath>& paths, int tendon) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const auto& path : paths) {
    if (path.tendon != tendon || path.points_mm.size() < 2) continue;
    const Eigen::Vector3d lateral = path.points_mm.back() - path.points_mm.front();
    const Eigen::Vector2d xy(lateral.x(), lateral.y());
    if (xy.norm() > 0) sum += xy.normalized();
  }
  return std::atan2(sum.y(), sum.x());
}

// The mapping's convention: tendon j bends 120 degrees counterclockwise of tendon j - 1. Paths that break it
// come from wrongly numbered tendons or mirrored coordinates, and a calibration of them would steer wrongly.
std::optional<std::string> tendonOrderProblem(const std::vector<TendonResult>& results) {
  constexpr double kToleranceRad = 30.0 * std::numbers::pi / 180.0;
  for (std::size_t a = 0; a < results.size(); ++a) {
    for (std::size_t b = a + 1; b < results.size(); ++b) {
      const double expected = 2.0 * std::numbers::pi / 3.0 * (results[b].tendon - results[a].tendon);
      double off = results[b].direction_rad - results[a].direction_rad - expected;
      off = std::remainder(off, 2.0 * std::numbers::pi);
      if (std::abs(off) > kToleranceRad) {
        char text[200];
        std::snprintf(
            text, sizeof(text),
            "tendon %d bends %.0f degrees from tendon %d, expected %.0f (counterclockwise, 120 per "
            "tendon): the tendons' numbering or the paths' frame is wrong",
            results[b].tendon + 1,
            std::remainder(results[b].direction_rad - results[a].direction_rad, 2 * std::numbers::pi) * 180 /
                std::numbers::pi,
            results[a].tendon + 1, std::remainder(expected, 2 * std::numbers::pi) * 180 / std::numbers::pi);
        return std::string(text);
      }
    }
  }
  return std::nullopt;
}

void writeResults(const std::filesystem::path& dir, const Scenario& scenario, const std::string& source,
                  const std::vector<CalibrationPath>& paths, const std::vector<TendonResult>& results) {
  writeFileAtomically(
      dir / "scenario.resolved.yaml",
      "# " + scenario.source_file + " with every default filled in\n" + emitYaml(scenario.resolved));
  {
    CheckedFile csv(dir / "paths.csv");
    csv << "tendon,tension_N,x_mm,y_mm,z_mm\n";
    csv.stream().precision(10);
    for (const auto& path : paths)
      for (const auto& p : path.points_mm)
        csv << path.tendon + 1 << ',' << path.tension_N << ',' << p.x() << ',' << p.y() << ',' << p.z()
            << '\n';
    csv.close();
  }
  CheckedFile fits(dir / "curvature_fits.csv");
  fits << "tendon,tension_N,curvature_per_mm,fitted_per_mm,relative_deviation,circle_rms_mm,in_fit\n";
  fits.stream().precision(10);
  double c_sum = 0.0;
  std::printf("%-7s %14s %8s %16s  %s\n", "tendon", "c_1/(mm N)", "R^2", "linear_up_to_N",
              "levels (tension N: curvature 1/mm, deviation)");
  for (const auto& r : results) {
    c_sum += r.fit.slope;
    std::string levels;
    for (const auto& level : r.levels) {
      const double fitted = r.fit.slope * level.tension_N;
      const double deviation = fitted != 0 ? (level.curvature_per_mm - fitted) / fitted : 0.0;
      fits.stream() << r.tendon + 1 << ',' << level.tension_N << ',' << level.curvature_per_mm << ','
                    << fitted << ',' << deviation << ',' << level.rms_mm << ',' << int(level.in_fit) << '\n';
      char text[96];
      std::snprintf(text, sizeof(text), "%s%.3g: %.4g, %+.1f%%", levels.empty() ? "" : "; ", level.tension_N,
                    level.curvature_per_mm, 100 * deviation);
      levels += text;
    }
    char linear[32];
    std::snprintf(linear, sizeof(linear), "%.3g%s", r.linear_up_to_N, r.nonlinear_found ? "" : " (all)");
    std::printf("%-7d %14.4e %8.5f %16s  %s\n", r.tendon + 1, r.fit.slope, r.fit.r_squared, linear,
                levels.c_str());
  }
  fits.close();
  // The file needs all three tendons; an uncalibrated one takes the mean of the others (and says so).
  std::array<CalibrationFileTendon, 3> tendons;
  for (int tendon = 0; tendon < 3; ++tendon) {
    const auto found =
        std::find_if(results.begin(), results.end(), [&](auto& r) { return r.tendon == tendon; });
    std::ostringstream comment;
    comment.precision(8);
    if (found == results.end()) {
      tendons[tendon] = {c_sum / static_cast<double>(results.size()), "not calibrated: mean of the others"};
      std::cerr << "note: tendon " << tendon + 1
                << " was not calibrated; the file gives it the others' mean c\n";
    } else {
      comment << "R^2 " << found->fit.r_squared << ", linear up to " << found->linear_up_to_N << " N";
      tendons[tendon] = {found->fit.slope, comment.str()};
    }
  }
  writeFileAtomically(dir / "calibration.yaml",
                      calibrationFileText("written by stylet calibrate from " + source + " (scenario " +
                                              scenario.source_file + ")",
                                          tendons));

  CheckedFile gp_file(dir / "calibration.gp");
  std::ostream& gp = gp_file.stream();
  gp << "set datafile separator ','\nset terminal pngcairo size 900,560 font 'Sans,10' noenhanced\n"
        "set output 'calibration.png'\nset grid\nset key top left\n"
        "set title '"
     << gnuplotText(scenario.name)
     << " - curvature vs tension (circle fits) and kappa = c tau'\n"
        "set xlabel 'tension [N]'\nset ylabel 'curvature [1/mm]'\n"
        "plot ";
  for (std::size_t i = 0; i < results.size(); ++i) {
    const int t = results[i].tendon + 1;
    gp << (i ? ", " : "") << "'curvature_fits.csv' u 2:($1==" << t
       << " ? $3 : 1/0) every ::1 w p pt 7 ps 1.2 lc " << t << " t 'tendon " << t << "', "
       << results[i].fit.slope << "*x w l lc " << t << " t 'c = " << results[i].fit.slope << "'";
  }
  gp << "\n";
  gp_file.close();
  const std::string problem = runGnuplot(dir, "calibration.gp");
  if (!problem.empty()) std::cerr << "warning: no plot: " << problem << "\n";
  // Last: a folder whose summary says finished holds every file (a study resumes on it).
  CalibrationSummary summary{scenario.name, scenario.source_file, source, {}};
  for (const auto& r : results) {
    CalibratedTendonSummary t;
    t.tendon = r.tendon + 1;
    t.curvature_per_tension_per_mm_N = r.fit.slope;
    t.r_squared = r.fit.r_squared;
    t.linear_up_to_N = r.linear_up_to_N;
    t.nonlinear_found = r.nonlinear_found;
    const CalibrationPath* top = nullptr;
    for (const auto& path : paths)
      if (path.tendon == r.tendon && (!top || path.tension_N > top->tension_N)) top = &path;
    t.top_level_N = top->tension_N;
    t.top_level_path = tipPathMetrics(top->points_mm);
    summary.tendons.push_back(std::move(t));
  }
  writeCalibrationSummary(dir, summary);
  std::cerr << "calibration file: " << (dir / "calibration.yaml").string() << "\n";
}

}  // namespace

int runCalibrateCommand(const CalibrateOptions& options) {
  std::vector<Scenario> scenarios;
  // The folder is claimed once the fit has succeeded, so a failed calibration leaves the last one's.
  if (!prepareScenarioBatch({{options.scenario_file}, options.overrides, "calibrate", {"calibration"}},
                            scenarios))
    return kExitBadInput;
  const Scenario& scenario = scenarios.front();
  {
    std::error_code ec;
    if (std::filesystem::exists(options.out_dir, ec) && !std::filesystem::is_directory(options.out_dir, ec)) {
      std::cerr << "error: " << options.out_dir << ": exists and is not a folder\n";
      return kExitBadInput;
    }
  }
  const CalibrationSettings& settings = scenario.calibration;
  try {
    tendonIndices(settings);
    if (options.trajectories_csv.empty()) checkAgainstLimits(settings, scenario.safety);
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << scenario.source_file << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  std::vector<CalibrationPath> paths;
  std::string source;
  try {
    if (!options.trajectories_csv.empty()) {
      paths = readPathsCsv(options.trajectories_csv);
      source = options.trajectories_csv;
    } else {
      LoadedPlant plant = loadScenarioPlant(scenario);
      if (auto refusal = hardwareRefusal(*plant.plant, "calibrate", options.allow_hardware)) {
        std::cerr << "error: " << scenario.source_file << ": " << *refusal << "\n";
        return kExitBadInput;
      }
      source = std::filesystem::path(plant.file).filename().string();
      SafePlant safe(*plant.plant, scenario.safety);
      try {
        paths = runInsertions(safe, settings);
      } catch (const std::exception& e) {
        return reportPlantStop(scenario.name, e, safe);
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  }

  std::vector<TendonResult> results;
  for (int tendon = 0; tendon < 3; ++tendon) {
    TendonResult r{tendon, {}, {}, 0.0, false};
    std::vector<double> x, y;
    for (const auto& path : paths) {
      if (path.tendon != tendon) continue;
      if (path.points_mm.size() < kMinimumPathPoints) {
        std::cerr << "error: tendon " << tendon + 1 << " at " << path.tension_N
                  << " N: " << path.points_mm.size() << " points; a curvature fit needs at least "
                  << kMinimumPathPoints << "\n";
        return kExitBadInput;
      }
      CircleFit circle;
      try {
        circle = fitCircleInPlane(path.points_mm);
      } catch (const std::invalid_argument& e) {
        std::cerr << "error: tendon " << tendon + 1 << " at " << path.tension_N << " N: " << e.what() << "\n";
        return kExitBadInput;
      }
      const bool in_fit = path.tension_N <= settings.fit_max_tension_N;
      r.levels.push_back({path.tension_N, circle.curvature_per_mm, circle.rms_residual_mm, in_fit});
      if (in_fit) x.push_back(path.tension_N), y.push_back(circle.curvature_per_mm);
    }
    if (r.levels.empty()) continue;
    if (x.empty()) {
      std::cerr << "error: tendon " << tendon + 1 << ": no level at or below calibration.fit_max_tension_N\n";
      return kExitBadInput;
    }
    r.fit = fitProportional(x, y);
    if (!(r.fit.slope > 0.0) || !std::isfinite(r.fit.slope) ||
        *std::max_element(y.begin(), y.end()) < kStraightCurvaturePerMm) {
      std::cerr << "error: tendon " << tendon + 1
                << ": the paths do not bend with tension (fitted c = " << r.fit.slope
                << " 1/(mm N)); nothing written\n";
      return kExitBadInput;
    }
    r.direction_rad = meanBendingDirection(paths, tendon);
    std::sort(r.levels.begin(), r.levels.end(), [](auto& a, auto& b) { return a.tension_N < b.tension_N; });
    for (const auto& level : r.levels) {
      const double predicted = r.fit.slope * level.tension_N;
      if (std::abs(level.curvature_per_mm - predicted) > settings.linearity_tolerance * std::abs(predicted)) {
        r.nonlinear_found = true;
        break;
      }
      r.linear_up_to_N = level.tension_N;
    }
    results.push_back(std::move(r));
  }
  if (results.empty()) {
    std::cerr << "error: no calibration paths\n";
    return kExitBadInput;
  }
  if (auto problem = tendonOrderProblem(results)) {
    std::cerr << "error: " << *problem << "; nothing written\n";
    return kExitBadInput;
  }
  try {
    // Neither the scenario nor the paths read may be an earlier calibration's file the claim removes.
    const RunFolder folder(options.out_dir, FolderClaim::exclusive,
                           {options.scenario_file, options.trajectories_csv});
    writeResults(folder.path(), scenario, source, paths, results);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return dynamic_cast<const RunFolderError*>(&e) ? kExitBadInput : kExitRunStopped;
  }
  return kExitOk;
}

}  // namespace stylet
