// The entry point the core's registry calls for a plugin file <library>.py (registry.cpp):
// the interpreter started once (or the caller's, under `import maic`), the module imported from
// its file under a private name, its COMPONENTS declared (declare.cpp).
#include <fmt/format.h>

#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>

#include "bridge.hpp"

namespace maic::python {

std::string read_text(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

namespace {

// A table handed to Python: a dict of columns with the units and metadata beside them. Defined
// in a module of its own (not in __main__, which under `import maic` is the caller's).
constexpr const char* kSupport = R"(
class Table(dict):
    """A maic table: {column: numpy array or list of str}, with .units and .meta."""
    def __init__(self, columns, units, meta):
        super().__init__(columns)
        self.units = units
        self.meta = meta
)";

void define_support() {
  py::module_ types = py::module_::import("types");
  py::object m = types.attr("ModuleType")("_maic_bridge");
  py::exec(kSupport, m.attr("__dict__"));
  py::module_::import("sys").attr("modules")["_maic_bridge"] = m;
}

void start_interpreter() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (!Py_IsInitialized()) {
      py::initialize_interpreter(false);  // maic keeps its own Ctrl-C handling
      define_support();
      PyEval_SaveThread();  // the workers take the GIL when they run a component
      return;
    }
    py::gil_scoped_acquire gil;  // under `import maic`: the caller's interpreter
    define_support();
  });
}

Library load(const std::string& file) {
  const std::string library = std::filesystem::path(file).stem().string();
  py::gil_scoped_acquire gil;
  py::object module;
  try {
    py::module_ util = py::module_::import("importlib.util");
    py::object spec = util.attr("spec_from_file_location")("_maic_components_" + library, file);
    module = util.attr("module_from_spec")(spec);
    spec.attr("loader").attr("exec_module")(module);
  } catch (py::error_already_set& e) {
    throw Error(fmt::format("{}: importing it raised {}", file, describe_python_error(e)));
  }
  if (!py::hasattr(module, "COMPONENTS") || !py::isinstance<py::list>(module.attr("COMPONENTS")))
    throw Error(file +
                ": declares no COMPONENTS list (docs/writing-plugins.md, \"Components in "
                "Python\")");
  Library lib;
  lib.name = library;
  lib.version = py::hasattr(module, "VERSION") ? py::str(module.attr("VERSION")).cast<std::string>()
                                               : std::string("0");
  try {
    for (const auto& d : module.attr("COMPONENTS")) {
      if (!py::isinstance<py::dict>(d)) throw Error(file + ": a COMPONENTS entry is not a dict");
      lib.components.push_back(declare(d.cast<py::dict>(), library, file));
    }
  } catch (py::error_already_set& e) {
    throw Error(fmt::format("{}: {}", file, describe_python_error(e)));
  } catch (const py::cast_error& e) {
    throw Error(fmt::format("{}: a field of the wrong type in COMPONENTS ({})", file, e.what()));
  }
  module.release();  // kept for the life of the process, as a C++ plugin's code is
  return lib;
}

}  // namespace

}  // namespace maic::python

// Returns the library, or null with the reason in *error. Each file is loaded once.
extern "C" __attribute__((visibility("default"))) const maic::Library* maic_python_library(
    const char* file, std::string* error) {
  static std::mutex mu;
  std::lock_guard lock(mu);
  try {
    maic::python::start_interpreter();
    return new maic::Library(maic::python::load(file));  // lives as long as the process
  } catch (const std::exception& e) {
    *error = e.what();
    return nullptr;
  }
}
