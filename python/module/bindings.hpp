#pragma once
/// @file
/// The parts of the compiled core of the Python package (module `stylet._stylet`): scenarios, runs and their
/// logs (bind_runs.cpp); the plant and the controller step by step (bind_stepping.cpp). The pure-Python
/// layer (python/stylet/__init__.py) wraps them in the public API.

#include <pybind11/pybind11.h>

namespace stylet::python {

void bindRuns(pybind11::module_& m);
void bindStepping(pybind11::module_& m);

}  // namespace stylet::python
