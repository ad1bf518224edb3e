#include "apps/run/run_command.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>

#include "apps/command/scenario_batch.hpp"
#include "apps/exit_codes.hpp"
#include "apps/io/interruption.hpp"
#include "apps/run/scenario_runner.hpp"

namespace stylet {
namespace {

std::string formatMm(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.4f", v);
  return buffer;
}

const char* statusWord(const std::string& state) {
  return state == "finished"  ? "ok"
         : state == "stopped" ? "STOPPED"
         : state == "failed"  ? "FAILED"
                              : "INTERRUPTED";
}

}  // namespace

int runRunCommand(const RunOptions& options) {
  std::vector<Scenario> scenarios;
  // Plugins are loaded (and configured) before any folder is claimed: a bad plugin is bad input.
  if (!prepareScenarioBatch({options.scenario_files, options.overrides, "run", {"closed_loop", "open_loop"}},
                            scenarios))
    return kExitBadInput;
  std::vector<LoadedPlugins> plugins;
  std::vector<RunFolder> folders;
  if (!loadEachScenario(scenarios, [&](const Scenario& s) { plugins.push_back(loadScenarioPlugins(s)); }) ||
      !claimRunFolders(scenarios, options.out_dir, folders))
    return kExitBadInput;
  int exit_code = kExitOk;
  int name_width = 28;  // wide enough for the longest name, so the columns line up
  for (const auto& s : scenarios) name_width = std::max(name_width, static_cast<int>(s.name.size()));
  std::printf("%-*s %12s %10s %12s %10s %10s %9s  %s\n", name_width, "scenario", "final_err_mm", "paper",
              "max_err_mm", "paper", "solve_us", "tension_N", "status");
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const Scenario& s = scenarios[i];
    if (interruptionRequested()) break;
    RunReport r;
    try {
      r = runScenario(s, plugins[i], folders[i], true);
    } catch (const std::exception& e) {
      std::cerr << "error: " << s.name << ": " << e.what() << "\n";
      return interruptionRequested() ? interruptionExitCode() : kExitRunStopped;
    }
    const auto& st = r.statistics;
    // Open-loop runs have no reference, so no error to show.
    std::printf("%-*s %12s %10s %12s %10s %10.1f %9.3f  %s\n", name_width, s.name.c_str(),
                s.openLoop() ? "-" : formatMm(st.final_error_mm).c_str(),
                s.paper_final_error_mm ? formatMm(*s.paper_final_error_mm).c_str() : "-",
                s.openLoop() ? "-" : formatMm(st.max_error_mm).c_str(),
                s.paper_max_error_mm ? formatMm(*s.paper_max_error_mm).c_str() : "-", r.median_solve_us,
                st.max_tension_N, statusWord(r.state));
    std::fflush(stdout);
    if (r.state == "stopped" || r.state == "interrupted") {
      std::cerr << (r.state == "stopped" ? "stopped safely: " : "interrupted: ") << s.name << ": " << r.reason
                << " (" << r.outcome.safeStateText() << ")\n";
    } else if (r.state == "failed") {
      std::cerr << "failed: " << s.name << ": " << r.reason << "\n";
    }
    if (r.state != "finished" && exit_code == kExitOk) exit_code = kExitRunStopped;
    if (!r.plot_problem.empty())
      std::cerr << "warning: " << s.name << ": no plots: " << r.plot_problem << "\n";
    if (!r.video_problem.empty())
      std::cerr << "warning: " << s.name << ": no video: " << r.video_problem << "\n";
  }
  std::cerr << "results in " << options.out_dir << "\n";
  return interruptionRequested() ? interruptionExitCode() : exit_code;
}

}  // namespace stylet
