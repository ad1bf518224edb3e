#pragma once
/// @file
/// Runs a gnuplot script inside a folder (plots are optional: a missing gnuplot is reported, not fatal).

#include <filesystem>
#include <string>

namespace stylet {

/// Runs `gnuplot script` with dir as working folder, output in <script>.log. Returns "" or what went wrong.
std::string runGnuplot(const std::filesystem::path& dir, const std::string& script);

/// Text made safe inside a single-quoted gnuplot string.
std::string gnuplotText(std::string text);

}  // namespace stylet
