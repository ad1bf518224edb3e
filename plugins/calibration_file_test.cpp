#include "plugins/calibration_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace stylet {
namespace {

std::filesystem::path writeTemporary(const std::string& name, const std::string& text) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / ("stylet_calibration_" + name);
  std::ofstream(file) << text;
  return file;
}

TEST(CalibrationFile, WhatIsWrittenReadsBackAsTheSameCoefficients) {
  const std::string text = calibrationFileText(
      "written by a test",
      {{{3.9051234e-4, "R^2 0.99997, linear up to 7 N"}, {3.8e-4, ""}, {4.1e-4, "mean"}}});
  EXPECT_EQ(text.rfind("# written by a test\nformat: stylet-calibration/1\ntendons:\n", 0), 0u) << text;
  EXPECT_NE(text.find("  - curvature_per_tension_per_mm_N: 0.00039051234  # R^2 0.99997, linear up to 7 N\n"),
            std::string::npos)
      << text;
  const auto curves = readCalibrationFile(writeTemporary("round_trip.yaml", text).string());
  EXPECT_NEAR(curves[0].curvature(2.0), 2.0 * 3.9051234e-4, 1e-15);
  EXPECT_NEAR(curves[1].curvature(7.0), 7.0 * 3.8e-4, 1e-15);
  EXPECT_NEAR(curves[2].curvature(1.0), 4.1e-4, 1e-15);
}

TEST(CalibrationFile, ABrokenFileNamesTheFileTheLineAndTheEntry) {
  const auto file =
      writeTemporary("two_tendons.yaml",
                     "format: stylet-calibration/1\ntendons:\n  - curvature_per_tension_per_mm_N: 1e-4\n"
                     "  - curvature_per_tension_per_mm_N: 1e-4\n");
  try {
    readCalibrationFile(file.string());
    FAIL() << "a file of two tendons was read";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string() + ":3:3: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("tendons: expected a list of 3 entries"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace stylet
