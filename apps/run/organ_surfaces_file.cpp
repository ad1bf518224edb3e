#include "apps/run/organ_surfaces_file.hpp"

#include <charconv>
#include <cmath>
#include <fstream>

#include "anatomy/organ_surface.hpp"
#include "common/checked_output.hpp"
#include "common/regular_input_file.hpp"
#include "common/run_data_error.hpp"

namespace stylet {
namespace {

constexpr const char* kHeader = "organ,margin_mm,x1_mm,y1_mm,z1_mm,x2_mm,y2_mm,z2_mm,x3_mm,y3_mm,z3_mm";

}  // namespace

void writeOrganSurfaces(const std::filesystem::path& file, const std::vector<OrganAtRisk>& organs) {
  CheckedFile out(file);
  out << kHeader << '\n';
  out.stream().precision(9);
  for (const OrganAtRisk& organ : organs) {
    const TriangleMesh surface = organSurface(organ.shape);
    for (const auto& triangle : surface.triangles) {
      out << organ.name << ',' << organ.margin_mm;
      for (const std::uint32_t v : triangle) {
        const Eigen::Vector3d& p = surface.vertices_mm[v];
        out << ',' << p.x() << ',' << p.y() << ',' << p.z();
      }
      out << '\n';
    }
  }
  out.close();
}

std::vector<OrganDrawing> readOrganSurfaces(const std::filesystem::path& file) {
  std::ifstream in = openRegularInputFile(file);
  if (!in) throw RunDataError(file.string() + ": cannot be opened");
  std::string line;
  if (!std::getline(in, line) || line != kHeader)
    throw RunDataError(file.string() + ":1: not an organs.csv header (expected " + kHeader + ")");
  std::vector<OrganDrawing> organs;
  long number = 1;
  while (std::getline(in, line)) {
    ++number;
    const auto fail = [&](const std::string& what) {
      return RunDataError(file.string() + ":" + std::to_string(number) + ": " + what);
    };
    if (in.eof()) throw fail("the last line is cut off (the run was interrupted while writing)");
    const std::size_t comma = line.find(',');
    if (comma == 0 || comma == std::string::npos) throw fail("expected an organ's name first");
    const std::string name = line.substr(0, comma);
    double v[10] = {};
    const char* cursor = line.data() + comma + 1;
    const char* end = line.data() + line.size();
    for (int i = 0; i < 10; ++i) {
      const auto [next, error] = std::from_chars(cursor, end, v[i]);
      if (error != std::errc() || !std::isfinite(v[i]) || (i < 9 ? next == end || *next != ',' : next != end))
        throw fail("expected a margin and nine coordinates [mm] after the name, value " +
                   std::to_string(i + 2) + " is not one");
      cursor = next + 1;
    }
    if (organs.empty() || organs.back().name != name) organs.push_back({name, v[0], {}});
    for (int k = 0; k < 3; ++k)
      organs.back().corners_mm.emplace_back(v[1 + 3 * k], v[2 + 3 * k], v[3 + 3 * k]);
  }
  return organs;
}

}  // namespace stylet
