#include "apps/calibrate/trajectory_csv.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace stylet {
namespace {

constexpr double kLargestValue = 1e7;  // mm or N; anything beyond is not a bench recording

}  // namespace

std::vector<CalibrationPath> readPathsCsv(const std::string& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw std::runtime_error(file + ": not a regular file");
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file + ": cannot open trajectories file");
  std::string line;
  std::getline(in, line);
  if (line.rfind("tendon,tension_N,x_mm,y_mm,z_mm", 0) != 0)
    throw std::runtime_error(file + ":1: expected the header tendon,tension_N,x_mm,y_mm,z_mm");
  std::map<std::pair<int, double>, CalibrationPath> by_key;
  std::vector<std::pair<int, double>> order;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    const std::string where = file + ":" + std::to_string(number);
    std::stringstream row(line);
    double values[5];
    char comma = ',';
    bool ok = true;
    for (int i = 0; i < 5 && ok; ++i)
      ok = static_cast<bool>(row >> values[i]) && (i == 4 || (row >> comma && comma == ','));
    for (int i = 0; i < 5 && ok; ++i) ok = std::isfinite(values[i]) && std::abs(values[i]) <= kLargestValue;
    if (!ok) throw std::runtime_error(where + ": expected 5 finite numbers (each within 1e7)");
    if (values[0] != 1.0 && values[0] != 2.0 && values[0] != 3.0)
      throw std::runtime_error(where + ": tendon must be 1, 2 or 3");
    const int tendon = static_cast<int>(values[0]) - 1;
    if (values[1] <= 0) throw std::runtime_error(where + ": tension must be > 0 N");
    const auto key = std::make_pair(tendon, values[1]);
    if (!by_key.count(key)) order.push_back(key), by_key[key] = {tendon, values[1], {}};
    by_key[key].points_mm.emplace_back(values[2], values[3], values[4]);
  }
  std::vector<CalibrationPath> paths;
  for (const auto& key : order) paths.push_back(by_key[key]);
  if (paths.empty()) throw std::runtime_error(file + ": no rows");
  return paths;
}

}  // namespace stylet
