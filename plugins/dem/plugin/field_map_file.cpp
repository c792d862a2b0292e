// dem.device's field_map file: a regular grid of field vectors in a CSV file (SI), read into the
// engine's FieldMap (engine/field_map.hpp). Errors name the file, line and column.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "engine/field_map.hpp"
#include "maic/errors.hpp"
#include "maic/units.hpp"
#include "plugin/csv_cells.hpp"
#include "plugin/parse.hpp"

namespace maic::dem_plugin {

namespace {

constexpr const char* kColumns[6] = {"x", "y", "z", "Bx", "By", "Bz"};

// The header's column index of each of x, y, z, Bx, By, Bz ("x" or "x[m]", "Bx" or "Bx[T]").
std::vector<std::size_t> header(const std::vector<std::string>& cells, const Location& at) {
  std::vector<std::size_t> idx(6, cells.size());
  for (std::size_t c = 0; c < cells.size(); ++c) {
    bool known = false;
    for (int k = 0; k < 6; ++k) {
      const std::string unit = k < 3 ? "[m]" : "[T]";
      if (cells[c] == kColumns[k] || cells[c] == std::string(kColumns[k]) + unit) {
        if (idx[k] != cells.size())
          throw InputError(at, "field_map: column " + std::string(kColumns[k]) + " given twice");
        idx[k] = c, known = true;
      }
    }
    if (!known)
      throw InputError(at, "field_map: unknown column '" + cells[c] +
                               "' (known: x, y, z [m], Bx, By, Bz [T]; SI only)");
  }
  for (int k = 0; k < 6; ++k)
    if (idx[k] == cells.size())
      throw InputError(at, "field_map: no column " + std::string(kColumns[k]));
  return idx;
}

double number(const std::string& cell, const Location& at, const char* column) {
  double v = 0.0;  // the workflows' number syntax (maic::parse_decimal)
  if (!parse_decimal(cell, v))
    throw InputError(
        at, "field_map: column " + std::string(column) + ": '" + cell + "' is not a finite number");
  return v;
}

std::vector<double> axis_values(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

std::size_t index_of(const std::vector<double>& axis, double v) {
  return static_cast<std::size_t>(std::lower_bound(axis.begin(), axis.end(), v) - axis.begin());
}

}  // namespace

std::string field_map_path(const Params& p) {
  const std::string& name = p.string("field_map");
  if (name.empty()) return {};
  const std::filesystem::path path(name);
  if (path.is_absolute()) return name;
  const std::string& wf = p.value("field_map").where().file;
  if (wf.empty() || wf.front() == '<') return name;
  return (std::filesystem::path(wf).parent_path() / path).lexically_normal().string();
}

dem::FieldMap read_field_map(const Params& p) {
  const std::string file = field_map_path(p);
  if (file.empty())
    throw InputError(p.value("field_map").where(), "field_map: field_mode map needs a file");
  std::ifstream in(file);
  if (!in) throw InputError(p.value("field_map").where(), "field_map: cannot open " + file);
  std::vector<std::size_t> idx;
  std::vector<std::array<double, 6>> rows;
  std::string line;
  for (int lineno = 1; std::getline(in, line); ++lineno) {
    // A spreadsheet's UTF-8 byte order mark is not part of the first cell.
    if (lineno == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
    const std::string t = trim(line);
    if (t.empty() || t.front() == '#') continue;
    const Location at{file, lineno, 1};
    const auto cells = csv_cells(t);
    if (idx.empty()) {
      idx = header(cells, at);
      continue;
    }
    if (cells.size() != idx.size())
      throw InputError(at, "field_map: " + std::to_string(cells.size()) +
                               " cells, the header has " + std::to_string(idx.size()));
    std::array<double, 6> r;
    for (int k = 0; k < 6; ++k) r[k] = number(cells[idx[k]], at, kColumns[k]);
    rows.push_back(r);
  }
  const Location whole{file, 0, 0};
  if (rows.empty()) throw InputError(whole, "field_map: no data rows");
  dem::FieldMap m;
  std::vector<double> c[3];
  for (const auto& r : rows)
    for (int d = 0; d < 3; ++d) c[d].push_back(r[d]);
  m.xs = axis_values(c[0]), m.ys = axis_values(c[1]), m.zs = axis_values(c[2]);
  const std::size_t n = m.xs.size() * m.ys.size() * m.zs.size();
  if (m.xs.size() < 2 || m.ys.size() < 2 || m.zs.size() < 2 || rows.size() != n)
    throw InputError(whole, "field_map: " + std::to_string(rows.size()) +
                                " rows do not make a regular grid of >= 2 values per axis (" +
                                std::to_string(m.xs.size()) + " x " + std::to_string(m.ys.size()) +
                                " x " + std::to_string(m.zs.size()) + " = " + std::to_string(n) +
                                " points, each once)");
  m.b.assign(n, Eigen::Vector3d::Constant(std::nan("")));
  for (const auto& r : rows) {
    const std::size_t k = index_of(m.xs, r[0]) +
                          m.xs.size() * (index_of(m.ys, r[1]) + m.ys.size() * index_of(m.zs, r[2]));
    if (!std::isnan(m.b[k].x())) throw InputError(whole, "field_map: a grid point is given twice");
    m.b[k] = Eigen::Vector3d(r[3], r[4], r[5]);
  }
  return m;
}

}  // namespace maic::dem_plugin
