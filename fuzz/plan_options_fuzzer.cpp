// libFuzzer target: any bytes as `stylet plan`'s numeric options (--segments, --speed, --buffer, and the
// scenario's speed limit), each read as the command line reads it: a text parsed as a number, or raw bytes
// as a double (NaN, infinities, subnormals). The range check either accepts options inside every documented
// range or says which is outside; an accepted option outside its range is a bug (abort), as is a crash.

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#include "apps/plan/plan_command.hpp"

namespace {

double numberFrom(const uint8_t*& data, size_t& size) {
  double value = 0.0;
  if (size >= 1 + sizeof(double) && data[0] % 2 == 0) {  // raw bytes
    std::memcpy(&value, data + 1, sizeof(double));
    data += 1 + sizeof(double);
    size -= 1 + sizeof(double);
    return value;
  }
  const size_t length = size == 0 ? 0 : std::min<size_t>(data[0] % 24, size - 1);
  const std::string text(reinterpret_cast<const char*>(data) + (size ? 1 : 0), length);
  value = std::strtod(text.c_str(), nullptr);
  data += size ? 1 + length : 0;
  size -= size ? 1 + length : 0;
  return value;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  stylet::PlanOptions options;
  const double segments = numberFrom(data, size);
  options.segments = std::isfinite(segments) && std::abs(segments) < 1e9 ? static_cast<int>(segments) : -1;
  options.speed_mm_per_s = numberFrom(data, size);
  options.buffer_mm = numberFrom(data, size);
  const double max_speed = numberFrom(data, size);
  const std::string problem = stylet::planOptionsProblem(options, max_speed);
  if (problem.empty()) {
    const bool inside = options.segments >= 1 && options.segments <= stylet::kMaxPlanSegments &&
                        std::isfinite(options.speed_mm_per_s) &&
                        options.speed_mm_per_s >= stylet::kMinPlanSpeedMmPerS &&
                        options.speed_mm_per_s <= max_speed && std::isfinite(options.buffer_mm) &&
                        options.buffer_mm >= 0.0 && options.buffer_mm <= stylet::kMaxPlanBufferMm;
    if (!inside) std::abort();
  }
  return 0;
}
