#include "apps/run/step_log.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace stylet {
namespace {

TEST(StepLog, EveryColumnsNumberIsWhereTheWrittenHeaderHasItAndTheTimingsAreBesideIt) {
  const auto dir = std::filesystem::temp_directory_path() / "stylet_step_log_test";
  std::filesystem::create_directories(dir);
  RunMetrics metrics;
  {
    StepLog log(dir / "log.csv", dir / "timing.csv", metrics);
    StepRecord record;
    record.solve_time_us = 12.5;
    record.wall_time_s = 0.25;
    log.onStep(record);
    log.close();
  }
  std::ifstream in(dir / "log.csv");
  std::string header;
  std::getline(in, header);
  std::istringstream names(header);
  int column = 0;
  for (std::string name; std::getline(names, name, ',');) EXPECT_EQ(logCsvColumn(name), ++column) << name;
  EXPECT_GT(column, 30);
  // The host's own clock is not in log.csv: it is the same on any machine.
  for (const char* timing : {"solve_time_us", "wall_time_s", "loop_jitter_s", "deadline_missed", "overrun"})
    EXPECT_THROW(logCsvColumn(timing), std::out_of_range) << timing;
  std::ifstream timing_in(dir / "timing.csv");
  std::string timing_header, row;
  std::getline(timing_in, timing_header);
  std::getline(timing_in, row);
  EXPECT_EQ(timing_header, "step,solve_time_us,wall_time_s,loop_jitter_s,deadline_missed,overrun");
  EXPECT_EQ(row, "0,12.5,0.25,0,0,0");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace stylet
