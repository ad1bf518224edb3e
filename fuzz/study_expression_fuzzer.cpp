// libFuzzer target: any text as a study's derived expression over two variables, parsed and, when it parses,
// evaluated. Parsing either succeeds or throws StudyExpressionError; evaluation returns a number (NaN and
// infinities included); anything else (a crash, a stack overflow, a sanitizer report, a hang) is a bug.

#include <cstddef>
#include <cstdint>
#include <string>

#include "apps/study/study_expression.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const stylet::StudyExpression expression(text, {"depth_mm", "side"});
    (void)expression.evaluate({120.0, -1.0});
  } catch (const stylet::StudyExpressionError&) {
  }
  return 0;
}
