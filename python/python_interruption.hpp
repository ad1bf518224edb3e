#pragma once
/// @file
/// The Python side of an interrupted run (python/python_interruption.cpp implements the host's
/// apps/io/interruption.hpp on Python's signal handling).

namespace stylet {

/// With the GIL held, after a run: if the run was interrupted, sets the Python error that interrupted it
/// (KeyboardInterrupt, as a rule), clears the request and returns true (the caller raises
/// pybind11::error_already_set).
bool restorePythonInterruption();

}  // namespace stylet
