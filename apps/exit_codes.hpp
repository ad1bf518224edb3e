#pragma once
/// @file
/// The exit codes of every `stylet` subcommand.

namespace stylet {

constexpr int kExitOk = 0;
constexpr int kExitRunStopped =
    1;  ///< a run stopped safely, failed while running, or a result could not be written
constexpr int kExitBadInput = 2;  ///< bad input or an output folder that cannot be used; nothing was run
// 130 and 143: interrupted by SIGINT or SIGTERM (interruptionExitCode()).

}  // namespace stylet
