#include "maic/table.hpp"

#include <fmt/format.h>

#include "maic/errors.hpp"
#include "maic/units.hpp"
#include "maic/validity.hpp"

namespace maic {

std::string_view column_type_name(ColumnType t) {
  switch (t) {
    case ColumnType::Float64:
      return "float64";
    case ColumnType::Int64:
      return "int64";
    case ColumnType::String:
      return "string";
  }
  return "?";
}

Column::Column(std::string name, std::string unit, Data data)
    : name_(std::move(name)), unit_(unit.empty() ? "1" : std::move(unit)), data_(std::move(data)) {}

std::size_t Column::size() const {
  return std::visit([](const auto& v) { return v.size(); }, data_);
}

Table& Table::add(Column column) {
  if (has(column.name()))
    throw Error(fmt::format("table already has a column '{}'", column.name()));
  if (!columns_.empty() && column.size() != rows())
    throw Error(fmt::format("column '{}' has {} rows, the table has {}", column.name(),
                            column.size(), rows()));
  columns_.push_back(std::move(column));
  return *this;
}

Table& Table::add(std::string name, std::string unit, std::vector<double> values) {
  return add(Column(std::move(name), std::move(unit), std::move(values)));
}
Table& Table::add(std::string name, std::string unit, std::vector<std::int64_t> values) {
  return add(Column(std::move(name), std::move(unit), std::move(values)));
}
Table& Table::add(std::string name, std::vector<std::string> values) {
  return add(Column(std::move(name), "1", std::move(values)));
}

std::size_t Table::rows() const {
  return columns_.empty() ? 0 : columns_.front().size();
}

const Column* Table::find(std::string_view name) const {
  for (const auto& c : columns_)
    if (c.name() == name) return &c;
  return nullptr;
}

const Column& Table::column(std::string_view name) const {
  if (const Column* c = find(name)) return *c;
  throw Error(fmt::format("table has no column '{}'", name));
}

template <class T>
static const std::vector<T>& typed(const Column& c, ColumnType want) {
  if (auto* v = std::get_if<std::vector<T>>(&c.data())) return *v;
  throw Error(fmt::format("column '{}' is {}, not {}", c.name(), column_type_name(c.type()),
                          column_type_name(want)));
}

const std::vector<double>& Table::f64(std::string_view name) const {
  return typed<double>(column(name), ColumnType::Float64);
}
const std::vector<std::int64_t>& Table::i64(std::string_view name) const {
  return typed<std::int64_t>(column(name), ColumnType::Int64);
}
const std::vector<std::string>& Table::str(std::string_view name) const {
  return typed<std::string>(column(name), ColumnType::String);
}

const ColumnSpec* Schema::find(std::string_view column) const {
  for (const auto& c : columns)
    if (c.name == column) return &c;
  return nullptr;
}

static bool units_match(const std::string& a, const std::string& b) {
  try {
    return same_unit(a, b);
  } catch (const UnitError&) {
    return a == b;
  }
}

std::vector<std::string> schema_violations(const Table& table, const Schema& schema) {
  std::vector<std::string> out;
  for (const auto& spec : schema.columns) {
    const Column* c = table.find(spec.name);
    if (!c) {
      out.push_back(fmt::format("missing column '{}' [{}]", spec.name, spec.unit));
    } else if (c->type() != spec.type) {
      out.push_back(fmt::format("column '{}' is {}, expected {}", spec.name,
                                column_type_name(c->type()), column_type_name(spec.type)));
    } else if (!units_match(c->unit(), spec.unit)) {
      out.push_back(
          fmt::format("column '{}' has unit '{}', expected '{}'", spec.name, c->unit(), spec.unit));
    }
  }
  return out;
}

std::vector<std::string> schema_mismatch(const Schema& provided, const Schema& required) {
  std::vector<std::string> out;
  if (required.accepts_any()) return out;
  if (provided.accepts_any()) {
    // Any table may come out; whether it fits is checked when it arrives (InstanceContext::run).
    return out;
  }
  for (const auto& spec : required.columns) {
    const ColumnSpec* p = provided.find(spec.name);
    if (!p)
      out.push_back(fmt::format("it lacks column '{}' [{}]", spec.name, spec.unit));
    else if (p->type != spec.type)
      out.push_back(fmt::format("column '{}' is {} there, {} here", spec.name,
                                column_type_name(p->type), column_type_name(spec.type)));
    else if (!units_match(p->unit, spec.unit))
      out.push_back(
          fmt::format("column '{}' is in '{}' there, '{}' here", spec.name, p->unit, spec.unit));
  }
  return out;
}

Table concatenate(const std::vector<Table>& parts) {
  if (parts.empty()) return {};
  Table out = parts.front();
  for (std::size_t p = 1; p < parts.size(); ++p) {
    const Table& t = parts[p];
    if (t.num_columns() != out.num_columns())
      throw Error(fmt::format("cannot concatenate tables with {} and {} columns", out.num_columns(),
                              t.num_columns()));
    for (std::size_t i = 0; i < t.num_columns(); ++i) {
      const Column& src = t.columns()[i];
      const Column& dst = out.columns()[i];
      if (src.name() != dst.name() || src.type() != dst.type() || src.unit() != dst.unit())
        throw Error(fmt::format(
            "cannot concatenate: column {} is '{}' [{}] in one part and '{}' [{}] in another", i,
            dst.name(), dst.unit(), src.name(), src.unit()));
    }
  }
  // Rebuild column by column so each vector grows once.
  Table joined;
  joined.meta = out.meta;
  // the validity ranges of the parts join as their union (maic/validity.hpp)
  for (std::size_t p = 1; p < parts.size(); ++p)
    for (const auto& [key, text] : parts[p].meta) {
      if (key.rfind("valid_range:", 0) != 0) continue;
      const std::string q = key.substr(12);
      const auto mine = valid_range(joined, q), theirs = valid_range(parts[p], q);
      if (!mine) {
        joined.meta[key] = text;
      } else if (theirs && theirs->unit == mine->unit) {
        set_valid_range(joined, q,
                        {std::min(mine->lo, theirs->lo), std::max(mine->hi, theirs->hi), mine->unit,
                         mine->why});
      }
    }
  for (std::size_t i = 0; i < out.num_columns(); ++i) {
    Column::Data data = out.columns()[i].data();
    std::visit(
        [&](auto& vec) {
          using V = std::decay_t<decltype(vec)>;
          for (std::size_t p = 1; p < parts.size(); ++p) {
            const auto& more = std::get<V>(parts[p].columns()[i].data());
            vec.insert(vec.end(), more.begin(), more.end());
          }
        },
        data);
    joined.add(Column(out.columns()[i].name(), out.columns()[i].unit(), std::move(data)));
  }
  return joined;
}

}  // namespace maic
