#include "apps/run/gnuplot.hpp"

#include <cstdlib>

namespace stylet {

std::string runGnuplot(const std::filesystem::path& dir, const std::string& script) {
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0)
    return "gnuplot not found (apt-get install gnuplot-nox)";
  const std::string log = script + ".log";
  const std::string command = "cd '" + dir.string() + "' && gnuplot '" + script + "' > '" + log + "' 2>&1";
  if (std::system(command.c_str()) != 0) return "gnuplot failed, see " + (dir / log).string();
  return {};
}

std::string gnuplotText(std::string text) {
  for (char& c : text) {
    if (c == '\'' || c == '\\' || c == '\n') c = ' ';  // keep gnuplot's quoting intact
  }
  return text;
}

}  // namespace stylet
