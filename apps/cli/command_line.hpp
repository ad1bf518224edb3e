#pragma once
/// @file
/// The command line of `stylet`, with CLI11 behind it (command_line.cpp is the only file that includes it: it
/// is slow to compile). A subcommand declares its arguments on a Subcommand and says what it runs.
///
///     Subcommand run = cli.add("run", "Run scenarios headless");
///     run.option("scenarios", options->files, "Scenario YAML files").required().existingFile();
///     run.runs([options] { return runRunCommand(*options); });
///
/// Names without a leading dash are positional. A modifier applies to the argument declared last.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace stylet {

class Subcommand {
 public:
  Subcommand& option(const std::string& name, std::string& value, const std::string& doc);
  Subcommand& option(const std::string& name, std::vector<std::string>& values, const std::string& doc);
  Subcommand& option(const std::string& name, int& value, const std::string& doc);
  Subcommand& option(const std::string& name, long& value, const std::string& doc);
  Subcommand& option(const std::string& name, double& value, const std::string& doc);
  Subcommand& option(const std::string& name, std::uint64_t& value, const std::string& doc);
  /// Exactly `count` numbers.
  Subcommand& option(const std::string& name, std::vector<double>& values, int count, const std::string& doc);
  Subcommand& flag(const std::string& name, bool& value, const std::string& doc);

  Subcommand& required();
  Subcommand& existingFile();
  Subcommand& existingDirectory();
  Subcommand& nonNegative();
  Subcommand& range(int minimum, int maximum);
  /// --help shows the value the option starts with.
  Subcommand& showDefault();

  /// What the subcommand runs when it is chosen; its return value is the exit code.
  void runs(std::function<int()> body);
  /// A subcommand of this one (`stylet study run`); a command with subcommands needs one of them.
  Subcommand add(const std::string& name, const std::string& description);

 private:
  friend class CommandLine;
  struct Parts;
  explicit Subcommand(std::shared_ptr<Parts> parts) : parts_(std::move(parts)) {}
  std::shared_ptr<Parts> parts_;
};

class CommandLine {
 public:
  explicit CommandLine(const std::string& description);
  ~CommandLine();
  CommandLine(const CommandLine&) = delete;
  CommandLine& operator=(const CommandLine&) = delete;

  Subcommand add(const std::string& name, const std::string& description);

  /// Parses the arguments and runs the chosen subcommand; `--version` prints version_text. Returns the exit
  /// code: the subcommand's, 0 for --help, 2 for a misuse or no subcommand.
  int run(int argc, char** argv, const std::string& version_text);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace stylet
