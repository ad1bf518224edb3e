#include "render/shape_frames.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "common/regular_input_file.hpp"

namespace stylet {

ShapeFramesWriter::ShapeFramesWriter(const std::filesystem::path& file) : file_(file) {
  file_ << "step,time_s,part,index,x_mm,y_mm,z_mm,qw,qx,qy,qz,length_mm,radius_mm\n";
  file_.stream().precision(9);
}

void ShapeFramesWriter::write(int step, double time_s, const PlantShape& shape) {
  const auto point = [&](const char* part, std::size_t index, const Eigen::Vector3d& p, double radius) {
    file_ << step << ',' << time_s << ',' << part << ',' << index << ',' << p.x() << ',' << p.y() << ','
          << p.z() << ",1,0,0,0,0," << radius << '\n';
  };
  for (const auto& p : shape.centerline_mm) point("centerline", 0, p, shape.centerline_radius_mm);
  for (const ShapeBody& b : shape.bodies) {
    const Eigen::Quaterniond& q = b.orientation;
    file_ << step << ',' << time_s << ',' << (b.kind == ShapeBody::Kind::disk ? "disk" : "link") << ",0,"
          << b.position_mm.x() << ',' << b.position_mm.y() << ',' << b.position_mm.z() << ',' << q.w() << ','
          << q.x() << ',' << q.y() << ',' << q.z() << ',' << b.length_mm << ',' << b.radius_mm << '\n';
  }
  for (std::size_t j = 0; j < shape.tendons_mm.size(); ++j)
    for (const auto& p : shape.tendons_mm[j]) point("tendon", j, p, 0.0);
  file_.flush();
}

std::vector<ShapeFrame> readShapeFrames(const std::filesystem::path& file) {
  std::ifstream in = openRegularInputFile(file);
  if (!in) throw RunDataError(file.string() + ": cannot be opened");
  std::string line;
  if (!std::getline(in, line) || line.rfind("step,time_s,part,index,", 0) != 0)
    throw RunDataError(file.string() + ":1: not a shapes.csv header");
  std::vector<ShapeFrame> frames;
  long number = 1;
  while (std::getline(in, line)) {
    ++number;
    const auto fail = [&](const std::string& what) -> RunDataError {
      return RunDataError(file.string() + ":" + std::to_string(number) + ": " + what);
    };
    if (in.eof() && !line.empty())
      throw fail("the last line is cut off (the run was interrupted while writing)");
    std::istringstream cells(line);
    std::string cell[13];
    int count = 0;
    while (count < 13 && std::getline(cells, cell[count], ',')) ++count;
    if (count != 13) throw fail("expected 13 comma-separated values");
    double v[13] = {};
    for (int i = 0; i < 13; ++i) {
      if (i == 2) continue;
      char* end = nullptr;
      v[i] = std::strtod(cell[i].c_str(), &end);
      if (cell[i].empty() || *end != '\0' || !std::isfinite(v[i]))
        throw fail("value " + std::to_string(i + 1) + " is not a number");
    }
    const int step = static_cast<int>(v[0]);
    if (frames.empty() || frames.back().step != step) {
      if (!frames.empty() && step < frames.back().step) throw fail("steps go backwards");
      frames.push_back({step, v[1], {}});
    }
    PlantShape& shape = frames.back().shape;
    const Eigen::Vector3d p(v[4], v[5], v[6]);
    const std::string& part = cell[2];
    if (part == "centerline") {
      shape.centerline_mm.push_back(p);
      shape.centerline_radius_mm = v[12];
    } else if (part == "link" || part == "disk") {
      shape.bodies.push_back({p, Eigen::Quaterniond(v[7], v[8], v[9], v[10]).normalized(), v[11], v[12],
                              part == "disk" ? ShapeBody::Kind::disk : ShapeBody::Kind::link});
    } else if (part == "tendon") {
      const auto j = static_cast<std::size_t>(v[3]);
      if (j > 16) throw fail("tendon index " + cell[3] + " out of range");
      if (shape.tendons_mm.size() <= j) shape.tendons_mm.resize(j + 1);
      shape.tendons_mm[j].push_back(p);
    } else {
      throw fail("unknown part '" + part + "'");
    }
  }
  return frames;
}

}  // namespace stylet
