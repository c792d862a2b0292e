#include "plugin/force_reconstruction.hpp"

#include <cmath>

#include "maic/contact/elastic.hpp"
#include "maic/contact/hertz_impact.hpp"
#include "maic/errors.hpp"
#include "plugin/text.hpp"

namespace maic::impact_plugin {

namespace {

// The two species of a pair name "a-b" (species names may contain '-': every split is tried).
std::pair<const Material*, const Material*> pair_materials(
    const std::string& pair, const std::map<std::string, Material>& materials) {
  for (std::size_t k = pair.find('-'); k != std::string::npos; k = pair.find('-', k + 1)) {
    auto a = materials.find(pair.substr(0, k)), b = materials.find(pair.substr(k + 1));
    if (a != materials.end() && b != materials.end()) return {&a->second, &b->second};
  }
  std::string known;
  for (const auto& [name, m] : materials) known += (known.empty() ? "" : ", ") + name;
  throw Error("force_from: hertz_impact needs the material of both species of pair '" + pair +
              "' (species with a material: " + known +
              "); add the other to species_materials, e.g. {magnet: magnet}");
}

}  // namespace

RebuiltForces hertz_impact_forces(const Table& t, const std::vector<std::size_t>& rows,
                                  const std::map<std::string, Material>& materials) {
  for (const char* col : {"reduced_mass", "effective_radius"})
    if (!t.has(col) || t.column(col).type() != ColumnType::Float64)
      throw Error(std::string("input 'collisions': force_from: hertz_impact needs the column ") +
                  col + " (float64, SI; dem.device writes it), or set force_from: dem");
  const auto& pair = t.str("pair");
  const auto& v = t.f64("normal_velocity");
  const auto& F = t.f64("max_normal_force");
  const auto& m = t.f64("reduced_mass");
  const auto& R = t.f64("effective_radius");
  RebuiltForces out;
  out.force.assign(t.rows(), 0.0);
  std::map<std::string, double> e_star;  // per pair name
  for (std::size_t r : rows) {
    auto it = e_star.find(pair[r]);
    if (it == e_star.end()) {
      const auto [a, b] = pair_materials(pair[r], materials);
      const double E = contact::reduced_modulus(a->youngs_modulus, a->poisson_ratio,
                                                b->youngs_modulus, b->poisson_ratio);
      it = e_star.emplace(pair[r], E).first;
      out.moduli += (out.moduli.empty() ? "" : ", ") + pair[r] + ": E* " + format_g(E) + " Pa (" +
                    a->name + ", " + b->name + ")";
    }
    if (!(m[r] > 0 && std::isfinite(m[r])) || !(R[r] > 0 && std::isfinite(R[r])))
      throw Error("input 'collisions': row " + std::to_string(r) +
                  ": reduced_mass = " + format_g(m[r]) +
                  " kg, effective_radius = " + format_g(R[r]) + " m; both must be in (0, inf)");
    // Johnson (1985) eqs 11.22-11.24: F_max = (4/3) E* sqrt(R*) delta_max^{3/2} [N]
    out.force[r] = contact::hertz_impact(v[r], m[r], R[r], it->second).force;
    out.mean_dem += F[r];
    out.mean_rebuilt += out.force[r];
  }
  if (!rows.empty()) {
    out.mean_dem /= static_cast<double>(rows.size());
    out.mean_rebuilt /= static_cast<double>(rows.size());
  }
  return out;
}

}  // namespace maic::impact_plugin
