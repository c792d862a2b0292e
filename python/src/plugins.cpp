#include "plugins.hpp"

#include <fmt/format.h>
#include <pybind11/stl.h>

#include <map>

#include "plugins_command.hpp"
#include "registry.hpp"

namespace py = pybind11;

namespace maic::python {

namespace {

// A parameter as `maic plugins show` gives it: type, SI unit, default, doc.
py::dict param(const ParamSpec& p) {
  py::dict d;
  d["name"] = p.name;
  d["type"] = cli::param_type_text(p);
  d["unit"] = p.type == ParamType::Real ? cli::param_unit(p) : std::string();
  d["default"] = cli::param_default_text(p);
  d["doc"] = p.doc;
  return d;
}

// A port: a scalar with its unit, or a table with its schema's columns.
py::dict port(const PortSpec& p) {
  py::dict d;
  d["name"] = p.name;
  d["kind"] = p.kind == PortKind::Scalar ? "scalar" : "table";
  d["doc"] = p.doc;
  if (p.kind == PortKind::Scalar) {
    d["unit"] = p.dimension.si_unit();
    return d;
  }
  d["schema"] = p.schema.name;
  d["optional"] = p.is_optional;
  py::list columns;
  for (const auto& c : p.schema.columns) {
    py::dict col;
    col["name"] = c.name;
    col["type"] = std::string(column_type_name(c.type));
    col["unit"] = c.unit;
    col["doc"] = c.doc;
    columns.append(col);
  }
  d["columns"] = columns;
  return d;
}

py::dict component(const Component& c) {
  py::dict d;
  d["name"] = c.name;
  d["version"] = c.version;
  d["doc"] = c.doc;
  py::list params, inputs, outputs;
  for (const auto& p : c.params) params.append(param(p));
  for (const auto& p : c.inputs) inputs.append(port(p));
  for (const auto& p : c.outputs) outputs.append(port(p));
  d["params"] = params;
  d["inputs"] = inputs;
  d["outputs"] = outputs;
  return d;
}

}  // namespace

py::list plugins(const std::vector<std::string>& plugin_path) {
  Registry registry(Registry::compose_search_path({plugin_path.begin(), plugin_path.end()}, {}));
  registry.load_all();
  for (const auto& p : registry.problems()) fmt::print(stderr, "warning: {}\n", p);
  std::map<std::string, py::dict> libraries;  // by name, each with its components in name order
  for (const auto& [name, ref] : registry.components()) {
    py::dict& lib = libraries[ref.library->library->name];
    if (!lib.contains("name")) {
      lib["name"] = ref.library->library->name;
      lib["version"] = ref.library->library->version;
      lib["path"] = ref.library->path.string();
      lib["components"] = py::list();
    }
    lib["components"].cast<py::list>().append(component(*ref.component));
  }
  py::list out;
  for (auto& [name, lib] : libraries) out.append(lib);
  return out;
}

}  // namespace maic::python
