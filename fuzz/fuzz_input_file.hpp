#pragma once
/// @file
/// The fuzz targets read files, as the command does: each input is written to a file of this process first.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

namespace stylet::fuzz {

/// The folder of this process's input files (under /tmp).
inline const std::filesystem::path& inputFolder() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path d =
        std::filesystem::temp_directory_path() / ("stylet_fuzz_" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

/// Writes data to a file named `name` in `dir` (default: inputFolder()) and returns its path.
inline std::filesystem::path writeInputFile(const uint8_t* data, std::size_t size, const char* name,
                                            const std::filesystem::path& dir = inputFolder()) {
  const std::filesystem::path file = dir / name;
  if (FILE* f = std::fopen(file.c_str(), "wb")) {
    if (size > 0) std::fwrite(data, 1, size, f);
    std::fclose(f);
  }
  return file;
}

/// True if the input names a shared library: the fuzzer must not make the loader dlopen arbitrary files.
inline bool namesASharedLibrary(const uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  return text.find(".so") != std::string::npos;
}

}  // namespace stylet::fuzz
