#pragma once
/// @file
/// Before an input is opened: it must be a regular file. Opening a FIFO blocks until someone writes into it,
/// a folder reads as an error deep inside a parser, and /dev/zero never ends.

#include <filesystem>
#include <fstream>
#include <string>

namespace stylet {

/// Why `file` cannot be read as an input ("no such file", "is a folder", "is not a regular file (a FIFO, a
/// device or a socket)"), or empty when it is a regular file (links followed).
std::string regularInputFileProblem(const std::filesystem::path& file);

/// The file opened for reading when it is a regular file; otherwise a stream that is not open (`!in`), so the
/// caller's "cannot be read" path takes it instead of a read that waits on a FIFO for ever.
std::ifstream openRegularInputFile(const std::filesystem::path& file, std::ios::openmode mode = std::ios::in);

}  // namespace stylet
