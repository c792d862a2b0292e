// A table declared once (maic/table_rows.hpp): the Schema and the Table come from one list of
// columns, so their names, types and units agree by construction; the columns keep the order they
// were declared in, a derived row adds its own after its base's, and a table built this way is
// the same as one built column by column.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "maic/table.hpp"
#include "maic/table_rows.hpp"

using maic::ColumnType;
using maic::Table;
using maic::TableRows;

namespace {

struct Hit {
  std::string pair;
  double speed = 0;
  std::int64_t id = 0;
  bool stuck = false;
};

struct TimedHit : Hit {
  double t = 0;
};

TableRows<Hit> hit_rows() {
  return TableRows<Hit>()
      .add("pair", "1", "species pair", &Hit::pair)
      .add("speed", "m/s", "impact speed", &Hit::speed)
      .add("id", "1", "particle", &Hit::id)
      .add("stuck", "1", "1 when it stuck", &Hit::stuck)
      .add("energy", "J", "a function of the row", [](const Hit& h) { return h.speed * h.speed; });
}

}  // namespace

TEST(TableRows, SchemaAndTableComeFromOneList) {
  const TableRows<Hit> rows = hit_rows();
  const maic::Schema s = rows.schema("hits", "one row per impact");
  EXPECT_EQ(s.name, "hits");
  EXPECT_EQ(s.doc, "one row per impact");
  ASSERT_EQ(s.columns.size(), 5u);
  EXPECT_EQ(s.columns[0].type, ColumnType::String);
  EXPECT_EQ(s.columns[1].unit, "m/s");
  EXPECT_EQ(s.columns[1].doc, "impact speed");
  EXPECT_EQ(s.columns[2].type, ColumnType::Int64);
  EXPECT_EQ(s.columns[3].type, ColumnType::Int64);  // a bool is 0 or 1
  EXPECT_EQ(s.columns[4].type, ColumnType::Float64);

  const std::vector<Hit> hits = {{"host-host", 0.5, 7, true}, {"magnet-host", 2.0, 9, false}};
  const Table t = rows.table(hits);
  Table expected;
  expected.add("pair", std::vector<std::string>{"host-host", "magnet-host"})
      .add("speed", "m/s", std::vector<double>{0.5, 2.0})
      .add("id", "1", std::vector<std::int64_t>{7, 9})
      .add("stuck", "1", std::vector<std::int64_t>{1, 0})
      .add("energy", "J", std::vector<double>{0.25, 4.0});
  EXPECT_EQ(t, expected);
  EXPECT_TRUE(maic::schema_violations(t, s).empty());
}

TEST(TableRows, NoRowsGiveTypedEmptyColumnsAndOneRowABracedList) {
  const TableRows<Hit> rows = hit_rows();
  const Table empty = rows.table(std::vector<Hit>{});
  EXPECT_EQ(empty.rows(), 0u);
  ASSERT_EQ(empty.num_columns(), 5u);
  EXPECT_TRUE(empty.i64("id").empty());
  EXPECT_TRUE(maic::schema_violations(empty, rows.schema("hits", "")).empty());
  const Table one = rows.table({Hit{"host-wall", 1.5, -1, false}});
  EXPECT_EQ(one.rows(), 1u);
  EXPECT_EQ(one.i64("id")[0], -1);
}

TEST(TableRows, ADerivedRowAddsItsColumnsAfterTheBase) {
  const TableRows<Hit> base = hit_rows();
  const TableRows<TimedHit> rows =
      TableRows<TimedHit>().add(base).add("t", "s", "time of the hit", &TimedHit::t);
  ASSERT_EQ(rows.columns().size(), base.columns().size() + 1);
  for (std::size_t c = 0; c < base.columns().size(); ++c)
    EXPECT_EQ(rows.columns()[c].name, base.columns()[c].name);
  TimedHit h;
  h.pair = "host-host", h.speed = 3, h.t = 0.25;
  const Table t = rows.table({h});
  EXPECT_EQ(t.columns().back().name(), "t");
  EXPECT_EQ(t.f64("t")[0], 0.25);
  EXPECT_EQ(t.f64("energy")[0], 9.0);
  // the base's schema accepts the derived table: its columns are there, with the same units
  EXPECT_TRUE(maic::schema_violations(t, base.schema("hits", "")).empty());
}

TEST(TableRows, AStringColumnHasNoUnit) {
  EXPECT_THROW(TableRows<Hit>().add("pair", "m", "", &Hit::pair), std::invalid_argument);
}
