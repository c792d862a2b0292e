// `particles_file`: explicit placement from a CSV, for restarts from other codes and placements
// too long for YAML. One header row naming the columns, then one particle a row:
//   species,x,y,z[,vx,vy,vz][,wx,wy,wz][,dx,dy,dz]
// species by name; position [m], velocity [m/s], angular velocity [rad/s], dipole direction
// (any length, normalised by the engine), all SI. The optional columns come in groups of three
// and in any order; lines starting with '#' and blank lines are skipped.
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "maic/errors.hpp"
#include "maic/units.hpp"
#include "plugin/csv_cells.hpp"
#include "plugin/parse.hpp"

namespace maic::dem_plugin {

namespace {

// column groups: {name, the three column names}
const std::array<std::pair<const char*, std::array<const char*, 3>>, 4> kGroups = {{
    {"position", {"x", "y", "z"}},
    {"velocity", {"vx", "vy", "vz"}},
    {"angular_velocity", {"wx", "wy", "wz"}},
    {"dipole_direction", {"dx", "dy", "dz"}},
}};

}  // namespace

std::string particles_file_path(const Params& p) {
  const std::string& name = p.string("particles_file");
  if (name.empty()) return {};
  const std::filesystem::path path(name);
  if (path.is_absolute()) return name;
  const std::string& wf = p.value("particles_file").where().file;
  if (wf.empty() || wf.front() == '<') return name;
  return (std::filesystem::path(wf).parent_path() / path).lexically_normal().string();
}

std::vector<Placed> read_particles_csv(const std::string& file,
                                       const std::vector<SpeciesSpec>& species) {
  std::ifstream in(file);
  if (!in) throw InputError(Location{file, 0, 0}, "particles_file: cannot open the file");
  std::string line;
  int lineno = 0;
  std::map<std::string, std::size_t> col;  // column name -> index
  std::size_t ncols = 0;
  std::vector<Placed> out;
  while (std::getline(in, line)) {
    ++lineno;
    // A spreadsheet's UTF-8 byte order mark is not part of the first cell.
    if (lineno == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
    const std::string t = trim(line);
    if (t.empty() || t.front() == '#') continue;
    const std::vector<std::string> cells = csv_cells(t);
    const Location at{file, lineno, 1};
    if (ncols == 0) {  // the header
      ncols = cells.size();
      for (std::size_t k = 0; k < cells.size(); ++k) {
        bool known = cells[k] == "species";
        for (const auto& g : kGroups)
          for (const char* c : g.second) known = known || cells[k] == c;
        if (!known)
          throw InputError(at, "particles_file header: unknown column '" + cells[k] +
                                   "' (known: species, x, y, z, vx, vy, vz, wx, wy, wz, dx, dy, "
                                   "dz)");
        if (!col.emplace(cells[k], k).second)
          throw InputError(at, "particles_file header: column '" + cells[k] + "' twice");
      }
      for (const auto& g : kGroups) {
        int n = 0;
        for (const char* c : g.second) n += col.count(c) ? 1 : 0;
        if (n != 0 && n != 3)
          throw InputError(at, std::string("particles_file header: the ") + g.first +
                                   " needs all three columns " + g.second[0] + ", " + g.second[1] +
                                   ", " + g.second[2]);
      }
      if (!col.count("species") || !col.count("x"))
        throw InputError(at, "particles_file header: needs the columns species, x, y, z");
      continue;
    }
    if (cells.size() != ncols)
      throw InputError(at, "particles_file: " + std::to_string(cells.size()) +
                               " fields, the header has " + std::to_string(ncols));
    const std::string label = "particles_file line " + std::to_string(lineno);
    dem::ParticleInit p;
    const std::string& name = cells[col.at("species")];
    p.species = -1;
    for (std::size_t s = 0; s < species.size(); ++s)
      if (species[s].species.name == name) p.species = static_cast<int>(s);
    if (p.species < 0)
      throw InputError(at, label + ": species '" + name + "' is not a name in the species list");
    std::array<Eigen::Vector3d*, 4> target = {&p.x, &p.v, &p.omega, &p.dipole_dir};
    for (std::size_t g = 0; g < kGroups.size(); ++g) {
      if (!col.count(kGroups[g].second[0])) continue;
      for (int d = 0; d < 3; ++d) {
        const std::size_t k = col.at(kGroups[g].second[d]);
        const std::string& cell = cells[k];
        double x = 0.0;  // the workflows' number syntax: no hex, inf, nan or cut at a NUL
        if (!parse_decimal(cell, x))
          throw InputError(Location{file, lineno, static_cast<int>(k) + 1},
                           label + ", column " + kGroups[g].second[d] + ": '" + cell +
                               "' is not a finite number (SI units)");
        (*target[g])[d] = x;
      }
    }
    if (species[p.species].species.dipole > 0.0 && p.dipole_dir.norm() == 0.0)
      throw InputError(at, label + ": the dipole direction (0, 0, 0) has no direction");
    out.push_back({p, at, label});
  }
  if (ncols == 0) throw InputError(Location{file, 0, 0}, "particles_file: no header row");
  return out;
}

}  // namespace maic::dem_plugin
