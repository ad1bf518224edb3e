#include "apps/study/study_command.hpp"

#include <unistd.h>

#include <iostream>
#include <optional>

#include "apps/exit_codes.hpp"
#include "apps/study/study_check.hpp"
#include "apps/study/study_runner.hpp"

namespace stylet {
namespace {

// The study read, planned and checked, or nothing (the problems printed).
std::optional<StudyPlan> checkedPlan(const std::string& file) {
  try {
    StudyPlan plan(readStudyFile(file));
    const std::vector<std::string> problems = checkStudyScenarios(plan);
    if (problems.empty()) return plan;
    for (const auto& p : problems) std::cerr << "error: " << p << "\n";
  } catch (const StudyFileError& e) {
    std::cerr << "error: " << e.what() << "\n";
  }
  return std::nullopt;
}

}  // namespace

int runStudyValidateCommand(const StudyCommandOptions& options) {
  const std::optional<StudyPlan> plan = checkedPlan(options.study_file);
  if (!plan) return kExitBadInput;
  const StudyDefinition& s = plan->study();
  std::cout << "study " << s.name << ": " << plan->size() << " runs = " << s.scenarios.size()
            << " scenario(s) x " << s.gridCombinations() << " grid combination(s) x " << s.samples
            << " sample(s) x " << s.replicates
            << " replicate(s); every scenario loads with every factor's values\n";
  return kExitOk;
}

int runStudyRunCommand(const StudyCommandOptions& options) {
  const std::optional<StudyPlan> plan = checkedPlan(options.study_file);
  if (!plan) return kExitBadInput;
  StudyRunOptions run;
  run.out_dir = options.out_dir.empty() ? "results/studies/" + plan->study().name : options.out_dir;
  run.jobs = options.jobs;
  run.progress_bar = isatty(STDERR_FILENO) == 1;
  return runStudy(*plan, run);
}

}  // namespace stylet
