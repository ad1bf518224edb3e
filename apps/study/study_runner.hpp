#pragma once
/// @file
/// `stylet study run`: every planned run as its own `stylet run` process (a crashing plugin or a hung run
/// costs that run alone), up to `jobs` at once, each killed after the study's run_timeout_s. A run whose
/// folder already says finished is skipped (a study resumes where it was stopped), and so is a run another
/// host of the same study is running (RunClaim). Each run's row goes into
/// its folder and is appended to runs.csv as it ends; at the end runs.csv is rewritten in run order, so the
/// table is the same whatever -j, order or interruptions came before.

#include <cstdint>
#include <filesystem>

#include "apps/study/study_plan.hpp"

namespace stylet {

struct StudyRunOptions {
  std::filesystem::path out_dir;
  int jobs = 0;                          ///< 0: one per core
  std::filesystem::path stylet_program;  ///< the command each run is; empty: this executable
  bool progress_bar = false;             ///< a bar on standard error redrawn in place (a terminal)
  /// This host runs shard `shard_index` of `shard_count` (shardRange): it shares the folder with the other
  /// shards' hosts, streams its rows into shards/shard-I-of-N.csv, and merges every row there is into
  /// runs.csv at its end. 0 of 1: the whole study, the folder held alone.
  std::uint64_t shard_index = 0, shard_count = 1;
};

/// Runs the study; returns the exit code: 0 every run ended with a summary of its own (finished, stopped or
/// failed are results), 1 a run crashed, timed out or refused its scenario, 2 bad input, 130/143 interrupted.
int runStudy(const StudyPlan& plan, const StudyRunOptions& options);

/// The header of runs.csv: run, scenario, sample, replicate, seed, each factor's key, state, success, each
/// metric, reason.
std::string runsTableHeader(const StudyDefinition& study);

}  // namespace stylet
