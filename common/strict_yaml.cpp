#include "common/strict_yaml.hpp"

#include <yaml-cpp/eventhandler.h>

#include <filesystem>
#include <fstream>
#include <map>

namespace stylet {
namespace {

std::string at(const std::string& file, const YAML::Mark& mark) {
  if (mark.line < 0) return file;
  return file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

// No scenario or calibration file nests this deep; an alias that refers to its own anchor makes the tree
// endless, and every later walk over it would never return.
constexpr int kMaxDepth = 64;

void findDuplicateKeys(const YAML::Node& node, const std::string& path, const std::string& file,
                       std::vector<std::string>& problems, int depth = 0) {
  if (depth > kMaxDepth) {
    problems.push_back(at(file, node.Mark()) + ": " + path.substr(0, 200) + ": nested deeper than " +
                       std::to_string(kMaxDepth) + " levels (an alias that contains itself?)");
    throw StrictYamlError(problems);
  }
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i)
      findDuplicateKeys(node[i], path + "[" + std::to_string(i) + "]", file, problems, depth + 1);
    return;
  }
  if (!node.IsMap()) return;
  std::map<std::string, int> first_line;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : "(complex key)";
    const std::string child = path.empty() ? key : path + "." + key;
    const auto [seen, inserted] = first_line.emplace(key, it->first.Mark().line + 1);
    if (!inserted) {
      problems.push_back(at(file, it->first.Mark()) + ": " + child + ": duplicate key (first given on line " +
                         std::to_string(seen->second) + ")");
    }
    findDuplicateKeys(it->second, child, file, problems, depth + 1);
  }
}

// Counts documents without building them, and stops after the second: yaml-cpp 0.7's LoadAll loops forever
// on some malformed input (upstream issue 1040, fixed after 0.7), so it is not used.
class DocumentCounter final : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ == 2) second_ = mark;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
  }
  void OnMapEnd() override {}
  int documents() const { return documents_; }
  const YAML::Mark& secondStart() const { return second_; }

 private:
  int documents_ = 0;
  YAML::Mark second_ = YAML::Mark::null_mark();
};

}  // namespace

StrictYamlError::StrictYamlError(std::vector<std::string> problems)
    : std::runtime_error([&] {
        std::string text;
        for (const auto& p : problems) text += (text.empty() ? "" : "\n") + p;
        return text;
      }()),
      problems_(std::move(problems)) {}

YAML::Node loadStrictYamlFile(const std::string& file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw StrictYamlError({file + ": no such file"});
  if (!std::filesystem::is_regular_file(file, ec)) throw StrictYamlError({file + ": not a regular file"});
  std::ifstream in(file);
  if (!in) throw StrictYamlError({file + ": cannot open"});
  DocumentCounter counter;
  YAML::Node root;
  try {
    YAML::Parser parser(in);
    while (counter.documents() < 2 && parser.HandleNextDocument(counter)) {
    }
    root = YAML::LoadFile(file);
  } catch (const YAML::ParserException& e) {
    throw StrictYamlError({at(file, e.mark) + ": not valid YAML: " + e.msg});
  }
  std::vector<std::string> problems;
  if (counter.documents() > 1)
    problems.push_back(at(file, counter.secondStart()) + ": a second YAML document; the file must hold one");
  findDuplicateKeys(root, "", file, problems);
  if (!problems.empty()) throw StrictYamlError(problems);
  return root;
}

}  // namespace stylet
