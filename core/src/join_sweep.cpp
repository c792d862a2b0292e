#include "join_sweep.hpp"

#include <string>

namespace maic {

namespace {

// A swept parameter's value repeated over a table's rows.
Column sweep_column(const std::string& name, const ParamSpec& spec, const Value& v,
                    std::size_t rows) {
  switch (sweep_column_type(spec)) {
    case ColumnType::Float64:
      return Column(name, spec.dimension.si_unit(), std::vector<double>(rows, v.as_real()));
    case ColumnType::Int64:
      return Column(name, "1",
                    std::vector<std::int64_t>(
                        rows, v.kind() == Value::Kind::Bool ? v.as_bool() : v.as_int()));
    default:
      return Column(name, "1",
                    std::vector<std::string>(rows, v.is_string() ? v.as_string() : v.canonical()));
  }
}

}  // namespace

h5::DatumMap join_sweep(const PlanNode& node, const std::vector<h5::DatumMap>& parts) {
  if (!node.swept()) return parts.front();
  const Component& c = *node.ref.component;
  h5::DatumMap out;
  for (const auto& port : c.outputs) {
    std::vector<Table> tables;
    for (std::size_t i = 0; i < parts.size(); ++i) {
      const Datum& d = parts[i].at(port.name);
      Table t;
      if (const auto* s = std::get_if<Scalar>(&d)) {
        t.add(port.name, s->unit, std::vector<double>{s->value});
      } else {
        t = std::get<Table>(d);
      }
      tables.push_back(std::move(t));
    }
    for (std::size_t a = 0; a < node.sweep_names.size(); ++a) {
      const std::string& name = node.sweep_names[a];
      const ParamSpec& spec = *node.sweep_specs[a];
      // A component that already reports the swept value in a column of that name (every row
      // equal to the swept value) needs no second copy; any other column of that name keeps
      // its meaning and the swept value goes in "sweep.<name>".
      bool echoed = true;
      for (std::size_t i = 0; i < tables.size() && echoed; ++i) {
        const Column* col = tables[i].find(name);
        const Column expected = sweep_column(name, spec, node.sweep_point[i][a], tables[i].rows());
        echoed = col && col->type() == expected.type() && col->data() == expected.data();
      }
      const bool clash = !echoed && tables.front().has(name);
      for (std::size_t i = 0; i < tables.size(); ++i) {
        if (echoed) continue;
        Column col = sweep_column(name, spec, node.sweep_point[i][a], tables[i].rows());
        tables[i].add(Column(clash ? "sweep." + name : name, col.unit(), col.data()));
      }
    }
    out[port.name] = concatenate(tables);
  }
  return out;
}

}  // namespace maic
