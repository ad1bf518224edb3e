#include "plugins/plant_driver_plugin.hpp"

#include <algorithm>

#include "plugins/abi_conversion.hpp"

namespace stylet {

void PlantDriverPlugin::reset() {
  plant_->reset();
  clock_s_ = 0.0;
}

void PlantDriverPlugin::read(stylet_measurement& measurement) {
  const Measurement m = plant_->readMeasurement();
  clock_s_ = m.time_s;
  const uint32_t size = measurement.struct_size;
  measurement = toAbi(m);
  measurement.struct_size = size;
}

void PlantDriverPlugin::write(const stylet_command& command) { plant_->writeCommand(fromAbi(command)); }

void PlantDriverPlugin::advance(double duration_s) {
  plant_->advance(duration_s);
  clock_s_ += duration_s;  // a simulator's clock is its integrated time; no second measurement per step
}

stylet_status PlantDriverPlugin::shape(stylet_shape& out) {
  if (!plant_->readShape(shape_)) return STYLET_NOT_SUPPORTED;
  sdk::ShapeWriter writer(out);
  writer.centerlineRadius(shape_.centerline_radius_mm);
  for (const auto& p : shape_.centerline_mm) writer.centerlinePoint(p.x(), p.y(), p.z());
  for (const ShapeBody& b : shape_.bodies) {
    stylet_shape_body body{};
    for (int i = 0; i < 3; ++i) body.position_mm[i] = b.position_mm(i);
    body.orientation[0] = b.orientation.w();
    body.orientation[1] = b.orientation.x();
    body.orientation[2] = b.orientation.y();
    body.orientation[3] = b.orientation.z();
    body.length_mm = b.length_mm;
    body.radius_mm = b.radius_mm;
    body.kind = b.kind == ShapeBody::Kind::disk ? STYLET_BODY_DISK : STYLET_BODY_LINK;
    writer.body(body);
  }
  for (const auto& tendon : shape_.tendons_mm) {
    writer.beginTendon();
    for (const auto& p : tendon) writer.tendonPoint(p.x(), p.y(), p.z());
  }
  return writer.finish();
}

stylet_status PlantDriverPlugin::articulatedTwist(double* twist_rad, uint32_t capacity, uint32_t* count) {
  const std::vector<double> twist = plant_->articulatedTwist();
  if (twist.empty()) return STYLET_NOT_SUPPORTED;
  *count = static_cast<uint32_t>(twist.size());
  if (twist.size() > capacity || twist_rad == nullptr) return STYLET_BUFFER_TOO_SMALL;
  std::copy(twist.begin(), twist.end(), twist_rad);
  return STYLET_OK;
}

}  // namespace stylet
