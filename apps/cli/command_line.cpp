#include "apps/cli/command_line.hpp"

#include <CLI/CLI.hpp>
#include <iostream>

#include "apps/exit_codes.hpp"

namespace stylet {

struct Subcommand::Parts {
  CLI::App* app = nullptr;
  CLI::Option* last = nullptr;
  int* exit_code = nullptr;
};

struct CommandLine::State {
  CLI::App app;
  bool show_version = false;
  int exit_code = kExitOk;
  explicit State(const std::string& description) : app(description) {}
};

Subcommand& Subcommand::option(const std::string& name, std::string& value, const std::string& doc) {
  parts_->last = parts_->app->add_option(name, value, doc);
  return *this;
}
Subcommand& Subcommand::option(const std::string& name, std::vector<std::string>& values,
                               const std::string& doc) {
  parts_->last = parts_->app->add_option(name, values, doc);
  return *this;
}
Subcommand& Subcommand::option(const std::string& name, int& value, const std::string& doc) {
  parts_->last = parts_->app->add_option(name, value, doc);
  return *this;
}
Subcommand& Subcommand::option(const std::string& name, long& value, const std::string& doc) {
  parts_->last = parts_->app->add_option(name, value, doc);
  return *this;
}
Subcommand& Subcommand::option(const std::string& name, double& value, const std::string& doc) {
  parts_->last = parts_->app->add_option(name, value, doc);
  return *this;
}
Subcommand& Subcommand::option(const std::string& name, std::uint64_t& value, const std::string& doc) {
  parts_->last = parts_->app->add_option(name, value, doc);
  return *this;
}
Subcommand& Subcommand::option(const std::string& name, std::vector<double>& values, int count,
                               const std::string& doc) {
  parts_->last = parts_->app->add_option(name, values, doc)->expected(count);
  return *this;
}
Subcommand& Subcommand::flag(const std::string& name, bool& value, const std::string& doc) {
  parts_->last = parts_->app->add_flag(name, value, doc);
  return *this;
}
Subcommand& Subcommand::required() {
  parts_->last->required();
  return *this;
}
Subcommand& Subcommand::existingFile() {
  parts_->last->check(CLI::ExistingFile);
  return *this;
}
Subcommand& Subcommand::existingDirectory() {
  parts_->last->check(CLI::ExistingDirectory);
  return *this;
}
Subcommand& Subcommand::nonNegative() {
  parts_->last->check(CLI::NonNegativeNumber);
  return *this;
}
Subcommand& Subcommand::range(int minimum, int maximum) {
  parts_->last->check(CLI::Range(minimum, maximum));
  return *this;
}
Subcommand& Subcommand::showDefault() {
  parts_->last->capture_default_str();
  return *this;
}
void Subcommand::runs(std::function<int()> body) {
  int* exit_code = parts_->exit_code;
  parts_->app->callback([body = std::move(body), exit_code] { *exit_code = body(); });
}

Subcommand Subcommand::add(const std::string& name, const std::string& description) {
  auto parts = std::make_shared<Parts>();
  parts->app = parts_->app->add_subcommand(name, description);
  parts->exit_code = parts_->exit_code;
  parts_->app->require_subcommand(1);
  return Subcommand(parts);
}

CommandLine::CommandLine(const std::string& description) : state_(std::make_unique<State>(description)) {
  state_->app.require_subcommand(0, 1);
  state_->app.add_flag("--version", state_->show_version, "Print the version and the git commit, then exit");
}

CommandLine::~CommandLine() = default;

Subcommand CommandLine::add(const std::string& name, const std::string& description) {
  auto parts = std::make_shared<Subcommand::Parts>();
  parts->app = state_->app.add_subcommand(name, description);
  parts->exit_code = &state_->exit_code;
  return Subcommand(parts);
}

int CommandLine::run(int argc, char** argv, const std::string& version_text) {
  CLI::App& app = state_->app;
  try {
    app.parse(argc, argv);  // runs the chosen subcommand's callback
  } catch (const CLI::ParseError& e) {
    // --help is a success; any misuse is bad input (exit 2), not one of CLI11's own codes.
    return app.exit(e) == 0 ? kExitOk : kExitBadInput;
  }
  if (state_->show_version) {
    std::cout << version_text << "\n";
  } else if (app.get_subcommands().empty()) {
    std::cerr << app.help();
    return kExitBadInput;
  }
  return state_->exit_code;
}

}  // namespace stylet
