// maic._maic: the compiled half of the Python package maic (python/maic/__init__.py is the
// documented API; docs/python.md).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "errors.hpp"
#include "maic/version.hpp"
#include "plugins.hpp"
#include "results.hpp"
#include "workflows.hpp"

namespace py = pybind11;
using namespace maic::python;

PYBIND11_MODULE(_maic, m) {
  m.doc() = "maic's core, for the Python package maic";
  m.attr("__version__") = MAIC_VERSION_STRING;
  register_translators();

  m.def(
      "validate",
      [](const std::string& path, const std::vector<std::string>& plugin_path, bool allow) {
        return validate({path, plugin_path, allow});
      },
      py::arg("path"), py::arg("plugin_path"), py::arg("allow_workflow_plugins"));
  m.def(
      "run",
      [](const std::string& path, const std::string& out, int jobs, int threads, bool no_cache,
         const std::string& cache, const std::vector<std::string>& plugin_path, bool allow,
         bool quiet, const std::string& command_line) {
        return run({path, plugin_path, allow},
                   {out, cache, jobs, threads, no_cache, quiet, command_line});
      },
      py::arg("path"), py::arg("out"), py::arg("jobs"), py::arg("threads"), py::arg("no_cache"),
      py::arg("cache"), py::arg("plugin_path"), py::arg("allow_workflow_plugins"), py::arg("quiet"),
      py::arg("command_line"));
  m.def("plugins", &plugins, py::arg("plugin_path"));
  bind_results(m);
}
