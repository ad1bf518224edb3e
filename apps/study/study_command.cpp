#include "apps/study/study_command.hpp"

#include <unistd.h>

#include <iostream>
#include <optional>
#include <tuple>
#include <utility>

#include "apps/exit_codes.hpp"
#include "apps/study/study_check.hpp"
#include "apps/study/study_runner.hpp"

namespace stylet {

int runStudyValidateCommand(const StudyCommandOptions& options) {
  const std::optional<StudyPlan> plan = checkedStudyPlan(options.study_file);
  if (!plan) return kExitBadInput;
  const StudyDefinition& s = plan->study();
  std::cout << "study " << s.name << ": " << plan->size() << " runs = " << s.scenarios.size()
            << " scenario(s) x " << s.gridCombinations() << " grid combination(s) x " << s.samples
            << " sample(s) x " << s.replicates
            << " replicate(s); every scenario loads with every factor's values\n";
  return kExitOk;
}

namespace {

// "I/N" as two numbers, or nothing.
std::optional<std::pair<std::uint64_t, std::uint64_t>> parseShard(const std::string& text) {
  const std::size_t slash = text.find('/');
  const auto number = [](const std::string& digits) -> std::optional<std::uint64_t> {
    if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos)
      return std::nullopt;
    return std::stoull(digits);
  };
  if (slash == std::string::npos) return std::nullopt;
  const auto index = number(text.substr(0, slash)), count = number(text.substr(slash + 1));
  if (!index || !count) return std::nullopt;
  return std::make_pair(*index, *count);
}

}  // namespace

int runStudyRunCommand(const StudyCommandOptions& options) {
  std::optional<std::pair<std::uint64_t, std::uint64_t>> shard;
  if (!options.shard.empty() && !(shard = parseShard(options.shard))) {
    std::cerr << "error: --shard " << options.shard << ": expected I/N, shard I (from 0) of N, e.g. 3/10\n";
    return kExitBadInput;
  }
  const std::optional<StudyPlan> plan = checkedStudyPlan(options.study_file);
  if (!plan) return kExitBadInput;
  StudyRunOptions run;
  run.out_dir = options.out_dir.empty() ? "results/studies/" + plan->study().name : options.out_dir;
  run.jobs = options.jobs;
  run.progress_bar = isatty(STDERR_FILENO) == 1;
  if (shard) std::tie(run.shard_index, run.shard_count) = *shard;
  return runStudy(*plan, run);
}

}  // namespace stylet
