// uq.statistics: mean, sd and quantiles of a sampled output (engine/statistics.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <variant>
#include <vector>

#include "engine/statistics.hpp"
#include "plugin/common.hpp"

namespace maic::uq_plugin {

namespace {

// The estimates of one group of rows, appended to the output's columns.
struct Rows {
  std::vector<std::string> names;
  std::vector<double> v, lo, hi;
  std::vector<std::size_t> group;  // the group's first row in the input
};

void add_group(const RunContext& ctx, const std::vector<double>& y, std::size_t first, Rows& out) {
  const auto est = uq::summary_statistics(y, static_cast<int>(ctx.integer("bootstrap")),
                                          ctx.real("confidence"), ctx.seed());
  for (const auto& e : est) {
    out.names.push_back(e.name);
    out.v.push_back(e.value);
    out.lo.push_back(e.low);
    out.hi.push_back(e.high);
    out.group.push_back(first);
  }
}

void run_statistics(RunContext& ctx) {
  const Table t = selected_rows(ctx);
  const std::string& out = ctx.string("output");
  const std::string& by = ctx.string("group_by");
  const std::vector<double>& y = output_column(ctx, t);
  for (std::size_t i = 0; i < y.size(); ++i)
    if (!std::isfinite(y[i]))
      throw Error(fmt::format("input 'table': {}[{}] = {} is not a finite number", out, i, y[i]));
  if (y.empty()) throw Error("input 'table': no rows");
  if (!by.empty() && !t.has(by))
    throw Error(fmt::format("input 'table': no column '{}' (group_by)", by));
  // Groups in the order they first appear; a row's group is its value's text in `by`.
  std::vector<std::string> key(t.rows());
  if (!by.empty())
    for (std::size_t i = 0; i < t.rows(); ++i)
      key[i] =
          std::visit([&](const auto& v) { return fmt::format("{}", v[i]); }, t.column(by).data());
  std::vector<std::string> order;
  std::vector<std::vector<double>> ys;
  std::vector<std::size_t> first;
  for (std::size_t i = 0; i < t.rows(); ++i) {
    auto k = std::find(order.begin(), order.end(), key[i]);
    if (k == order.end()) {
      order.push_back(key[i]);
      ys.emplace_back();
      first.push_back(i);
      k = order.end() - 1;
    }
    ys[static_cast<std::size_t>(k - order.begin())].push_back(y[i]);
  }
  Rows rows;
  for (std::size_t g = 0; g < order.size(); ++g) add_group(ctx, ys[g], first[g], rows);
  const std::string unit = t.column(out).unit();
  Table r;
  if (!by.empty()) {  // the group's value, in the column's own type and unit
    const Column& c = t.column(by);
    r.add(Column(by, c.unit(),
                 std::visit(
                     [&](const auto& v) -> Column::Data {
                       std::decay_t<decltype(v)> g;
                       for (std::size_t i : rows.group) g.push_back(v[i]);
                       return g;
                     },
                     c.data())));
  }
  r.add("statistic", rows.names)
      .add("value", unit, rows.v)
      .add("low", unit, rows.lo)
      .add("high", unit, rows.hi);
  r.meta["output"] = out;
  r.meta["n"] = std::to_string(y.size() / std::max<std::size_t>(1, order.size()));
  if (!by.empty()) r.meta["group_by"] = by;
  r.meta["method"] =
      "sd with n - 1; quantiles type 7 (Hyndman & Fan 1996); low, high: bootstrap percentile "
      "interval at the confidence level";
  ctx.set_output("statistics", std::move(r));
  // The values analysed, for a histogram and an empirical CDF (maic report).
  Table values;
  if (!by.empty()) values.add(t.column(by));
  values.add(Column(out, unit, y));
  values.meta["output"] = out;
  if (!by.empty()) values.meta["group_by"] = by;
  ctx.set_output("values", std::move(values));
}

}  // namespace

Component statistics() {
  Component c = component(
      "uq.statistics",
      "Mean, standard deviation and 5/50/95 % quantiles of a sampled output, with intervals", '2');
  c.params = {
      where_param(),
      Param::string("output", "The column of the model output"),
      Param::string("group_by",
                    "A column whose values split the rows into groups, each summarised on its "
                    "own (e.g. t of coating.coverage's coverage table: the band of theta(t)); "
                    "empty: one group")
          .def(""),
      Param::integer("bootstrap", "Bootstrap resamples for the intervals (0: none)")
          .range(0, 100000)
          .def(1000),
      Param::real("confidence", dim::none, "Level of the bootstrap intervals")
          .range(0.5, 0.999)
          .def(0.95),
  };
  c.inputs = {
      Port::any_table("table", "The joined outputs of a sampled node (any design)").joins()};
  c.outputs = {Port::any_table("statistics",
                               "statistic (mean, sd, q05, q50, q95), value, low, "
                               "high in the output's unit; with group_by, per group"),
               Port::any_table("values",
                               "The values analysed (and their group), in the "
                               "input's row order")};
  c.run = run_statistics;
  c.validate = check_where;
  return c;
}

}  // namespace maic::uq_plugin
