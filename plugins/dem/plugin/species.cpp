// The `species` list of dem.device (declared in structures.cpp; the core has checked every
// field's dimension and range) and the `counts` mapping that overrides its counts.
#include <cmath>
#include <string>
#include <vector>

#include "maic/errors.hpp"
#include "maic/record.hpp"
#include "plugin/parse.hpp"

namespace maic::dem_plugin {

std::vector<SpeciesSpec> parse_species(const Value& tree) {
  std::vector<SpeciesSpec> out;
  for (const Record& item : records(species_param(), tree)) {
    const std::string& name = item.string("name");
    if (name.empty() || name.find('-') != std::string::npos)
      throw InputError(item.where("name"),
                       item.path() + ".name: expected a word without '-', got '" + name + "'");
    SpeciesSpec s;
    s.species.name = name;
    s.count = static_cast<int>(item.integer("count"));
    dem::Species& sp = s.species;
    sp.radius = item.real("radius");
    sp.density = item.real("density");
    dem::Material& m = sp.material;
    // youngs_modulus is required for hertz_mindlin only; Walton-Braun does not read it
    m.youngs = item.real_or("youngs_modulus", m.youngs);
    m.poisson = item.real("poisson_ratio");
    m.restitution = item.real("restitution");
    m.friction = item.real("friction");
    m.kn = item.real_or("stiffness", 0.0);
    sp.dipole = item.real("dipole_moment");
    out.push_back(s);
  }
  return out;
}

void apply_counts(std::vector<SpeciesSpec>& species, const Value& counts) {
  if (counts.is_null()) return;
  for (const auto& [name, v] : counts.as_map()) {
    SpeciesSpec* target = nullptr;
    std::string names;
    for (auto& s : species) {
      if (s.species.name == name) target = &s;
      names += (names.empty() ? "" : ", ") + s.species.name;
    }
    if (!target)
      throw InputError(v.key_where(), "counts: no species '" + name +
                                          "' in the species list (it has: " + names + ")");
    target->count = static_cast<int>(v.as_int());
  }
}

}  // namespace maic::dem_plugin
