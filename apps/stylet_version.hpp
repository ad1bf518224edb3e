#pragma once
/// @file
/// The version of stylet and the git commit it was built from ("-dirty" when the tree had changes), for
/// `stylet --version` and summary.json.

namespace stylet {

extern const char* const kStyletVersion;
extern const char* const kStyletGitCommit;

}  // namespace stylet
