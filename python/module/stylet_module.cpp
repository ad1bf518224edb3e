// stylet._stylet: the compiled core of the Python package.

#include <dlfcn.h>
#include <pybind11/pybind11.h>

#include <filesystem>

#include "apps/io/host_module.hpp"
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

namespace {

// The folders the package's plugins and media module are in: the installed tree's (relative to this module's
// own file, so a tree installed anywhere works) and the build tree's. The stylet executable finds them beside
// itself; python3 is elsewhere.
void addPackageSearchDirectories() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&addPackageSearchDirectories), &info) == 0 || !info.dli_fname) return;
  const std::filesystem::path package = std::filesystem::path(info.dli_fname).parent_path();
  for (const std::filesystem::path& dir : {(package / STYLET_PYTHON_RELATIVE_PLUGIN_DIR).lexically_normal(),
                                           std::filesystem::path(STYLET_BUILD_PLUGIN_DIR)}) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) continue;
    stylet::addPluginSearchDirectory(dir);
    stylet::addHostModuleDirectory(dir);
  }
}

}  // namespace

PYBIND11_MODULE(_stylet, m) {
  addPackageSearchDirectories();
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
