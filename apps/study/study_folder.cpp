#include "apps/study/study_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "apps/io/sha256.hpp"
#include "apps/study/runs_table.hpp"
#include "common/checked_output.hpp"
#include "common/regular_input_file.hpp"

namespace stylet {
namespace {

constexpr const char* kRunClaimFileName = ".stylet-study-claim.lock";

RunFolder claim(const std::filesystem::path& dir, FolderClaim how) {
  try {
    return RunFolder(dir, how);
  } catch (const RunFolderError& e) {
    throw StudyFolderError(e.what());
  }
}

std::string fileBytes(const std::filesystem::path& file) {
  std::ifstream in = openRegularInputFile(file, std::ios::binary);
  if (!in) throw StudyFolderError(file.string() + ": cannot be read");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

std::string padded(std::uint64_t value, std::size_t width) {
  std::string text = std::to_string(value);
  return std::string(width > text.size() ? width - text.size() : 0, '0') + text;
}

}  // namespace

std::string studyFingerprint(const StudyDefinition& study) {
  std::string all = fileBytes(study.file);
  for (const auto& scenario : study.scenarios) {
    all += '\0' + scenario.string() + '\0';
    all += fileBytes(scenario);
  }
  for (const UsedStudy& u : study.uses) all += '\0' + u.name + '\0' + studyFingerprint(*u.study);
  for (const auto& file : study.variable_files) all += '\0' + file.string() + '\0' + fileBytes(file);
  return sha256Hex(reinterpret_cast<const std::uint8_t*>(all.data()), all.size());
}

std::size_t rowStateColumn(const StudyDefinition& study) { return 5 + study.factorKeys().size(); }

// Absolute: each run's process works in its own folder, where a path relative to the host's would point
// elsewhere.
StudyFolder::StudyFolder(const std::filesystem::path& dir, const StudyPlan& plan, FolderClaim how)
    : folder_(claim(std::filesystem::absolute(dir), how)) {
  const std::string fingerprint = studyFingerprint(plan.study());
  const std::filesystem::path record = path() / "study.json";
  // Written whole under another name, then linked into place: of the shards that start at once, one
  // creates the record and the others find it complete.
  std::error_code ec;
  if (!std::filesystem::exists(record, ec)) {
    nlohmann::json out = {{"format", "stylet-study-folder/1"},
                          {"study", plan.study().name},
                          {"study_file", std::filesystem::absolute(plan.study().file).string()},
                          {"fingerprint", fingerprint},
                          {"runs", plan.size()},
                          {"state_column", rowStateColumn(plan.study())}};
    if (!plan.study().convergence_metrics.empty()) {
      nlohmann::json refinements = nlohmann::json::array();
      for (const StudyFactor& f : plan.study().factors) {
        if (!f.refinement) continue;
        refinements.push_back({{"keys", f.keys},
                               {"first_level", f.levels.front()},
                               {"ratio", f.refinement->ratio},
                               {"group", f.refinement->group}});
      }
      out["refinements"] = refinements;
      out["convergence_metrics"] = plan.study().convergence_metrics;
    }
    for (const StudyFactor& f : plan.study().factors) {
      if (f.keys.size() == 1 && f.keys[0] == plan.study().paired_factor)
        out["paired"] = {{"column", f.keys[0]}, {"levels", {f.levels[0][0], f.levels[1][0]}}};
    }
    const std::filesystem::path temporary =
        path() / ("study.json." + std::to_string(static_cast<long>(getpid())) + ".tmp");
    try {
      CheckedFile file(temporary);
      file << out.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
      file.close();
      const std::filesystem::path copy = temporary.string() + ".yaml";
      std::filesystem::copy_file(plan.study().file, copy, std::filesystem::copy_options::overwrite_existing);
      std::filesystem::rename(copy, path() / "study.yaml");
    } catch (const std::exception& e) {
      throw StudyFolderError(e.what());
    }
    const bool linked = link(temporary.c_str(), record.c_str()) == 0;
    const int error = errno;
    std::filesystem::remove(temporary, ec);
    if (!linked && error != EEXIST)
      throw StudyFolderError(record.string() + ": cannot be written: " + std::strerror(error));
    if (linked) return;
  }
  if (readStudyRecord(path()).fingerprint != fingerprint) {
    throw StudyFolderError(path().string() + " holds the results of another study, or of " +
                           plan.study().file.string() +
                           " before it or one of its scenarios changed: give another --out, or remove the "
                           "folder to start again");
  }
}

std::filesystem::path StudyFolder::runDirectory(std::uint64_t index) const {
  return studyRunDirectory(path(), index);
}

std::filesystem::path studyRunDirectory(const std::filesystem::path& study_dir, std::uint64_t index) {
  return study_dir / "runs" / padded(index / 1000, 4) / padded(index, 7);
}

StudyRecord readStudyRecord(const std::filesystem::path& study_dir) {
  const std::filesystem::path file = study_dir / "study.json";
  nlohmann::json json;
  try {
    std::ifstream in = openRegularInputFile(file);
    if (!in) throw StudyFolderError(file.string() + ": cannot be read (not a study folder?)");
    json = nlohmann::json::parse(in);
    if (!json.is_object() || json.value("format", "") != "stylet-study-folder/1")
      throw StudyFolderError(file.string() + ": not a study record (format: stylet-study-folder/1)");
    StudyRecord record;
    record.study = json.at("study").get<std::string>();
    record.study_file = json.at("study_file").get<std::string>();
    record.fingerprint = json.at("fingerprint").get<std::string>();
    // A count read before anything is walked: an integer no larger than any study may hold (a number past
    // 2^64 reads as a float and would wrap to a small count, a huge one would walk for hours).
    const nlohmann::json& runs = json.at("runs");
    if (!runs.is_number_unsigned() || runs.get<std::uint64_t>() > kMaxStudyRuns)
      throw StudyFolderError(file.string() + ": runs: expected a whole number of runs from 0 to " +
                             std::to_string(kMaxStudyRuns) + ", not " + runs.dump().substr(0, 40));
    record.runs = runs.get<std::uint64_t>();
    record.state_column = json.value("state_column", std::size_t{0});  // 0: written before 0.11
    for (const auto& r : json.value("refinements", nlohmann::json::array())) {
      record.refinements.push_back({r.at("keys").get<std::vector<std::string>>(),
                                    r.at("first_level").get<std::vector<std::string>>(),
                                    r.at("ratio").get<double>(), r.at("group").get<std::string>()});
    }
    record.convergence_metrics = json.value("convergence_metrics", std::vector<std::string>{});
    if (json.contains("paired")) {
      record.paired_column = json["paired"].at("column").get<std::string>();
      record.paired_levels = json["paired"].at("levels").get<std::vector<std::string>>();
    }
    return record;
  } catch (const nlohmann::json::exception& e) {
    throw StudyFolderError(file.string() + ": not a study record: " + e.what());
  }
}

std::optional<std::string> readRunRow(const std::filesystem::path& run_dir) {
  std::ifstream in = openRegularInputFile(run_dir / kStudyRowFileName);
  std::string row;
  if (!in || !std::getline(in, row) || row.empty()) return std::nullopt;
  return row;
}

std::string rowState(const std::string& row, std::size_t state_column) {
  const auto records = parseCsv(row);
  if (records.size() != 1 || records[0].size() <= state_column) return {};
  return records[0][state_column];
}

bool isRunResultState(const std::string& state) {
  return state == "finished" || state == "stopped" || state == "failed";
}

RunClaim::RunClaim(const std::filesystem::path& run_dir) {
  fd_ = open((run_dir / kRunClaimFileName).c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw StudyFolderError((run_dir / kRunClaimFileName).string() +
                           ": cannot be written: " + std::strerror(errno));
  if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    close(fd_);
    fd_ = -1;
  }
}

RunClaim::~RunClaim() {
  if (fd_ >= 0) close(fd_);
}

RunClaim::RunClaim(RunClaim&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }

bool runIsClaimed(const std::filesystem::path& run_dir) {
  const int fd = open((run_dir / kRunClaimFileName).c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool claimed = flock(fd, LOCK_EX | LOCK_NB) != 0;
  close(fd);
  return claimed;
}

}  // namespace stylet
