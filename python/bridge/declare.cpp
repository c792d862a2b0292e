// Components written in Python (docs/writing-plugins.md, "Components in Python"): a module
// <library>.py in a plugin folder declares COMPONENTS, a list of dicts; this file turns one
// such dict into a maic::Component. Units are written as unit strings ("s", "m", "1"), as in
// workflows; the dimension of a real parameter, a scalar port or a column is that unit's.
#include "bridge.hpp"

#include <fmt/format.h>

namespace maic::python {

namespace {

std::string text(const py::dict& d, const char* key, const std::string& fallback = {}) {
  return d.contains(key) ? py::str(d[key]).cast<std::string>() : fallback;
}

// A misspelt key ("defualt") is an error, not a field silently left at its default.
void check_keys(const py::dict& d, std::initializer_list<const char*> allowed,
                const std::string& where) {
  for (const auto& [k, v] : d) {
    const std::string key = py::str(k).cast<std::string>();
    bool ok = false;
    std::string list;
    for (const char* a : allowed) {
      ok |= key == a;
      list += (list.empty() ? "" : ", ") + std::string(a);
    }
    if (!ok) throw Error(fmt::format("{}: unknown key '{}'; allowed: {}", where, key, list));
  }
}

Dimension dimension_of(const std::string& unit, const std::string& where) {
  try {
    return parse_unit(unit).dimension;
  } catch (const std::exception& e) {
    throw Error(fmt::format("{}: unit '{}': {}", where, unit, e.what()));
  }
}

ParamSpec param(const py::dict& d, const std::string& where) {
  const std::string name = text(d, "name"), type = text(d, "type", "real");
  const std::string at = fmt::format("{}, parameter '{}'", where, name);
  check_keys(d, {"name", "type", "unit", "default", "min", "max", "choices", "doc"}, at);
  const std::string doc = text(d, "doc");
  ParamSpec p;
  if (type == "real")
    p = Param::real(name, dimension_of(text(d, "unit", "1"), at), doc);
  else if (type == "integer")
    p = Param::integer(name, doc);
  else if (type == "boolean")
    p = Param::boolean(name, doc);
  else if (type == "string")
    p = Param::string(name, doc);
  else if (type == "choice")
    p = Param::choice(name, d["choices"].cast<std::vector<std::string>>(), doc);
  else
    throw Error(
        fmt::format("{}: type '{}'; allowed: real, integer, boolean, string, choice", at, type));
  if (d.contains("default")) {
    // as a workflow would write it: "300 s", 3, true, "fast"
    const py::handle v = d["default"];
    if (py::isinstance<py::bool_>(v))
      p.default_value = Value(v.cast<bool>());
    else if (py::isinstance<py::int_>(v) && type != "real")
      p.default_value = Value(v.cast<std::int64_t>());
    else if (py::isinstance<py::float_>(v) || py::isinstance<py::int_>(v))
      p.default_value = Value(v.cast<double>());
    else
      p.default_value = Value(py::str(v).cast<std::string>());
  }
  if (d.contains("min")) p.min = d["min"].cast<double>();
  if (d.contains("max")) p.max = d["max"].cast<double>();
  return p;
}

PortSpec port(const py::dict& d, const std::string& where) {
  const std::string name = text(d, "name"), doc = text(d, "doc");
  const std::string at = fmt::format("{}, port '{}'", where, name);
  check_keys(d, {"name", "columns", "scalar", "optional", "doc"}, at);
  PortSpec p;
  if (d.contains("scalar")) {
    p = Port::scalar(name, dimension_of(text(d, "scalar"), at), doc);
  } else if (d.contains("columns")) {
    Schema s;
    s.name = name;
    for (const auto& [col, unit] : d["columns"].cast<py::dict>()) {
      ColumnSpec c;
      c.name = py::str(col).cast<std::string>();
      c.unit = py::str(unit).cast<std::string>();
      if (c.unit == "text") {
        c.type = ColumnType::String;
        c.unit = "1";
      }
      dimension_of(c.unit, at + ", column '" + c.name + "'");
      s.columns.push_back(c);
    }
    p = Port::table(name, s, doc);
  } else {
    p = Port::any_table(name, doc);
  }
  if (d.contains("optional") && d["optional"].cast<bool>()) p.optional();
  return p;
}

}  // namespace

Component declare(const py::dict& d, const std::string& library, const std::string& file) {
  const std::string short_name = text(d, "name");
  const std::string where = fmt::format("{}: component '{}'", file, short_name);
  if (short_name.empty()) throw Error(file + ": a component without a 'name'");
  check_keys(d, {"name", "version", "doc", "params", "inputs", "outputs", "run"}, where);
  if (!d.contains("run") || !py::isinstance<py::function>(d["run"]))
    throw Error(where + ": 'run' must be a function run(params, inputs) -> outputs");
  Component c;
  c.name = library + "." + short_name;
  c.version = text(d, "version");
  c.doc = text(d, "doc");
  for (const auto& key : {"params", "inputs", "outputs"})
    if (d.contains(key) && !py::isinstance<py::list>(d[key]))
      throw Error(fmt::format("{}: '{}' must be a list of dicts", where, key));
  if (d.contains("params"))
    for (const auto& p : d["params"]) c.params.push_back(param(p.cast<py::dict>(), where));
  if (d.contains("inputs"))
    for (const auto& p : d["inputs"]) c.inputs.push_back(port(p.cast<py::dict>(), where));
  if (d.contains("outputs"))
    for (const auto& p : d["outputs"]) c.outputs.push_back(port(p.cast<py::dict>(), where));
  c.run = make_run(d["run"].cast<py::function>(), c);
  // The module's source joins the cache key: editing it reruns the component's nodes.
  c.cache_extra = [file](const Params&, const std::filesystem::path&) { return read_text(file); };
  return c;
}

}  // namespace maic::python
