#pragma once
/// @file
/// Helpers for plugin implementations: no C++ exception may cross the C ABI.

#include <cstddef>
#include <cstring>
#include <exception>
#include <string>

#include "plugins/stylet_plugin_api.h"

namespace stylet {

inline void copyErrorText(const std::string& message, char* error, std::size_t capacity) {
  if (error == nullptr || capacity == 0) return;
  const std::size_t n = std::min(message.size(), capacity - 1);
  std::memcpy(error, message.data(), n);
  error[n] = '\0';
}

/// Runs body() and turns any exception into `failure`, recording its text in last_error.
template <typename Body>
stylet_status guardedCall(std::string& last_error, stylet_status failure, Body&& body) noexcept {
  try {
    return body();
  } catch (const std::exception& e) {
    last_error = e.what();
  } catch (...) {
    last_error = "unknown exception";
  }
  return failure;
}

/// Wraps create(): any exception becomes a NULL instance and a one-line reason.
template <typename Make>
void* guardedCreate(char* error, std::size_t capacity, Make&& make) noexcept {
  try {
    return static_cast<void*>(make());
  } catch (const std::exception& e) {
    copyErrorText(e.what(), error, capacity);
  } catch (...) {
    copyErrorText("unknown exception", error, capacity);
  }
  return nullptr;
}

}  // namespace stylet
