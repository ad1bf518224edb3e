#include "apps/calibrate/calibration_command.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "apps/run/gnuplot.hpp"
#include "apps/run/scenario_runner.hpp"
#include "apps/scenario/scenario.hpp"
#include "controller/calibration_fit.hpp"

namespace stylet {
namespace {

constexpr int kExitPlantFailed = 1, kExitBadInput = 2;

struct CalibrationPath {
  int tendon = 0;
  double tension_N = 0.0;
  std::vector<Eigen::Vector3d> points_mm;
};

struct CalibrationSettings {
  std::vector<double> levels_N;
  std::vector<int> tendons;
  double insertion_mm = 150, speed_mm_per_s = 20, spacing_mm = 5, skip_depth_mm = 0;
  double fit_max_tension_N = INFINITY, linearity_tolerance = 0.05;
};

CalibrationSettings readSettings(const YAML::Node& c) {
  CalibrationSettings s;
  for (const auto& v : c["tension_levels_N"]) s.levels_N.push_back(v.as<double>());
  for (const auto& v : c["tendons"]) {
    const double number = v.as<double>();
    const int tendon = static_cast<int>(std::lround(number)) - 1;
    if (number != tendon + 1.0 || std::find(s.tendons.begin(), s.tendons.end(), tendon) != s.tendons.end())
      throw std::invalid_argument("calibration.tendons: expected distinct whole numbers 1, 2 or 3");
    s.tendons.push_back(tendon);
  }
  s.insertion_mm = c["insertion_mm"].as<double>();
  s.speed_mm_per_s = c["insertion_speed_mm_per_s"].as<double>();
  s.spacing_mm = c["sample_spacing_mm"].as<double>();
  s.skip_depth_mm = c["skip_depth_mm"].as<double>();
  s.fit_max_tension_N = c["fit_max_tension_N"].as<double>();
  s.linearity_tolerance = c["linearity_tolerance"].as<double>();
  return s;
}

// One planar insertion per tendon and level, the tip sampled every spacing_mm of stage travel.
std::vector<CalibrationPath> runInsertions(PlantDriver& plant, const CalibrationSettings& s) {
  const bool show_progress = isatty(fileno(stderr)) != 0;  // a log file gets no carriage-return updates
  std::vector<CalibrationPath> paths;
  if (!plant.capabilities().can_reset)
    throw std::runtime_error(
        "calibration insertions need a plant that resets itself between them; record the "
        "paths on the bench and give them with --trajectories");
  startPlant(plant);
  const double dt = s.spacing_mm / s.speed_mm_per_s;
  const int samples = static_cast<int>(std::floor(s.insertion_mm / s.spacing_mm + 1e-9));
  for (int tendon : s.tendons) {
    for (double level : s.levels_N) {
      if (show_progress) std::fprintf(stderr, "\rcalibrating: tendon %d at %.2f N   ", tendon + 1, level);
      plant.reset();
      Command command;
      command.virtual_input(0) = s.speed_mm_per_s;
      command.tendon_tensions_N(tendon) = level;
      CalibrationPath path{tendon, level, {}};
      for (int k = 0; k <= samples; ++k) {
        if (k * s.spacing_mm >= s.skip_depth_mm - 1e-9)
          path.points_mm.push_back(plant.readMeasurement().tip_position_mm);
        if (k == samples) break;
        plant.writeCommand(command);
        plant.advance(dt);
      }
      plant.release();  // a failure here throws: the caller reports it
      paths.push_back(std::move(path));
    }
  }
  if (show_progress) std::fprintf(stderr, "\n");
  return paths;
}

// Rows tendon,tension_N,x_mm,y_mm,z_mm (tendon 1-3, as printed), one path per (tendon, tension).
std::vector<CalibrationPath> readPathsCsv(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file + ": cannot open trajectories file");
  std::string line;
  std::getline(in, line);
  if (line.rfind("tendon,tension_N,x_mm,y_mm,z_mm", 0) != 0)
    throw std::runtime_error(file + ":1: expected the header tendon,tension_N,x_mm,y_mm,z_mm");
  std::map<std::pair<int, double>, CalibrationPath> by_key;
  std::vector<std::pair<int, double>> order;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    std::stringstream row(line);
    double values[5];
    char comma = ',';
    bool ok = true;
    for (int i = 0; i < 5 && ok; ++i)
      ok = static_cast<bool>(row >> values[i]) && (i == 4 || (row >> comma && comma == ','));
    if (!ok || !std::isfinite(values[1]) || !std::isfinite(values[2]) || !std::isfinite(values[3]) ||
        !std::isfinite(values[4]))
      throw std::runtime_error(file + ":" + std::to_string(number) + ": expected 5 finite numbers");
    const int tendon = static_cast<int>(values[0]) - 1;
    if (tendon < 0 || tendon > 2 || values[0] != tendon + 1)
      throw std::runtime_error(file + ":" + std::to_string(number) + ": tendon must be 1, 2 or 3");
    if (values[1] <= 0)
      throw std::runtime_error(file + ":" + std::to_string(number) + ": tension must be > 0 N");
    const auto key = std::make_pair(tendon, values[1]);
    if (!by_key.count(key)) order.push_back(key), by_key[key] = {tendon, values[1], {}};
    by_key[key].points_mm.emplace_back(values[2], values[3], values[4]);
  }
  std::vector<CalibrationPath> paths;
  for (const auto& key : order) paths.push_back(by_key[key]);
  if (paths.empty()) throw std::runtime_error(file + ": no rows");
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
};

}  // namespace

int runCalibrateCommand(const CalibrateOptions& options) {
  Scenario scenario;
  try {
    scenario = loadScenario(options.scenario_file, options.overrides);
  } catch (const ScenarioError& e) {
    for (const auto& problem : e.problems()) std::cerr << "error: " << problem << "\n";
    return kExitBadInput;
  }
  if (scenario.mode != "calibration") {
    std::cerr << "error: " << scenario.source_file << ": mode: expected calibration for `stylet calibrate`\n";
    return kExitBadInput;
  }
  CalibrationSettings settings;
  try {
    settings = readSettings(scenario.resolved["calibration"]);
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
      source = std::filesystem::path(plant.file).filename().string();
      try {
        paths = runInsertions(*plant.plant, settings);
      } catch (const std::exception& e) {
        std::cerr << "error: " << scenario.name << ": the plant failed: " << e.what() << " ("
                  << releaseAndDescribe(*plant.plant) << ")\n";
        return kExitPlantFailed;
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

  const std::filesystem::path dir(options.out_dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "scenario.resolved.yaml")
      << "# " << scenario.source_file << " with every default filled in\n"
      << emitYaml(scenario.resolved);
  {
    std::ofstream csv(dir / "paths.csv");
    csv << "tendon,tension_N,x_mm,y_mm,z_mm\n";
    csv.precision(10);
    for (const auto& path : paths)
      for (const auto& p : path.points_mm)
        csv << path.tendon + 1 << ',' << path.tension_N << ',' << p.x() << ',' << p.y() << ',' << p.z()
            << '\n';
  }
  std::ofstream fits(dir / "curvature_fits.csv");
  fits << "tendon,tension_N,curvature_per_mm,fitted_per_mm,relative_deviation,circle_rms_mm,in_fit\n";
  fits.precision(10);
  double c_sum = 0.0;
  std::printf("%-7s %14s %8s %16s  %s\n", "tendon", "c_1/(mm N)", "R^2", "linear_up_to_N",
              "levels (tension N: curvature 1/mm, deviation)");
  for (const auto& r : results) {
    c_sum += r.fit.slope;
    std::string levels;
    for (const auto& level : r.levels) {
      const double fitted = r.fit.slope * level.tension_N;
      const double deviation = fitted != 0 ? (level.curvature_per_mm - fitted) / fitted : 0.0;
      fits << r.tendon + 1 << ',' << level.tension_N << ',' << level.curvature_per_mm << ',' << fitted << ','
           << deviation << ',' << level.rms_mm << ',' << int(level.in_fit) << '\n';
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
  std::ofstream yaml(dir / "calibration.yaml");
  yaml.precision(8);
  yaml << "# written by stylet calibrate from " << source << " (scenario " << scenario.source_file << ")\n"
       << "format: stylet-calibration/1\ntendons:\n";
  for (int tendon = 0; tendon < 3; ++tendon) {
    const auto found =
        std::find_if(results.begin(), results.end(), [&](auto& r) { return r.tendon == tendon; });
    if (found == results.end()) {
      yaml << "  - curvature_per_tension_per_mm_N: " << c_sum / static_cast<double>(results.size())
           << "  # not calibrated: mean of the others\n";
      std::cerr << "note: tendon " << tendon + 1
                << " was not calibrated; the file gives it the others' mean c\n";
    } else {
      yaml << "  - curvature_per_tension_per_mm_N: " << found->fit.slope << "  # R^2 " << found->fit.r_squared
           << ", linear up to " << found->linear_up_to_N << " N\n";
    }
  }
  yaml.close();

  std::ofstream gp(dir / "calibration.gp");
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
  gp.close();
  const std::string problem = runGnuplot(dir, "calibration.gp");
  if (!problem.empty()) std::cerr << "warning: no plot: " << problem << "\n";
  std::cerr << "calibration file: " << (dir / "calibration.yaml").string() << "\n";
  return 0;
}

}  // namespace stylet
