#include "common/strict_yaml.hpp"

#include <yaml-cpp/eventhandler.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <utility>

namespace stylet {
namespace {

std::string at(const std::string& file, const YAML::Mark& mark) {
  if (mark.line < 0) return file;
  return file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

// No scenario or calibration file nests this deep.
constexpr int kMaxDepth = 64;

// The walk over the loaded tree. The event pass has already refused endless trees (an alias inside its own
// anchor) and trees past kMaxExpandedYamlNodes; the depth limit and the visit budget are a second guard, so
// that no miscount can make this walk the slow part.
struct TreeWalk {
  const std::string& file;
  std::vector<std::string>& problems;
  std::uint64_t visited = 0;
};

[[noreturn]] void refuseTree(TreeWalk& walk, const YAML::Node& node, const std::string& path,
                             const std::string& what) {
  walk.problems.push_back(at(walk.file, node.Mark()) + ": " + path.substr(0, 200) + ": " + what);
  throw StrictYamlError(walk.problems);
}

void findDuplicateKeys(const YAML::Node& node, const std::string& path, TreeWalk& walk, int depth = 0) {
  if (depth > kMaxDepth)
    refuseTree(walk, node, path, "nested deeper than " + std::to_string(kMaxDepth) + " levels");
  if (++walk.visited > kMaxExpandedYamlNodes)
    refuseTree(walk, node, path,
               "more than " + std::to_string(kMaxExpandedYamlNodes) + " nodes once its aliases are expanded");
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i)
      findDuplicateKeys(node[i], path + "[" + std::to_string(i) + "]", walk, depth + 1);
    return;
  }
  if (!node.IsMap()) return;
  std::map<std::string, int> first_line;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : "(complex key)";
    const std::string child = path.empty() ? key : path + "." + key;
    const auto [seen, inserted] = first_line.emplace(key, it->first.Mark().line + 1);
    if (!inserted) {
      walk.problems.push_back(at(walk.file, it->first.Mark()) + ": " + child +
                              ": duplicate key (first given on line " + std::to_string(seen->second) + ")");
    }
    findDuplicateKeys(it->second, child, walk, depth + 1);
  }
}

// Counts documents without building them, and stops after the second: yaml-cpp 0.7's LoadAll loops forever
// on some malformed input (upstream issue 1040, fixed after 0.7), so it is not used. It also counts the nodes
// the first document holds once every alias is expanded, the way any walk over the loaded tree sees them:
// a few hundred bytes of nested aliases ("billion laughs") expand to billions of nodes, so the file is
// refused before anything walks it. An alias inside the node its own anchor names makes the tree endless; it
// is refused where it stands.
class DocumentCounter final : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ == 2) second_ = mark;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { leaf(mark, anchor); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    if (documents_ != 1 || too_many_ || self_alias_) return;
    for (const auto& [open_anchor, nodes_at_start] : open_) {
      if (anchor != YAML::NullAnchor && open_anchor == anchor) {
        self_alias_ = mark;
        return;
      }
    }
    const auto size = anchored_size_.find(anchor);
    add(mark, size == anchored_size_.end() ? 1 : size->second);
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                const std::string&) override {
    leaf(mark, anchor);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(mark, anchor);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(mark, anchor);
  }
  void OnMapEnd() override { close(); }
  int documents() const { return documents_; }
  const YAML::Mark& secondStart() const { return second_; }
  /// Where the expanded node count passed kMaxExpandedYamlNodes, if it did.
  std::optional<YAML::Mark> tooManyNodesAt() const {
    return too_many_ ? std::optional<YAML::Mark>(too_many_at_) : std::nullopt;
  }
  /// Where an alias stands inside the node its own anchor names, if one does.
  const std::optional<YAML::Mark>& aliasInsideItsAnchorAt() const { return self_alias_; }

 private:
  void add(const YAML::Mark& mark, std::uint64_t nodes) {
    nodes_ += nodes;
    if (nodes_ > kMaxExpandedYamlNodes && !too_many_) {
      too_many_ = true;
      too_many_at_ = mark;
    }
  }
  void leaf(const YAML::Mark& mark, YAML::anchor_t anchor) {
    if (documents_ != 1 || too_many_) return;
    add(mark, 1);
    if (anchor != YAML::NullAnchor) anchored_size_[anchor] = 1;
  }
  void open(const YAML::Mark& mark, YAML::anchor_t anchor) {
    if (documents_ != 1 || too_many_) return;
    add(mark, 1);
    open_.push_back({anchor, nodes_});
  }
  void close() {
    if (documents_ != 1 || too_many_ || open_.empty()) return;
    const auto [anchor, nodes_at_start] = open_.back();
    open_.pop_back();
    if (anchor != YAML::NullAnchor) anchored_size_[anchor] = nodes_ - nodes_at_start + 1;
  }

  int documents_ = 0;
  YAML::Mark second_ = YAML::Mark::null_mark();
  std::uint64_t nodes_ = 0;
  std::map<YAML::anchor_t, std::uint64_t> anchored_size_;
  std::vector<std::pair<YAML::anchor_t, std::uint64_t>> open_;
  bool too_many_ = false;
  YAML::Mark too_many_at_ = YAML::Mark::null_mark();
  std::optional<YAML::Mark> self_alias_;
};

}  // namespace

StrictYamlError::StrictYamlError(std::vector<std::string> problems)
    : std::runtime_error([&] {
        std::string text;
        for (const auto& p : problems) text += (text.empty() ? "" : "\n") + p;
        return text;
      }()),
      problems_(std::move(problems)) {}

namespace {

// The checks shared by files and texts. `where` names the source in every message.
YAML::Node loadStrictYaml(const std::string& text, const std::string& where, const std::string& source) {
  DocumentCounter counter;
  YAML::Node root;
  try {
    std::istringstream events(text);
    YAML::Parser parser(events);
    while (counter.documents() < 2 && !counter.tooManyNodesAt() && !counter.aliasInsideItsAnchorAt() &&
           parser.HandleNextDocument(counter)) {
    }
    if (const auto& mark = counter.aliasInsideItsAnchorAt()) {
      throw StrictYamlError({at(where, *mark) + ": an alias inside the node its own anchor names (the tree "
                                                "would be endless)"});
    }
    if (const auto mark = counter.tooManyNodesAt()) {
      throw StrictYamlError({at(where, *mark) + ": more than " + std::to_string(kMaxExpandedYamlNodes) +
                             " nodes once its aliases are expanded (nested aliases?)"});
    }
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw StrictYamlError({at(where, e.mark) + ": not valid YAML: " + e.msg});
  }
  std::vector<std::string> problems;
  if (counter.documents() > 1)
    problems.push_back(at(where, counter.secondStart()) + ": a second YAML document; the " + source +
                       " must hold one");
  TreeWalk walk{where, problems};
  findDuplicateKeys(root, "", walk);
  if (!problems.empty()) throw StrictYamlError(problems);
  return root;
}

}  // namespace

YAML::Node loadStrictYamlFile(const std::string& file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw StrictYamlError({file + ": no such file"});
  if (!std::filesystem::is_regular_file(file, ec)) throw StrictYamlError({file + ": not a regular file"});
  if (std::filesystem::file_size(file, ec) > kMaxYamlFileBytes)
    throw StrictYamlError({file + ": larger than " + std::to_string(kMaxYamlFileBytes) + " bytes"});
  std::ifstream in(file);
  if (!in) throw StrictYamlError({file + ": cannot open"});
  std::ostringstream text;
  text << in.rdbuf();
  return loadStrictYaml(text.str(), file, "file");
}

YAML::Node loadStrictYamlText(const std::string& text, const std::string& where) {
  return loadStrictYaml(text, where, "value");
}

}  // namespace stylet
