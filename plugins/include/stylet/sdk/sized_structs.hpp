#pragma once
/// @file
/// Reading and writing the size-prefixed structs of the ABI (compatibility rule 4), and copying an error
/// text into the host's buffer.

#include <stylet/plugin_api.h>

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <string>

namespace stylet::sdk {

/// Copies a struct the other side allocated into a full, zero-filled one of this header's version, reading
/// only what its struct_size covers (compatibility rule 4).
template <typename T>
T readSized(const T& given) {
  T full{};
  std::memcpy(&full, &given, std::min<std::size_t>(given.struct_size, sizeof(T)));
  full.struct_size = sizeof(T);
  return full;
}

/// Writes value into a struct the other side allocated, no further than its struct_size.
template <typename T>
void writeSized(const T& value, T& out) {
  const uint32_t size = out.struct_size;
  std::memcpy(&out, &value, std::min<std::size_t>(size, sizeof(T)));
  out.struct_size = size;
}

inline void copyErrorText(const std::string& message, char* error, std::size_t capacity) {
  if (error == nullptr || capacity == 0) return;
  const std::size_t n = std::min(message.size(), capacity - 1);
  std::memcpy(error, message.data(), n);
  error[n] = '\0';
}

}  // namespace stylet::sdk
