#pragma once
/// @file
/// What the end-to-end tests of the `stylet` command share: running it (or a shell line) and reading a run.

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace stylet::test {

struct Result {
  int exit_code;
  std::string output;  ///< stdout and stderr
};

/// Runs a line in the test's own shell (not stylet's) and collects its output.
inline Result shell(const std::string& command) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  std::string output;
  char buffer[4096];
  while (std::fgets(buffer, sizeof(buffer), pipe)) output += buffer;
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

inline Result runStylet(const std::string& arguments) {
  return shell(std::string(STYLET_BINARY) + " " + arguments);
}

/// `stylet ARGS` killed after `seconds`: a hang shows as exit 137 instead of a test that never ends.
inline Result runStyletWithin(const std::string& arguments, int seconds) {
  return shell("timeout -s KILL " + std::to_string(seconds) + " " + std::string(STYLET_BINARY) + " " +
               arguments);
}

/// A file's bytes.
inline std::string fileText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// An empty folder below the temporary folder (created when create is true).
inline std::filesystem::path freshDir(const std::string& name, bool create = false) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("stylet_cli_test_" + name);
  std::filesystem::remove_all(dir);
  if (create) std::filesystem::create_directories(dir);
  return dir;
}

inline nlohmann::json summary(const std::filesystem::path& dir) {
  return nlohmann::json::parse(std::ifstream(dir / "summary.json"));
}

}  // namespace stylet::test
