#include "apps/run/gnuplot.hpp"

#include "apps/io/helper_program.hpp"

namespace stylet {

std::string runGnuplot(const std::filesystem::path& dir, const std::string& script) {
  if (findOnPath("gnuplot").empty()) return "gnuplot not found (apt-get install gnuplot-nox)";
  const HelperResult result = runHelperProgram({"gnuplot", script}, dir, dir / (script + ".log"));
  return result.ok ? std::string() : result.problem;
}

std::string gnuplotText(std::string text) {
  for (char& c : text) {
    if (c == '\'' || c == '\\' || c == '\n' || c == '\r') c = ' ';  // keep gnuplot's quoting intact
  }
  return text;
}

}  // namespace stylet
