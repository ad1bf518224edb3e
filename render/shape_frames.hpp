#pragma once
/// @file
/// shapes.csv: the plant's whole shape (centerline, bodies, tendon routes) at every step, written as the run
/// goes when a scenario asks for video (outputs.video), and read back by `stylet video`. One row a point or
/// body: step,time_s,part,index,x_mm,y_mm,z_mm,qw,qx,qy,qz,length_mm,radius_mm with part centerline, link,
/// disk or tendon (index = the tendon, points in order).

#include <filesystem>
#include <memory>
#include <vector>

#include "common/checked_output.hpp"
#include "common/run_data_error.hpp"
#include "simulation/plant_shape.hpp"

namespace stylet {

class ShapeFramesWriter final {
 public:
  explicit ShapeFramesWriter(const std::filesystem::path& file);  ///< throws OutputError
  void write(int step, double time_s, const PlantShape& shape);   ///< written and flushed; throws OutputError
  void close() { file_.close(); }

 private:
  CheckedFile file_;
};

struct ShapeFrame {
  int step = 0;
  double time_s = 0.0;
  PlantShape shape;
};

/// Throws RunDataError naming the file and line of anything malformed (a truncated last line included).
std::vector<ShapeFrame> readShapeFrames(const std::filesystem::path& file);

}  // namespace stylet
