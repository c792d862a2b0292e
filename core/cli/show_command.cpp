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

// A CSV field: quoted when it holds a comma, a quote or a line break (RFC 4180).
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

// Every row, full precision (17 significant digits: the doubles read back exactly), a header of
// name[unit] as io.read_csv reads it; the datum's name on a comment line before it.
void print_csv(const std::string& name, const Datum& d) {
  fmt::print("# {}\n", name);
  if (const auto* s = std::get_if<Scalar>(&d)) {
    fmt::print("{}\n{:.17g}\n", csv_field(s->unit == "1" ? "value" : "value[" + s->unit + "]"),
               s->value);
    return;
  }
  const Table& t = std::get<Table>(d);
  std::string line;
  for (const Column& c : t.columns())
    line += (line.empty() ? "" : ",") +
            csv_field(c.unit() == "1" ? c.name() : c.name() + "[" + c.unit() + "]");
  fmt::print("{}\n", line);
  for (std::size_t r = 0; r < t.rows(); ++r) {
    line.clear();
    for (const Column& c : t.columns()) {
      std::string v;
      if (const auto* f = std::get_if<std::vector<double>>(&c.data()))
        v = fmt::format("{:.17g}", (*f)[r]);
      else
        v = cell(c, r);
      line += (line.empty() ? "" : ",") + csv_field(v);
    }
    fmt::print("{}\n", line);
  }
}

void print_datum(const std::string& name, const Datum& d, const ShowOptions& opts) {
  if (opts.csv)
    print_csv(name, d);
  else if (const auto* s = std::get_if<Scalar>(&d))
    fmt::print("{} = {:.6g}{}\n", name, s->value, s->unit == "1" ? "" : " " + s->unit);
  else
    print_table(name, std::get<Table>(d), opts.rows);
}

// The data one NODE or NODE.PORT names, in port order; an Error names what is missing.
std::vector<std::pair<std::string, Datum>> select(const fs::path& results,
                                                  const std::string& what) {
  const auto dot = what.find('.');
  const std::string node = what.substr(0, dot);
  auto outputs = h5::read_node(results, node);
  std::vector<std::pair<std::string, Datum>> out;
  if (dot == std::string::npos) {
    for (auto& [port, d] : outputs) out.emplace_back(node + "." + port, std::move(d));
    return out;
  }
  const std::string port = what.substr(dot + 1);
  const auto it = outputs.find(port);
  if (it == outputs.end()) {
    std::string ports;
    for (const auto& [p, d] : outputs) ports += (ports.empty() ? "" : ", ") + p;
    throw Error(fmt::format("node '{}' has no output '{}' in {} (it has: {})", node, port,
                            results.string(), ports));
  }
  out.emplace_back(what, std::move(it->second));
  return out;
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
    if (opts.what.empty() && !opts.csv) {
      for (const auto& [node, outputs] : h5::read_nodes(results)) {
        for (const auto& [port, d] : outputs) {
          if (std::holds_alternative<Scalar>(d))
            print_datum(node + "." + port, d, opts);
          else
            fmt::print("{}.{}: table, {} rows x {} columns\n", node, port,
                       std::get<Table>(d).rows(), std::get<Table>(d).num_columns());
        }
      }
      return 0;
    }
    // Everything named is read before anything is printed: a typo in the last name must not
    // leave a partial listing that looks complete.
    std::vector<std::pair<std::string, Datum>> data;
    if (opts.what.empty())  // --csv alone: every port
      for (auto& [node, outputs] : h5::read_nodes(results))
        for (auto& [port, d] : outputs) data.emplace_back(node + "." + port, std::move(d));
    for (const auto& what : opts.what)
      for (auto& item : select(results, what)) data.push_back(std::move(item));
    for (std::size_t k = 0; k < data.size(); ++k) {
      if (k > 0 && opts.csv) fmt::print("\n");
      print_datum(data[k].first, data[k].second, opts);
    }
    return 0;
  } catch (const Error& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 2;
  }
}

}  // namespace maic::cli
