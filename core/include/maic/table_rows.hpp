// A table's columns declared once, each with how a row fills it: a component lists, per column,
// its name, unit and doc and the member of its row struct (or a function of the row) that gives
// the value. Both the Schema its port declares and the Table it outputs come from that one list,
// so a column cannot be named or given a unit in one and differently in the other. Like the rest
// of the core it knows nothing of what the columns mean.
//
//   struct Hit { std::string pair; double speed; };
//   const TableRows<Hit> hits = TableRows<Hit>()
//       .add("pair", "1", "species pair", &Hit::pair)
//       .add("speed", "m/s", "impact speed", &Hit::speed);
//   Port::table("hits", hits.schema("hits", "one row per impact"), "...");
//   ctx.set_output("hits", hits.table(rows));  // rows: any range of Hit
#pragma once

#include <concepts>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <ranges>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "maic/table.hpp"

namespace maic {

template <class Row>
class TableRows {
 public:
  // get: a pointer to a data member of Row, or anything callable on a const Row&. Its value
  // sets the column's type: a floating-point number is Float64, an integer or a bool Int64
  // (0 or 1), a string String. A string column's unit is "1" (Table stores no other).
  template <class Get>
  TableRows& add(std::string name, std::string unit, std::string doc, Get get) {
    using V = std::remove_cvref_t<std::invoke_result_t<const Get&, const Row&>>;
    Append append;
    ColumnType type;
    if constexpr (std::is_floating_point_v<V>) {
      type = ColumnType::Float64;
      append = [get](const Row& r, Column::Data& d) {
        std::get_if<std::vector<double>>(&d)->push_back(static_cast<double>(std::invoke(get, r)));
      };
    } else if constexpr (std::is_integral_v<V>) {
      type = ColumnType::Int64;
      append = [get](const Row& r, Column::Data& d) {
        std::get_if<std::vector<std::int64_t>>(&d)->push_back(
            static_cast<std::int64_t>(std::invoke(get, r)));
      };
    } else {
      static_assert(std::is_convertible_v<V, std::string_view>,
                    "a column holds a floating-point number, an integer or a string");
      type = ColumnType::String;
      append = [get](const Row& r, Column::Data& d) {
        std::get_if<std::vector<std::string>>(&d)->emplace_back(std::invoke(get, r));
      };
    }
    if (type == ColumnType::String && unit != "1")
      throw std::invalid_argument("column '" + name + "': a string column has unit \"1\"");
    specs_.push_back({std::move(name), type, std::move(unit), std::move(doc)});
    append_.push_back(std::move(append));
    return *this;
  }

  // Appends every column of `base`, in its order, for a Row that derives from base's row: a
  // shared schema's columns followed by a component's own.
  template <class Base>
  TableRows& add(const TableRows<Base>& base) {
    static_assert(std::derived_from<Row, Base>, "the row derives from the base's row");
    for (std::size_t c = 0; c < base.specs_.size(); ++c) {
      specs_.push_back(base.specs_[c]);
      append_.push_back([a = base.append_[c]](const Row& r, Column::Data& d) {
        a(static_cast<const Base&>(r), d);
      });
    }
    return *this;
  }

  const std::vector<ColumnSpec>& columns() const { return specs_; }

  Schema schema(std::string name, std::string doc) const {
    return Schema{std::move(name), specs_, std::move(doc)};
  }

  // Fills a table one row at a time, the columns in the order they were added: for rows too
  // many to hold as structs beside the table they become.
  class Writer {
   public:
    Writer(const TableRows& rows, std::size_t expected_rows) : rows_(&rows) {
      data_.reserve(rows.specs_.size());
      for (const ColumnSpec& s : rows.specs_) {
        data_.push_back(empty(s.type));
        std::visit([&](auto& v) { v.reserve(expected_rows); }, data_.back());
      }
    }
    void add(const Row& r) {
      for (std::size_t c = 0; c < data_.size(); ++c) rows_->append_[c](r, data_[c]);
    }
    Table table() && {
      Table t;
      for (std::size_t c = 0; c < data_.size(); ++c)
        t.add(Column(rows_->specs_[c].name, rows_->specs_[c].unit, std::move(data_[c])));
      return t;
    }

   private:
    const TableRows* rows_;
    std::vector<Column::Data> data_;
  };
  Writer writer(std::size_t expected_rows = 0) const { return Writer(*this, expected_rows); }

  // One row per element of `rows`.
  template <std::ranges::input_range Rows>
  Table table(const Rows& rows) const {
    std::size_t n = 0;
    if constexpr (std::ranges::sized_range<const Rows&>) n = std::ranges::size(rows);
    Writer w = writer(n);
    for (const Row& r : rows) w.add(r);
    return std::move(w).table();
  }
  Table table(std::initializer_list<Row> rows) const {
    return table<std::initializer_list<Row>>(rows);
  }

 private:
  template <class>
  friend class TableRows;
  using Append = std::function<void(const Row&, Column::Data&)>;

  static Column::Data empty(ColumnType t) {
    switch (t) {
      case ColumnType::Int64:
        return std::vector<std::int64_t>{};
      case ColumnType::String:
        return std::vector<std::string>{};
      default:
        return std::vector<double>{};
    }
  }

  std::vector<ColumnSpec> specs_;
  std::vector<Append> append_;
};

}  // namespace maic
