#pragma once
/// @file
/// Ctrl-C and SIGTERM: the first one asks the run to stop at the next step boundary (the plant released, the
/// log closed, the summary marked interrupted); a second one ends the process at once. Exit codes follow the
/// shells' convention: 130 for SIGINT, 143 for SIGTERM.

namespace stylet {

/// Installs the handlers (once; later calls do nothing).
void installInterruptionHandlers();
/// For a command with no plant to release and nothing half-written (it writes its output at the end, whole):
/// from now on the first SIGINT or SIGTERM ends the process at once, with 130 or 143, even inside a long
/// computation that checks for nothing.
void makeInterruptionImmediate();
/// True once SIGINT or SIGTERM arrived.
bool interruptionRequested();
/// 128 + the signal that arrived, or 0.
int interruptionExitCode();
/// "interrupted by SIGINT" or "interrupted by SIGTERM".
const char* interruptionText();

}  // namespace stylet
