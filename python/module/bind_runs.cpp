// Scenarios, whole runs and the files a run leaves, for the Python package.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <thread>

#include "apps/io/run_folder.hpp"
#include "apps/run/log_columns.hpp"
#include "apps/run/scenario_runner.hpp"
#include "apps/scenario/scenario.hpp"
#include "python/module/bindings.hpp"
#include "python/python_interruption.hpp"

namespace py = pybind11;

namespace stylet::python {
namespace {

using ScenarioPointer = std::shared_ptr<Scenario>;

// A text column's cells into a NumPy array of fixed-width strings (no Python object per row): each cell's
// characters and then its padding, so that every byte is written once.
void fillTextArray(const TextColumn& texts, std::size_t width, char32_t* cells) {
  for (std::size_t i = 0; i < texts.size(); ++i) {
    const std::string_view text = texts[i].view();
    char32_t* cell = cells + i * width;
    for (std::size_t j = 0; j < text.size(); ++j) cell[j] = static_cast<unsigned char>(text[j]);
    std::fill(cell + text.size(), cell + width, U'\0');
  }
}

// The columns of a CSV file the host writes (log.csv, centerline.csv), by name. The numeric columns' arrays
// take their storage (no copy); the text columns' arrays are filled two at a time without the GIL.
py::dict readColumns(const std::string& file) {
  std::vector<LogColumn> columns;
  {
    py::gil_scoped_release release;
    columns = readLogColumns(file);
  }
  py::dict out;
  // The text arrays' storage is one block of fresh memory too (huge pages when large, as for the numbers),
  // a stretch an array, each array keeping the block alive.
  std::vector<std::size_t> widths(columns.size(), 1);
  std::size_t text_bytes = 0;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (!columns[i].text) continue;
    for (const TextCell& t : columns[i].texts) widths[i] = std::max(widths[i], t.view().size());
    text_bytes += columns[i].texts.size() * widths[i] * sizeof(char32_t);
  }
  const auto text_memory = std::make_shared<const ColumnMemory>(text_bytes);
  const auto keepAlive = [](std::shared_ptr<const ColumnMemory> memory) {
    return py::capsule(new std::shared_ptr<const ColumnMemory>(std::move(memory)),
                       [](void* p) { delete static_cast<std::shared_ptr<const ColumnMemory>*>(p); });
  };
  struct TextFill {
    const LogColumn* column;
    std::size_t width;
    char32_t* cells;
    std::size_t offset, bytes;  // the cells' stretch of text_memory
  };
  std::vector<TextFill> fills;
  std::size_t offset = 0;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    const LogColumn& c = columns[i];
    if (c.text) {
      auto* cells = reinterpret_cast<char32_t*>(static_cast<char*>(text_memory->data()) + offset);
      const std::size_t bytes = c.texts.size() * widths[i] * sizeof(char32_t);
      fills.push_back({&c, widths[i], cells, offset, bytes});
      offset += bytes;
      out[py::str(c.name)] = py::array(py::dtype("<U" + std::to_string(widths[i])),
                                       py::array::ShapeContainer{static_cast<py::ssize_t>(c.texts.size())},
                                       cells, keepAlive(text_memory));
    } else {  // every numeric column is a stretch of the log's numeric block
      out[py::str(c.name)] = py::array_t<double>(static_cast<py::ssize_t>(c.numbers.size()), c.numbers.data(),
                                                 keepAlive(c.numbers.memory()));
    }
  }
  {
    py::gil_scoped_release release;
    const auto fillEvery = [&fills, &text_memory](std::size_t first) {
      for (std::size_t i = first; i < fills.size(); i += 2) {
        text_memory->populate(fills[i].offset, fills[i].offset + fills[i].bytes);
        fillTextArray(fills[i].column->texts, fills[i].width, fills[i].cells);
      }
    };
    std::thread other;
    if (fills.size() > 1) other = std::thread(fillEvery, 1);
    fillEvery(0);
    if (other.joinable()) other.join();
  }
  return out;
}

ScenarioPointer load(const std::string& file, const std::vector<std::string>& overrides) {
  return std::make_shared<Scenario>(loadScenario(file, overrides));
}

// Runs the scenario into `out_dir` as `stylet run` does (plugins loaded, the folder claimed and written as
// the run goes), the GIL released while it runs. Ctrl-C stops it at the next step (the plant released) and
// raises KeyboardInterrupt here. Returns (state, reason).
py::tuple run(const ScenarioPointer& scenario, const std::string& out_dir) {
  RunReport report;
  {
    py::gil_scoped_release release;
    LoadedPlugins plugins = loadScenarioPlugins(*scenario);
    const RunFolder folder(out_dir, FolderClaim::exclusive, {scenario->source_file});
    report = runScenario(*scenario, plugins, folder, false);
  }
  if (restorePythonInterruption()) throw py::error_already_set();
  return py::make_tuple(report.state, report.reason);
}

}  // namespace

void bindRuns(py::module_& m) {
  py::class_<Scenario, ScenarioPointer>(m, "_Scenario")
      .def_readonly("source_file", &Scenario::source_file)
      .def_readonly("name", &Scenario::name)
      .def_readonly("description", &Scenario::description)
      .def_readonly("mode", &Scenario::mode)
      .def_readonly("sample_time_s", &Scenario::sample_time_s)
      .def_readonly("steps", &Scenario::steps)
      .def_readonly("plant_driver", &Scenario::plant_driver)
      .def_readonly("controller_plugin", &Scenario::controller_plugin)
      .def_readonly("input_space", &Scenario::input_space)
      .def_readonly("sensor_type", &Scenario::sensor_type)
      .def_property_readonly("resolved_yaml", [](const Scenario& s) { return emitYaml(s.resolved); });
  m.def("_load_scenario", &load, py::arg("file"), py::arg("overrides"));
  m.def("_run", &run, py::arg("scenario"), py::arg("out_dir"));
  m.def("_read_columns", &readColumns, py::arg("file"));
}

}  // namespace stylet::python
