#include "show_command.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <variant>

#include "hdf5_store.hpp"
#include "maic/errors.hpp"

namespace fs = std::filesystem;

namespace maic::cli {

namespace {

std::string cell(const Column& c, std::size_t row) {
  return std::visit(
      [&](const auto& v) -> std::string {
        using T = typename std::decay_t<decltype(v)>::value_type;
        if constexpr (std::is_same_v<T, double>)
          return fmt::format("{:.6g}", v[row]);
        else if constexpr (std::is_same_v<T, std::string>)
          return v[row];
        else
          return fmt::format("{}", v[row]);
      },
      c.data());
}

void print_table(const std::string& name, const Table& t, std::size_t max_rows) {
  const std::size_t shown = std::min(t.rows(), max_rows);
  std::vector<std::vector<std::string>> text(t.num_columns());
  std::vector<std::size_t> width(t.num_columns());
  for (std::size_t c = 0; c < t.num_columns(); ++c) {
    const Column& col = t.columns()[c];
    text[c].push_back(col.name());
    text[c].push_back(col.unit() == "1" ? "" : "[" + col.unit() + "]");
    for (std::size_t r = 0; r < shown; ++r) text[c].push_back(cell(col, r));
    for (const auto& s : text[c]) width[c] = std::max(width[c], s.size());
  }
  fmt::print("{}: {} rows x {} columns\n", name, t.rows(), t.num_columns());
  for (std::size_t line = 0; line < shown + 2; ++line) {
    std::string out = " ";
    for (std::size_t c = 0; c < t.num_columns(); ++c)
      out += fmt::format(" {:>{}}", text[c][line], width[c]);
    fmt::print("{}\n", out);
  }
  if (shown < t.rows()) fmt::print("  ... {} more rows (--rows N)\n", t.rows() - shown);
}

void print_datum(const std::string& name, const Datum& d, std::size_t max_rows) {
  if (const auto* s = std::get_if<Scalar>(&d))
    fmt::print("{} = {:.6g}{}\n", name, s->value, s->unit == "1" ? "" : " " + s->unit);
  else
    print_table(name, std::get<Table>(d), max_rows);
}

}  // namespace

int cmd_show(const ShowOptions& opts) {
  const fs::path results = fs::path(opts.dir) / "results.h5";
  if (!fs::exists(results)) {
    fmt::print(stderr, "error: {} does not exist (run `maic run FILE -o {}` first)\n",
               results.string(), opts.dir);
    return 2;
  }
  try {
    if (opts.what.empty()) {
      for (const auto& [node, outputs] : h5::read_nodes(results)) {
        for (const auto& [port, d] : outputs) {
          if (std::holds_alternative<Scalar>(d))
            print_datum(node + "." + port, d, 0);
          else
            fmt::print("{}.{}: table, {} rows x {} columns\n", node, port,
                       std::get<Table>(d).rows(), std::get<Table>(d).num_columns());
        }
      }
      return 0;
    }
    const auto dot = opts.what.find('.');
    const std::string node = opts.what.substr(0, dot);
    const auto outputs = h5::read_node(results, node);
    if (dot == std::string::npos) {
      for (const auto& [port, d] : outputs) print_datum(node + "." + port, d, opts.rows);
      return 0;
    }
    const std::string port = opts.what.substr(dot + 1);
    const auto it = outputs.find(port);
    if (it == outputs.end()) {
      std::string ports;
      for (const auto& [p, d] : outputs) ports += (ports.empty() ? "" : ", ") + p;
      fmt::print(stderr, "error: node '{}' has no output '{}' in {} (it has: {})\n", node, port,
                 results.string(), ports);
      return 2;
    }
    print_datum(opts.what, it->second, opts.rows);
    return 0;
  } catch (const Error& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 2;
  }
}

}  // namespace maic::cli
