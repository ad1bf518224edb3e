#pragma once
/// @file
/// The arithmetic of a study's derived keys: numbers, the study's variables by name, + - * / ^ (power, right
/// associative), unary minus, parentheses and the functions sqrt, abs, exp, log, sin, cos, tan, asin, acos,
/// atan, round, floor, ceil, atan2, min, max and pow. Parsed once (a syntax error names its position),
/// evaluated per run; a result outside the reals (sqrt(-1), 1/0) is NaN or infinite, for the caller to
/// refuse.

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace stylet {

class StudyExpressionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class StudyExpression final {
 public:
  /// Parses `text` over the variables `names` (their values come in that order). Throws
  /// StudyExpressionError: "at character 7: unknown name 'dpeth'".
  StudyExpression(const std::string& text, const std::vector<std::string>& names);
  ~StudyExpression();
  StudyExpression(StudyExpression&&) noexcept;
  StudyExpression(const StudyExpression&);
  StudyExpression& operator=(StudyExpression&&) = delete;
  StudyExpression& operator=(const StudyExpression&) = delete;

  double evaluate(const std::vector<double>& values) const;
  const std::string& text() const { return text_; }

  struct Node;

 private:
  std::string text_;
  std::shared_ptr<const Node> root_;
};

}  // namespace stylet
