#include "apps/study/study_folder.hpp"

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "apps/io/sha256.hpp"
#include "common/checked_output.hpp"

namespace stylet {
namespace {

RunFolder claim(const std::filesystem::path& dir) {
  try {
    return RunFolder(dir);
  } catch (const RunFolderError& e) {
    throw StudyFolderError(e.what());
  }
}

std::string fileBytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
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
  return sha256Hex(reinterpret_cast<const std::uint8_t*>(all.data()), all.size());
}

StudyFolder::StudyFolder(const std::filesystem::path& dir, const StudyPlan& plan) : folder_(claim(dir)) {
  const std::string fingerprint = studyFingerprint(plan.study());
  const std::filesystem::path record = path() / "study.json";
  std::error_code ec;
  if (std::filesystem::exists(record, ec)) {
    nlohmann::json earlier;
    try {
      std::ifstream in(record);
      earlier = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
      throw StudyFolderError(record.string() + ": not a study record: " + e.what());
    }
    if (!earlier.is_object() || earlier.value("fingerprint", "") != fingerprint) {
      throw StudyFolderError(path().string() + " holds the results of another study, or of " +
                             plan.study().file.string() +
                             " before it or one of its scenarios changed: give another --out, or remove the "
                             "folder to start again");
    }
    return;
  }
  nlohmann::json out = {{"format", "stylet-study-folder/1"},
                        {"study", plan.study().name},
                        {"study_file", std::filesystem::absolute(plan.study().file).string()},
                        {"fingerprint", fingerprint},
                        {"runs", plan.size()}};
  try {
    CheckedFile file(record);
    file << out.dump(2) << "\n";
    file.close();
    const std::filesystem::path copy = path() / "study.yaml";
    if (!std::filesystem::exists(copy, ec) || !std::filesystem::equivalent(copy, plan.study().file, ec))
      std::filesystem::copy_file(plan.study().file, copy, std::filesystem::copy_options::overwrite_existing);
  } catch (const std::exception& e) {
    throw StudyFolderError(e.what());
  }
}

std::filesystem::path StudyFolder::runDirectory(std::uint64_t index) const {
  return path() / "runs" / padded(index / 1000, 4) / padded(index, 7);
}

}  // namespace stylet
