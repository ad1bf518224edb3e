#pragma once
/// @file
/// SHA-256 (FIPS 180-4) of bytes and of files, as lowercase hex: summary.json records the plugins' digests,
/// so two runs can show they used the same controller binary.

#include <cstddef>
#include <cstdint>
#include <string>

namespace stylet {

std::string sha256Hex(const std::uint8_t* data, std::size_t size);
/// Throws std::runtime_error naming the file when it cannot be read.
std::string sha256OfFile(const std::string& path);

}  // namespace stylet
