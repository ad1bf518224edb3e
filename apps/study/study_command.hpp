#pragma once
/// @file
/// `stylet study validate STUDY` and `stylet study run STUDY [-j N] [--out DIR] [--shard I/N]`.

#include <string>

namespace stylet {

struct StudyCommandOptions {
  std::string study_file;
  std::string out_dir;  ///< empty: results/studies/NAME
  int jobs = 0;         ///< 0: one per core
  std::string shard;    ///< "I/N": run shard I (0-based) of N alone; empty: the whole study
};

/// Reads and checks the study without running it; prints what it plans. Exit 0 or 2.
int runStudyValidateCommand(const StudyCommandOptions& options);
/// Checks, then runs the study (apps/study/study_runner.hpp has the exit codes).
int runStudyRunCommand(const StudyCommandOptions& options);

}  // namespace stylet
