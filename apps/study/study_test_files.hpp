#pragma once
/// @file
/// Study files for the study unit tests: written into a fresh temporary folder beside an empty scenario file.

#include <filesystem>
#include <fstream>
#include <string>

namespace stylet::testing {

inline std::filesystem::path writeStudy(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / ("stylet_study_test_" + name);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "base.yaml") << "reference: {type: fixed, target_mm: [0, 0, 10]}\n";
  const auto file = dir / (name + ".yaml");
  std::ofstream(file) << text;
  return file;
}

}  // namespace stylet::testing
