#include "results.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <fmt/format.h>

#include <variant>

#include "errors.hpp"
#include "maic/suggest.hpp"
#include "provenance_tables.hpp"

namespace py = pybind11;

namespace maic::python {

namespace {

// A column's values: numbers as a numpy array (a copy: the file's data outlive no Python
// object), text as a list of str.
template <class T>
py::object values(const std::vector<T>& v) {
  if constexpr (std::is_same_v<T, std::string>)
    return py::cast(v);
  else
    return py::array_t<T>(static_cast<py::ssize_t>(v.size()), v.data());
}

template <class Data>
py::object column_values(const Data& data) {
  return std::visit([](const auto& v) { return values(v); }, data);
}

std::vector<std::string> keys(const auto& map) {
  std::vector<std::string> out;
  for (const auto& [k, v] : map) out.push_back(k);
  return out;
}

}  // namespace

ResultsFile::ResultsFile(const std::string& file) : path_(file), nodes_(h5::read_nodes(file)) {}

py::list ResultsFile::nodes() const {
  return py::cast(keys(nodes_));
}

py::list ResultsFile::ports(const std::string& node) const {
  const auto it = nodes_.find(node);
  if (it == nodes_.end())
    throw Error(fmt::format("{} has no node '{}'{}; it has: {}", path_, node,
                            did_you_mean(node, keys(nodes_)), fmt::join(keys(nodes_), ", ")));
  py::list out;
  for (const auto& [port, d] : it->second)
    out.append(py::make_tuple(port, std::holds_alternative<Scalar>(d) ? "scalar" : "table"));
  return out;
}

const Datum& ResultsFile::datum(const std::string& node, const std::string& port) const {
  ports(node);  // a missing node is an error that names the ones there are
  const h5::DatumMap& outputs = nodes_.at(node);
  const auto it = outputs.find(port);
  if (it == outputs.end())
    throw Error(fmt::format("node '{}' has no output '{}' in {}{}; it has: {}", node, port, path_,
                            did_you_mean(port, keys(outputs)), fmt::join(keys(outputs), ", ")));
  return it->second;
}

py::dict ResultsFile::table(const std::string& node, const std::string& port) const {
  const auto* t = std::get_if<Table>(&datum(node, port));
  if (!t)
    throw Error(fmt::format("{}.{} is a scalar, not a table: read it with .scalar()", node, port));
  py::list columns;
  for (const Column& c : t->columns())
    columns.append(py::make_tuple(c.name(), c.unit(), column_values(c.data())));
  py::dict out;
  out["columns"] = columns;
  out["meta"] = py::cast(t->meta);
  out["rows"] = t->rows();
  return out;
}

py::tuple ResultsFile::scalar(const std::string& node, const std::string& port) const {
  const auto* s = std::get_if<Scalar>(&datum(node, port));
  if (!s)
    throw Error(fmt::format("{}.{} is a table, not a scalar: read it with .table()", node, port));
  return py::make_tuple(s->value, s->unit);
}

py::dict ResultsFile::provenance() const {
  const h5::Provenance p = h5::read_provenance(path_);
  py::dict attrs;
  for (const auto& [name, value] : p.attrs)
    attrs[py::str(name)] = std::visit([](const auto& v) { return py::cast(v); }, value);
  py::dict tables;
  for (const h5::ProvTable& t : p.tables) {
    py::list columns;
    for (const h5::ProvColumn& c : t.columns)
      columns.append(py::make_tuple(c.name, c.unit, column_values(c.data)));
    tables[py::str(t.name)] = columns;
  }
  py::dict out;
  out["attrs"] = attrs;
  out["workflow"] = p.workflow;
  out["tables"] = tables;
  return out;
}

void bind_results(py::module_& m) {
  py::class_<ResultsFile>(m, "ResultsFile", "The data of one results.h5, read once")
      .def(py::init<const std::string&>(), py::arg("file"))
      .def_property_readonly("path", &ResultsFile::path)
      .def("nodes", &ResultsFile::nodes)
      .def("ports", &ResultsFile::ports, py::arg("node"))
      .def("table", &ResultsFile::table, py::arg("node"), py::arg("port"))
      .def("scalar", &ResultsFile::scalar, py::arg("node"), py::arg("port"))
      .def("provenance", &ResultsFile::provenance);
}

}  // namespace maic::python
