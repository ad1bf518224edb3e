#pragma once
/// @file
/// A CSV field (RFC 4180): quoted when it holds a separator, a quote or a line break (override values such as
/// [0, 10, 120] do), with quotes doubled.

#include <string>

namespace stylet {

inline std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

}  // namespace stylet
