#pragma once
/// @file
/// The folder a study writes: study.json (what study it holds: the fingerprint of the study file and of its
/// scenario files, and the run count), runs/ with one folder per run in shards of 1000 (a 10^5-run study does
/// not make one folder of 10^5 entries), runs.csv. A second host on the same folder is refused, and so is a
/// folder that holds another study (or this one after its file or a scenario changed).

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "apps/io/run_folder.hpp"
#include "apps/study/study_plan.hpp"

namespace stylet {

class StudyFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// SHA-256 over the study file's bytes and each scenario file's, in order.
std::string studyFingerprint(const StudyDefinition& study);

class StudyFolder final {
 public:
  /// Claims `dir` for `plan`. Throws StudyFolderError.
  StudyFolder(const std::filesystem::path& dir, const StudyPlan& plan);

  const std::filesystem::path& path() const { return folder_.path(); }
  /// runs/SSSS/RRRRRRR: the shard is index / 1000.
  std::filesystem::path runDirectory(std::uint64_t index) const;
  std::filesystem::path runsTable() const { return path() / "runs.csv"; }

 private:
  RunFolder folder_;
};

/// The file in each run folder that holds the run's runs.csv row (written by the study host).
constexpr const char* kStudyRowFileName = "study_row.csv";
/// The log of the run's process (its standard output and error).
constexpr const char* kStudyRunLogFileName = "study_run.log";

}  // namespace stylet
