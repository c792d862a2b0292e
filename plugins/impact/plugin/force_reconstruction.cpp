#include "plugin/force_reconstruction.hpp"

#include "maic/contact/impact_forces.hpp"
#include "maic/errors.hpp"
#include "maic/schemas/collisions.hpp"
#include "plugin/text.hpp"

namespace maic::impact_plugin {

RebuiltForces hertz_impact_forces(const Table& t, const std::vector<std::size_t>& rows,
                                  const std::map<std::string, Material>& materials) {
  const schemas::HertzImpactColumns c = schemas::hertz_impact_columns(t);
  std::map<std::string, contact::ElasticMaterial> species;
  for (const auto& [name, m] : materials)
    species[name] = {m.name, m.youngs_modulus, m.poisson_ratio};
  contact::RebuiltForces rebuilt;
  try {
    rebuilt = contact::hertz_impact_forces(
        {c.pair, c.normal_velocity, c.reduced_mass, c.effective_radius}, rows, species);
  } catch (const contact::MissingMaterial& e) {
    throw Error(std::string("force_from: ") + e.what() +
                "; add the other to species_materials, e.g. {magnet: magnet}");
  } catch (const std::invalid_argument& e) {
    throw Error(std::string("input 'collisions': ") + e.what());
  }
  RebuiltForces out;
  out.force = std::move(rebuilt.force);
  for (const contact::PairModulus& p : rebuilt.moduli)
    out.moduli += (out.moduli.empty() ? "" : ", ") + p.pair + ": E* " + format_g(p.e_star) +
                  " Pa (" + p.material_a + ", " + p.material_b + ")";
  const auto& F = t.f64("max_normal_force");
  for (std::size_t r : rows) {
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
