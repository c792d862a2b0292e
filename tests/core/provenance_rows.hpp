// Reads a /provenance table of results.h5 (provenance_tables.hpp) with the HDF5 C API, each
// cell as text (numbers in the shortest form that reads back), so that a test can find the row
// of a node or parameter and compare; and the raw types of its columns for the layout tests.
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "maic/format.hpp"

namespace maic::test {

using ProvRow = std::map<std::string, std::string>;

namespace detail {

inline std::vector<std::string> read_column(hid_t ds, std::size_t n) {
  std::vector<std::string> out;
  const hid_t type = H5Dget_type(ds);
  const H5T_class_t cls = H5Tget_class(type);
  if (cls == H5T_STRING) {
    std::vector<char*> buf(n, nullptr);
    if (n && H5Dread(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) >= 0)
      for (char* s : buf) {
        out.emplace_back(s ? s : "");
        H5free_memory(s);
      }
  } else if (cls == H5T_INTEGER && H5Tget_sign(type) == H5T_SGN_NONE) {
    std::vector<std::uint64_t> v(n);
    if (n) H5Dread(ds, H5T_NATIVE_UINT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    for (auto x : v) out.push_back(std::to_string(x));
  } else if (cls == H5T_INTEGER) {
    std::vector<std::int64_t> v(n);
    if (n) H5Dread(ds, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    for (auto x : v) out.push_back(std::to_string(x));
  } else {
    std::vector<double> v(n);
    if (n) H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    for (auto x : v) out.push_back(format_exact(x));
  }
  H5Tclose(type);
  return out;
}

inline std::string read_attr_text(hid_t obj, const char* name) {
  if (H5Aexists(obj, name) <= 0) return {};
  const hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
  const hid_t t = H5Aget_type(a);
  char* s = nullptr;
  std::string out;
  if (H5Aread(a, t, &s) >= 0 && s) out = s;
  H5free_memory(s);
  H5Tclose(t);
  H5Aclose(a);
  return out;
}

}  // namespace detail

// Every row of the table at `path` (a group with a `columns` attribute and a dataset per column,
// as /outputs and the /provenance tables); empty when the file or the table is missing.
inline std::vector<ProvRow> table_rows(const std::filesystem::path& results,
                                       const std::string& path) {
  std::vector<ProvRow> rows;
  const hid_t f = H5Fopen(results.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return rows;
  const std::string parent = path.substr(0, path.rfind('/'));
  if ((parent.empty() || H5Lexists(f, parent.c_str(), H5P_DEFAULT) > 0) &&
      H5Lexists(f, path.c_str(), H5P_DEFAULT) > 0) {
    const hid_t g = H5Gopen2(f, path.c_str(), H5P_DEFAULT);
    std::istringstream names(detail::read_attr_text(g, "columns"));
    for (std::string name; std::getline(names, name);) {
      const hid_t ds = H5Dopen2(g, name.c_str(), H5P_DEFAULT);
      const hid_t space = H5Dget_space(ds);
      const auto n = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space));
      const std::vector<std::string> cells = detail::read_column(ds, n);
      if (rows.size() < cells.size()) rows.resize(cells.size());
      for (std::size_t i = 0; i < cells.size(); ++i) rows[i][name] = cells[i];
      H5Sclose(space);
      H5Dclose(ds);
    }
    H5Gclose(g);
  }
  H5Fclose(f);
  return rows;
}

// Every row of /provenance/<table>; empty when the file or the table is missing.
inline std::vector<ProvRow> provenance_rows(const std::filesystem::path& results,
                                            const std::string& table) {
  return table_rows(results, "/provenance/" + table);
}

// The rows whose cells equal every (column, text) of `match`.
inline std::vector<ProvRow> rows_where(const std::vector<ProvRow>& rows, const ProvRow& match) {
  std::vector<ProvRow> out;
  for (const ProvRow& r : rows) {
    bool all = true;
    for (const auto& [k, v] : match) {
      auto it = r.find(k);
      all = all && it != r.end() && it->second == v;
    }
    if (all) out.push_back(r);
  }
  return out;
}

// The one row matching, or nothing (none, or several).
inline std::optional<ProvRow> row_where(const std::vector<ProvRow>& rows, const ProvRow& match) {
  auto found = rows_where(rows, match);
  if (found.size() != 1) return std::nullopt;
  return found.front();
}

}  // namespace maic::test
