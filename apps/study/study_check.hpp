#pragma once
/// @file
/// The checks of a study that need its scenarios: every base scenario loads with the study's overrides, and
/// with every value each factor can take (each grid value and choice; for a distribution, the smallest and
/// the largest value its samples draw — key ranges are intervals, so the extremes stand for every draw), and
/// no scenario drives hardware. The studies it uses are checked the same way.

#include <optional>
#include <string>
#include <vector>

#include "apps/study/study_plan.hpp"

namespace stylet {

/// Every problem found, each "file:line: what"; empty when the study can run.
std::vector<std::string> checkStudyScenarios(const StudyPlan& plan);

/// The subcommand that runs the study's scenario `scenario`: `calibrate` for a calibration scenario (its
/// summary.json gives the fit), `run` otherwise. Throws ScenarioError.
std::string studyScenarioCommand(const StudyPlan& plan, std::size_t scenario);

/// The study file read, planned and checked, or nothing (each problem printed on standard error).
std::optional<StudyPlan> checkedStudyPlan(const std::string& study_file);

}  // namespace stylet
