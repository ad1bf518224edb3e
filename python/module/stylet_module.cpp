// stylet._stylet: the compiled core of the Python package.

#include <pybind11/pybind11.h>

#include "apps/io/run_folder.hpp"
#include "apps/run/log_columns.hpp"
#include "apps/scenario/scenario.hpp"
#include "apps/stylet_version.hpp"
#include "common/checked_output.hpp"
#include "plugins/include/stylet/plugin_api.h"
#include "plugins/plugin_loader.hpp"
#include "python/module/bindings.hpp"
#include "simulation/plant_driver.hpp"
#include "simulation/safe_plant.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_stylet, m) {
  m.doc() = "The compiled core of the stylet package; use the names of `stylet` itself.";
  m.attr("__version__") = stylet::kStyletVersion;
  m.attr("git_commit") = stylet::kStyletGitCommit;
  m.attr("plugin_abi_version") = STYLET_PLUGIN_ABI_VERSION;
  // The host's errors, each as its own Python type; python/stylet/__init__.py turns them into its public
  // exceptions.
  py::register_exception<stylet::ScenarioError>(m, "_ScenarioProblems");
  py::register_exception<stylet::PluginLoadError>(m, "_PluginLoadError");
  py::register_exception<stylet::SafetyStop>(m, "_SafetyStop");
  py::register_exception<stylet::PlantError>(m, "_PlantError");
  py::register_exception<stylet::RunFolderError>(m, "_RunFolderError");
  py::register_exception<stylet::OutputError>(m, "_OutputError");
  py::register_exception<stylet::LogColumnsError>(m, "_LogColumnsError");
  stylet::python::bindRuns(m);
  stylet::python::bindStepping(m);
}
