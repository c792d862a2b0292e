// Running a component written in Python: its parameters (SI numbers, integers, booleans,
// strings) and inputs (tables as dicts of numpy arrays with their units, scalars as (value,
// unit)) go to run(params, inputs); what it returns (tables as {column: (array, unit)}, scalars
// as (value, unit)) is set on the output ports, where the core checks units and schemas as for
// a C++ component.
#include <fmt/format.h>

#include "bridge.hpp"

namespace maic::python {

namespace {

py::object table_to_python(const Table& t) {
  py::dict cols, units;
  for (const auto& c : t.columns()) {
    const py::str name(c.name());
    std::visit(
        [&](const auto& v) {
          using T = typename std::decay_t<decltype(v)>::value_type;
          if constexpr (std::is_same_v<T, std::string>)
            cols[name] = py::cast(v);
          else
            cols[name] = py::array_t<T>(static_cast<py::ssize_t>(v.size()), v.data());
        },
        c.data());
    units[name] = c.unit();
  }
  py::dict meta;
  for (const auto& [k, v] : t.meta) meta[py::str(k)] = v;
  // A dict of columns that also carries .units and .meta (kSupport in bridge.cpp).
  return py::module_::import("_maic_bridge").attr("Table")(cols, units, meta);
}

std::pair<double, std::string> quantity(const py::handle& v, const std::string& where) {
  if (py::isinstance<py::tuple>(v) && py::len(v) == 2)
    return {v.cast<py::tuple>()[0].cast<double>(),
            py::str(v.cast<py::tuple>()[1]).cast<std::string>()};
  if (py::isinstance<py::float_>(v) || py::isinstance<py::int_>(v)) return {v.cast<double>(), "1"};
  throw Error(where + ": expected (value, unit) or a number");
}

Table table_from_python(const py::handle& v, const std::string& where) {
  if (!py::isinstance<py::dict>(v))
    throw Error(where + ": a table is a dict {column: (values, unit)}");
  Table t;
  for (const auto& [k, col] : v.cast<py::dict>()) {
    const std::string name = py::str(k).cast<std::string>();
    py::handle values = col;
    std::string unit = "1";
    if (py::isinstance<py::tuple>(col) && py::len(col) == 2) {
      values = col.cast<py::tuple>()[0];
      unit = py::str(col.cast<py::tuple>()[1]).cast<std::string>();
    }
    const py::array a = py::array::ensure(values);
    if (a && a.dtype().kind() == 'i')
      t.add(name, unit, a.cast<std::vector<std::int64_t>>());
    else if (a && (a.dtype().kind() == 'f' || a.dtype().kind() == 'u' || a.dtype().kind() == 'b'))
      t.add(name, unit, py::array_t<double, py::array::forcecast>(a).cast<std::vector<double>>());
    else
      t.add(name, values.cast<std::vector<std::string>>());
  }
  return t;
}

}  // namespace

std::function<void(RunContext&)> make_run(py::function fn, const Component& c) {
  // The library lives as long as the process: the function is kept without a reference count
  // to drop (a Python object must not be released after the interpreter is gone).
  PyObject* f = fn.release().ptr();
  const std::vector<ParamSpec> params = c.params;
  const std::vector<PortSpec> inputs = c.inputs, outputs = c.outputs;
  const std::string name = c.name;
  return [f, params, inputs, outputs, name](RunContext& ctx) {
    py::gil_scoped_acquire gil;
    py::dict p, in;
    for (const ParamSpec& s : params) {
      if (!ctx.params().has(s.name)) continue;
      const py::str k(s.name);
      switch (s.type) {
        case ParamType::Real:
          p[k] = ctx.real(s.name);
          break;
        case ParamType::Integer:
          p[k] = ctx.integer(s.name);
          break;
        case ParamType::Boolean:
          p[k] = ctx.boolean(s.name);
          break;
        default:
          p[k] = ctx.string(s.name);
      }
    }
    for (const PortSpec& s : inputs) {
      if (!ctx.has_input(s.name)) continue;
      if (s.kind == PortKind::Scalar)
        in[py::str(s.name)] = py::make_tuple(ctx.scalar(s.name).value, ctx.scalar(s.name).unit);
      else
        in[py::str(s.name)] = table_to_python(ctx.table(s.name));
    }
    py::object out;
    try {
      out = py::reinterpret_borrow<py::function>(f)(p, in);
    } catch (py::error_already_set& e) {
      throw Error(fmt::format("{} raised {}", name, describe_python_error(e)));
    }
    if (!py::isinstance<py::dict>(out))
      throw Error(name + ": run must return a dict {output port: table or (value, unit)}");
    const py::dict od = out.cast<py::dict>();
    for (const PortSpec& s : outputs) {
      if (!od.contains(s.name.c_str())) continue;  // the core reports a missing output
      const std::string where = fmt::format("{}: output '{}'", name, s.name);
      const py::handle v = od[s.name.c_str()];
      if (s.kind == PortKind::Scalar) {
        auto [value, unit] = quantity(v, where);
        ctx.set_output(s.name, Scalar{value, unit});
      } else {
        ctx.set_output(s.name, table_from_python(v, where));
      }
    }
  };
}

std::string describe_python_error(const py::error_already_set& e) {
  try {
    py::module_ tb = py::module_::import("traceback");
    py::list lines = tb.attr("format_exception")(e.type(), e.value(), e.trace());
    std::string s;
    for (const auto& l : lines) s += l.cast<std::string>();
    while (!s.empty() && s.back() == '\n') s.pop_back();
    return s;
  } catch (...) {
    return e.what();
  }
}

}  // namespace maic::python
