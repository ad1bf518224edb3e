#include "apps/study/study_expression.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <map>

namespace stylet {

struct StudyExpression::Node {
  enum class Kind { number, variable, negate, add, subtract, multiply, divide, power, function } kind;
  double number = 0.0;
  std::size_t variable = 0;
  std::string function;
  std::vector<std::shared_ptr<const Node>> operands;
  int depth = 1;  ///< of the tree below and including this node
};

namespace {

using Node = StudyExpression::Node;
using NodePointer = std::shared_ptr<const Node>;

// Evaluation and destruction recurse over the tree, as the parser over the text: a deep tree is refused
// before it can exhaust the stack. No derived key of a study is nearly this deep.
constexpr int kMaxExpressionDepth = 64;
constexpr std::size_t kMaxExpressionLength = 4096;

// Functions by name and their argument count.
const std::map<std::string, std::size_t>& functionArity() {
  static const std::map<std::string, std::size_t> arity = {
      {"sqrt", 1}, {"abs", 1},   {"exp", 1},  {"log", 1},  {"sin", 1},   {"cos", 1},
      {"tan", 1},  {"asin", 1},  {"acos", 1}, {"atan", 1}, {"round", 1}, {"floor", 1},
      {"ceil", 1}, {"atan2", 2}, {"min", 2},  {"max", 2},  {"pow", 2}};
  return arity;
}

double applyFunction(const std::string& f, const std::vector<double>& a) {
  if (f == "sqrt") return std::sqrt(a[0]);
  if (f == "abs") return std::abs(a[0]);
  if (f == "exp") return std::exp(a[0]);
  if (f == "log") return std::log(a[0]);
  if (f == "sin") return std::sin(a[0]);
  if (f == "cos") return std::cos(a[0]);
  if (f == "tan") return std::tan(a[0]);
  if (f == "asin") return std::asin(a[0]);
  if (f == "acos") return std::acos(a[0]);
  if (f == "atan") return std::atan(a[0]);
  if (f == "round") return std::round(a[0]);  // halves away from zero
  if (f == "floor") return std::floor(a[0]);
  if (f == "ceil") return std::ceil(a[0]);
  if (f == "atan2") return std::atan2(a[0], a[1]);
  if (f == "min") return std::min(a[0], a[1]);
  if (f == "max") return std::max(a[0], a[1]);
  return std::pow(a[0], a[1]);
}

class Parser {
 public:
  Parser(const std::string& text, const std::vector<std::string>& names) : text_(text), names_(names) {}

  NodePointer parseAll() {
    if (text_.size() > kMaxExpressionLength)
      fail("longer than " + std::to_string(kMaxExpressionLength) + " characters");
    NodePointer root = sum();
    skipSpace();
    if (at_ != text_.size()) fail("expected an operator or the end");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    const std::string shown = text_.size() > 80 ? text_.substr(0, 77) + "..." : text_;
    throw StudyExpressionError("at character " + std::to_string(at_ + 1) + " of '" + shown + "': " + what);
  }
  void skipSpace() {
    while (at_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[at_]))) ++at_;
  }
  bool take(char c) {
    skipSpace();
    if (at_ < text_.size() && text_[at_] == c) {
      ++at_;
      return true;
    }
    return false;
  }
  NodePointer make(Node::Kind kind, std::vector<NodePointer> operands) const {
    auto node = std::make_shared<Node>();
    for (const NodePointer& operand : operands) node->depth = std::max(node->depth, operand->depth + 1);
    if (node->depth > kMaxExpressionDepth) tooDeep();
    node->kind = kind;
    node->operands = std::move(operands);
    return node;
  }
  NodePointer sum() {
    NodePointer left = product();
    while (true) {
      if (take('+')) {
        left = make(Node::Kind::add, {left, product()});
      } else if (take('-')) {
        left = make(Node::Kind::subtract, {left, product()});
      } else {
        return left;
      }
    }
  }
  NodePointer product() {
    NodePointer left = unary();
    while (true) {
      if (take('*')) {
        left = make(Node::Kind::multiply, {left, unary()});
      } else if (take('/')) {
        left = make(Node::Kind::divide, {left, unary()});
      } else {
        return left;
      }
    }
  }
  [[noreturn]] void tooDeep() const {
    fail("nested deeper than " + std::to_string(kMaxExpressionDepth) + " operations");
  }
  // Every recursion of the parser goes through here, so its depth is bounded like the tree's.
  NodePointer unary() {
    if (++nesting_ > kMaxExpressionDepth) tooDeep();
    NodePointer node;
    if (take('-')) {
      node = make(Node::Kind::negate, {unary()});
    } else if (take('+')) {
      node = unary();
    } else {
      node = primary();
      if (take('^')) node = make(Node::Kind::power, {node, unary()});  // right associative: 2^3^2 = 2^9
    }
    --nesting_;
    return node;
  }
  NodePointer primary() {
    skipSpace();
    if (at_ >= text_.size()) fail("expected a number, a name or '('");
    if (take('(')) {
      NodePointer inner = sum();
      if (!take(')')) fail("expected ')'");
      return inner;
    }
    const char c = text_[at_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return number();
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') return name();
    fail(std::string("unexpected '") + c + "'");
  }
  NodePointer number() {
    auto node = std::make_shared<Node>();
    node->kind = Node::Kind::number;
    const auto [end, error] = std::from_chars(text_.data() + at_, text_.data() + text_.size(), node->number);
    if (error != std::errc()) fail("expected a number");
    at_ = static_cast<std::size_t>(end - text_.data());
    return node;
  }
  NodePointer name() {
    const std::size_t start = at_;
    while (at_ < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[at_])) || text_[at_] == '_'))
      ++at_;
    const std::string word = text_.substr(start, at_ - start);
    skipSpace();
    if (at_ < text_.size() && text_[at_] == '(') {
      const auto arity = functionArity().find(word);
      if (arity == functionArity().end()) {
        at_ = start;
        fail("unknown function '" + word + "'");
      }
      ++at_;
      auto node = std::make_shared<Node>();
      node->kind = Node::Kind::function;
      node->function = word;
      node->operands.push_back(sum());
      while (take(',')) node->operands.push_back(sum());
      if (!take(')')) fail("expected ')' after the arguments of " + word);
      if (node->operands.size() != arity->second)
        fail(word + " takes " + std::to_string(arity->second) + " argument(s)");
      for (const NodePointer& operand : node->operands)
        node->depth = std::max(node->depth, operand->depth + 1);
      if (node->depth > kMaxExpressionDepth) tooDeep();
      return node;
    }
    for (std::size_t i = 0; i < names_.size(); ++i) {
      if (names_[i] == word) {
        auto node = std::make_shared<Node>();
        node->kind = Node::Kind::variable;
        node->variable = i;
        return node;
      }
    }
    std::string known;
    for (const std::string& n : names_) known += (known.empty() ? "" : ", ") + n;
    at_ = start;
    fail("unknown name '" + word + "' (the study's variables: " + (known.empty() ? "none" : known) + ")");
  }

  const std::string& text_;
  const std::vector<std::string>& names_;
  std::size_t at_ = 0;
  int nesting_ = 0;
};

double evaluateNode(const Node& n, const std::vector<double>& values) {
  switch (n.kind) {
    case Node::Kind::number:
      return n.number;
    case Node::Kind::variable:
      return values.at(n.variable);
    case Node::Kind::negate:
      return -evaluateNode(*n.operands[0], values);
    case Node::Kind::add:
      return evaluateNode(*n.operands[0], values) + evaluateNode(*n.operands[1], values);
    case Node::Kind::subtract:
      return evaluateNode(*n.operands[0], values) - evaluateNode(*n.operands[1], values);
    case Node::Kind::multiply:
      return evaluateNode(*n.operands[0], values) * evaluateNode(*n.operands[1], values);
    case Node::Kind::divide:
      return evaluateNode(*n.operands[0], values) / evaluateNode(*n.operands[1], values);
    case Node::Kind::power:
      return std::pow(evaluateNode(*n.operands[0], values), evaluateNode(*n.operands[1], values));
    case Node::Kind::function: {
      std::vector<double> arguments;
      for (const auto& operand : n.operands) arguments.push_back(evaluateNode(*operand, values));
      return applyFunction(n.function, arguments);
    }
  }
  return std::nan("");
}

}  // namespace

StudyExpression::StudyExpression(const std::string& text, const std::vector<std::string>& names)
    : text_(text), root_(Parser(text_, names).parseAll()) {}
StudyExpression::~StudyExpression() = default;
StudyExpression::StudyExpression(StudyExpression&&) noexcept = default;
StudyExpression::StudyExpression(const StudyExpression&) = default;

double StudyExpression::evaluate(const std::vector<double>& values) const {
  return evaluateNode(*root_, values);
}

}  // namespace stylet
