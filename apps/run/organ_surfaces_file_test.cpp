#include "apps/run/organ_surfaces_file.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "anatomy/organ_surface.hpp"
#include "common/run_data_error.hpp"

namespace stylet {
namespace {

std::filesystem::path scratchFile(const char* name) {
  return std::filesystem::path(::testing::TempDir()) / name;
}

TEST(OrganSurfacesFile, EveryOrgansTrianglesComeBackInOrderWithItsMargin) {
  OrganShape ball;
  ball.center_mm = {0.0, 5.0, 60.0};
  ball.radius_mm = 7.5;
  OrganShape tube;
  tube.kind = OrganShapeKind::capsule;
  tube.start_mm = {-10.0, -12.0, 0.0};
  tube.end_mm = {-10.0, -12.0, 120.0};
  tube.radius_mm = 9.0;
  const std::vector<OrganAtRisk> organs = {makeOrganAtRisk("bladder", ball, 2.0),
                                           makeOrganAtRisk("rectum", tube, 3.5)};
  const auto file = scratchFile("organs.csv");
  writeOrganSurfaces(file, organs);
  const std::vector<OrganDrawing> read = readOrganSurfaces(file);
  ASSERT_EQ(read.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(read[i].name, organs[i].name);
    EXPECT_EQ(read[i].margin_mm, organs[i].margin_mm);
    const TriangleMesh surface = organSurface(organs[i].shape);
    ASSERT_EQ(read[i].corners_mm.size(), 3 * surface.triangles.size());
    for (std::size_t t = 0; t < surface.triangles.size(); ++t)
      for (int k = 0; k < 3; ++k)
        EXPECT_LT((read[i].corners_mm[3 * t + k] - surface.vertices_mm[surface.triangles[t][k]]).norm(),
                  1e-6);
  }
}

TEST(OrganSurfacesFile, AMalformedOrCutOffFileNamesItsLine) {
  const auto file = scratchFile("bad_organs.csv");
  const auto expectError = [&](const std::string& text, const std::string& where) {
    std::ofstream(file) << text;
    try {
      readOrganSurfaces(file);
      ADD_FAILURE() << "no error for " << text;
    } catch (const RunDataError& e) {
      EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
    }
  };
  const std::string header = "organ,margin_mm,x1_mm,y1_mm,z1_mm,x2_mm,y2_mm,z2_mm,x3_mm,y3_mm,z3_mm\n";
  expectError("step,time_s\n", "bad_organs.csv:1:");
  expectError(header + "bladder,2,0,0,0,1,0,0,0,1\n", "bad_organs.csv:2:");      // eight coordinates
  expectError(header + "bladder,2,0,0,0,1,0,0,0,1,nan\n", "bad_organs.csv:2:");  // not finite
  expectError(header + "bladder,2,0,0,0,1,0,0,0,1,0\nbladder,2,0,0",
              "bad_organs.csv:3: the last line is cut off");
}

}  // namespace
}  // namespace stylet
