#pragma once
/// @file
/// Before an input is opened: it must be a regular file. Opening a FIFO blocks until someone writes into it,
/// a folder reads as an error deep inside a parser, and /dev/zero never ends.

#include <filesystem>
#include <string>

namespace stylet {

/// Why `file` cannot be read as an input ("no such file", "is a folder", "is not a regular file (a FIFO, a
/// device or a socket)"), or empty when it is a regular file (links followed).
std::string regularInputFileProblem(const std::filesystem::path& file);

}  // namespace stylet
