#pragma once
/// @file
/// stylet::sdk::ShapeWriter: writes a plant's shape into the host's buffers as far as they reach.

#include <stylet/plugin_api.h>

#include <cstddef>
#include <cstring>

namespace stylet::sdk {

/// Writes a shape into the caller's buffers as far as they reach, counting everything (rule: the required
/// counts come back even when the buffers are too small).
class ShapeWriter {
 public:
  explicit ShapeWriter(stylet_shape& shape) : shape_(shape) {
    shape_.centerline_count = shape_.body_count = shape_.tendon_count = shape_.tendon_point_total = 0;
  }
  void centerlineRadius(double radius_mm) { shape_.centerline_radius_mm = radius_mm; }
  void centerlinePoint(double x, double y, double z) {
    put(shape_.centerline_mm, shape_.centerline_capacity, shape_.centerline_count, x, y, z);
  }
  void body(const stylet_shape_body& body) {
    if (shape_.body_count < shape_.body_capacity && shape_.bodies != nullptr &&
        shape_.body_size >= sizeof(stylet_shape_body)) {
      auto* slot = reinterpret_cast<unsigned char*>(shape_.bodies) +
                   static_cast<std::size_t>(shape_.body_count) * shape_.body_size;
      std::memcpy(slot, &body, sizeof(body));
    }
    ++shape_.body_count;
  }
  void beginTendon() {
    if (shape_.tendon_count < shape_.tendon_capacity && shape_.tendon_point_counts != nullptr)
      shape_.tendon_point_counts[shape_.tendon_count] = 0;
    ++shape_.tendon_count;
  }
  void tendonPoint(double x, double y, double z) {
    put(shape_.tendon_points_mm, shape_.tendon_point_capacity, shape_.tendon_point_total, x, y, z);
    const uint32_t t = shape_.tendon_count - 1;
    if (shape_.tendon_count > 0 && t < shape_.tendon_capacity && shape_.tendon_point_counts != nullptr)
      ++shape_.tendon_point_counts[t];
  }
  stylet_status finish() const {
    const bool fits = shape_.centerline_count <= shape_.centerline_capacity &&
                      shape_.body_count <= shape_.body_capacity &&
                      shape_.tendon_count <= shape_.tendon_capacity &&
                      shape_.tendon_point_total <= shape_.tendon_point_capacity;
    return fits ? STYLET_OK : STYLET_BUFFER_TOO_SMALL;
  }

 private:
  static void put(double* buffer, uint32_t capacity, uint32_t& count, double x, double y, double z) {
    if (count < capacity && buffer != nullptr) {
      buffer[3 * count] = x;
      buffer[3 * count + 1] = y;
      buffer[3 * count + 2] = z;
    }
    ++count;
  }
  stylet_shape& shape_;
};

}  // namespace stylet::sdk
