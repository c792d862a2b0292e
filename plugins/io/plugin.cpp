// The io library shipped with the core: tables from and to CSV files, and two tables stacked
// into one. The rules are in csv.hpp and concat.hpp; this layer only turns parameters into paths
// and tables into ports.
#include <fmt/format.h>

#include <filesystem>
#include <string>
#include <vector>

#include "concat.hpp"
#include "csv.hpp"
#include "maic/plugin.hpp"
#include "maic/record.hpp"
#include "maic/schemas/meta.hpp"
#include "maic/schemas/registry.hpp"

namespace {

using namespace maic;
namespace fs = std::filesystem;

// Relative to the workflow file, so that a workflow and its data can move together.
fs::path resolve_path(const RunContext& ctx, const std::string& path) {
  const fs::path p(path);
  return (p.is_absolute() ? p : ctx.workflow_dir() / p).lexically_normal();
}

void check_path(const Params& params) {
  const Value& v = params.value("path");
  if (v.as_string().empty()) throw InputError(v.where(), "path: must name a file");
}

void check_schema(const Params& params) {
  const Value& v = params.value("schema");
  if (!v.as_string().empty() && !schemas::find(v.as_string()))
    throw InputError(v.where(), fmt::format("schema: unknown schema '{}'; known: {}", v.as_string(),
                                            fmt::join(schemas::names(), ", ")));
}

// Declared (the core checks that it is a list of strings), kept here for maic::strings.
const ParamSpec& columns_param() {
  static const ParamSpec s =
      Param::list("columns", Param::string("column", "A column name of the file's header"),
                  "Column names the file must have, e.g. [time, force]")
          .def(Value(Value::List{}));
  return s;
}

void run_read(RunContext& ctx) {
  Table t = io::read_csv(resolve_path(ctx, ctx.string("path")),
                         strings(columns_param(), ctx.value("columns")));
  if (const std::string& name = ctx.string("schema"); !name.empty()) {
    // A shared schema by name: the file must have its columns in compatible units.
    auto why = schema_violations(t, *schemas::find(name));
    if (!why.empty())
      throw InputError(Location{resolve_path(ctx, ctx.string("path")).string()},
                       fmt::format("does not fit schema '{}': {}", name, fmt::join(why, "; ")));
    t.meta["schema"] = name;
  }
  ctx.set_output("table", std::move(t));
}

void run_write(RunContext& ctx) {
  const Table& t = ctx.table("table");
  // an empty CSV would read as a run without rows
  schemas::meta::require_rows(t, "table");
  // Relative to the output directory, so results stay together and the sources stay clean.
  const fs::path p(ctx.string("path"));
  io::write_csv(t, (p.is_absolute() ? p : ctx.output_dir() / p).lexically_normal(),
                static_cast<int>(ctx.integer("precision")));
  ctx.set_output("rows", Scalar{static_cast<double>(t.rows()), "1"});
}

Component read_csv() {
  Component c;
  c.name = "io.read_csv";
  c.version = "1";
  c.doc = "Reads a table from a CSV file whose header cells are name[unit]; values become SI";
  c.params = {
      Param::string("path", "CSV file, relative to the workflow file's directory"),
      Param::string("schema",
                    "Shared schema the file must satisfy (e.g. collisions); empty: any columns")
          .def(""),
      columns_param(),
  };
  c.outputs = {Port::any_table(
      "table",
      "One column per header cell, in file order: float64 in SI when the cell has a unit or "
      "every value is a number, string otherwise")};
  c.run = run_read;
  c.cacheable = false;  // the file may change between runs; its content hash drives the cache
  c.validate = [](const Params& p) {
    check_path(p);
    check_schema(p);
  };
  return c;
}

// io.write_csv writes inside the output directory: a workflow is a file users exchange, and
// one that writes to ../../.bashrc or /etc must say so (issue 16, security).
void check_write_path(const Params& params) {
  check_path(params);
  if (params.boolean("outside_output")) return;
  const Value& v = params.value("path");
  const fs::path p = fs::path(v.as_string()).lexically_normal();
  if (p.is_absolute() || (!p.empty() && *p.begin() == ".."))
    throw InputError(v.where(), fmt::format("path: '{}' leaves the output directory; give a path "
                                            "inside it, or set outside_output: true to allow it",
                                            v.as_string()));
}

Component write_csv() {
  Component c;
  c.name = "io.write_csv";
  c.version = "1";
  c.doc = "Writes a table to a CSV file (name[unit] header, SI values), replacing it atomically";
  c.params = {
      Param::string(
          "path",
          "CSV file, relative to the output directory (maic run -o DIR); directories are created"),
      Param::integer("precision",
                     "Significant digits of real values; 17 reads back as the identical number")
          .def(17)
          .range(1, 17),
      Param::boolean("outside_output",
                     "Allow a path outside the output directory (absolute, or with '..' leaving "
                     "it); refused otherwise")
          .def(false),
  };
  c.inputs = {Port::any_table("table", "The table to write").joins()};
  c.outputs = {Port::scalar("rows", dim::none, "Number of rows written")};
  c.run = run_write;
  c.validate = check_write_path;
  c.advise = [](const Params&, const std::map<std::string, Table>& declared) {
    return schemas::meta::advise_rows(declared, "table");
  };
  c.cacheable = false;  // writing the file is the point: a rerun must write it again
  return c;
}

Component concat() {
  Component c;
  c.name = "io.concat";
  c.version = "1";
  c.doc = "Stacks the rows of two tables with the same columns (names, types, SI units) into one";
  c.inputs = {
      Port::any_table("first", "The rows that come first; its column order is kept").joins(),
      Port::any_table("second",
                      "The rows appended: the same column names, each with "
                      "the first's type and unit")
          .joins()};
  c.outputs = {
      Port::any_table("table",
                      "first's rows, then second's; metadata first's, a key whose values differ "
                      "joined as 'first | second'")};
  c.run = [](RunContext& ctx) {
    ctx.set_output("table", io::concat(ctx.table("first"), ctx.table("second")));
  };
  return c;
}

Library make_library() {
  return Library{"io", MAIC_VERSION_STRING, {read_csv(), write_csv(), concat()}};
}

}  // namespace

MAIC_PLUGIN(make_library)
