#pragma once
/// @file
/// Ctrl-C and SIGTERM: the first one asks the run to stop at the next step boundary (the plant released, the
/// log closed, the summary marked interrupted); a second one ends the process at once. Exit codes follow the
/// shells' convention: 130 for SIGINT, 143 for SIGTERM.

namespace stylet {

/// Installs the handlers (once; later calls do nothing).
void installInterruptionHandlers();
/// True once SIGINT or SIGTERM arrived.
bool interruptionRequested();
/// 128 + the signal that arrived, or 0.
int interruptionExitCode();
/// "interrupted by SIGINT" or "interrupted by SIGTERM".
const char* interruptionText();

}  // namespace stylet
