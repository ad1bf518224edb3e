#pragma once
/// @file
/// An output path that names one of the command's inputs (the same file through another spelling, a symbolic
/// or a hard link) would overwrite what is being read: refused before anything is opened for writing.

#include <filesystem>
#include <string>
#include <vector>

namespace stylet {

struct NamedInput {
  std::filesystem::path path;
  std::string role;  ///< "the camera file", "an image of --images", ...
};

/// Throws CommandInputError ("--out X is the camera file (Y): ...") when `output` is any of `inputs`.
void refuseOutputThatIsAnInput(const std::string& option, const std::filesystem::path& output,
                               const std::vector<NamedInput>& inputs);

}  // namespace stylet
