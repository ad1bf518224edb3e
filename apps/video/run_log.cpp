#include "apps/video/run_log.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "common/regular_input_file.hpp"

namespace stylet {
namespace {

std::vector<std::string> splitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::istringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

}  // namespace

std::vector<LoggedStep> readRunLog(const std::filesystem::path& file) {
  std::ifstream in = openRegularInputFile(file);
  if (!in) throw RunDataError(file.string() + ": cannot be opened");
  std::string line;
  if (!std::getline(in, line)) throw RunDataError(file.string() + ":1: empty, no header");
  const std::vector<std::string> header = splitCells(line);
  std::map<std::string, std::size_t> column;
  for (std::size_t i = 0; i < header.size(); ++i) column[header[i]] = i;
  const char* needed[] = {"step",       "time_s",     "x_mm",       "y_mm",      "z_mm",      "ref_x_mm",
                          "ref_y_mm",   "ref_z_mm",   "error_mm",   "meas_x_mm", "meas_y_mm", "meas_z_mm",
                          "tension1_N", "tension2_N", "tension3_N", "stage_mm",  "status"};
  for (const char* name : needed)
    if (!column.count(name))
      throw RunDataError(file.string() + ":1: no column " + name + " (not a stylet log.csv)");
  std::vector<LoggedStep> steps;
  long number = 1;
  while (std::getline(in, line)) {
    ++number;
    const std::string where = file.string() + ":" + std::to_string(number);
    if (in.eof() && !line.empty()) throw RunDataError(where + ": the last line is cut off");
    const std::vector<std::string> cells = splitCells(line);
    if (cells.size() < header.size())
      throw RunDataError(where + ": expected " + std::to_string(header.size()) + " values");
    const auto number_at = [&](const char* name) {
      const std::string& text = cells[column.at(name)];
      char* end = nullptr;
      const double value = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0' || !std::isfinite(value))
        throw RunDataError(where + ": column " + name + ": '" + text + "' is not a finite number");
      return value;
    };
    LoggedStep s;
    s.step = static_cast<int>(number_at("step"));
    s.time_s = number_at("time_s");
    s.tip_mm = {number_at("x_mm"), number_at("y_mm"), number_at("z_mm")};
    s.measured_mm = {number_at("meas_x_mm"), number_at("meas_y_mm"), number_at("meas_z_mm")};
    s.reference_mm = {number_at("ref_x_mm"), number_at("ref_y_mm"), number_at("ref_z_mm")};
    s.tensions_N = {number_at("tension1_N"), number_at("tension2_N"), number_at("tension3_N")};
    s.error_mm = number_at("error_mm");
    s.stage_mm = number_at("stage_mm");
    s.status = cells[column.at("status")];
    if (column.count("sensor_status")) s.sensor_status = cells[column.at("sensor_status")];
    steps.push_back(std::move(s));
  }
  if (steps.empty()) throw RunDataError(file.string() + ": no steps");
  return steps;
}

}  // namespace stylet
