// The `species` list of dem.device: one mapping per species, in SI, each value range-checked.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "maic/errors.hpp"
#include "maic/format.hpp"
#include "plugin/parse.hpp"

namespace maic::dem_plugin {

double si_field(const Value& item, const std::string& where, const char* key, Dimension d,
                bool required, double fallback) {
  const Value* v = item.find(key);
  if (!v || v->is_null()) {
    if (required) throw InputError(item.where(), where + ": missing key '" + key + "'");
    return fallback;
  }
  try {
    return v->as_si(d);
  } catch (const InputError& e) {
    throw InputError(v->where(), where + "." + key + ": " + e.message);
  }
}

void check(bool ok, const Value& item, const std::string& where, const char* key,
           const std::string& rule, double value) {
  if (ok) return;
  const Value* v = item.find(key);
  throw InputError(v ? v->where() : item.where(), where + "." + key + ": " + format_g(value) +
                                                      " is outside the allowed range " + rule);
}

std::vector<SpeciesSpec> parse_species(const Value& tree, bool takes_stiffness) {
  if (!tree.is_list() || tree.as_list().empty())
    throw InputError(tree.where(),
                     "species: expected a non-empty list of {name, count, radius, density, ...}, "
                     "got " +
                         tree.brief());
  static const std::vector<std::string> known = {
      "name",          "count",       "radius",   "density",   "youngs_modulus",
      "poisson_ratio", "restitution", "friction", "stiffness", "dipole_moment"};
  std::vector<SpeciesSpec> out;
  const auto& list = tree.as_list();
  for (std::size_t k = 0; k < list.size(); ++k) {
    const Value& item = list[k];
    const std::string where = "species[" + std::to_string(k) + "]";
    if (!item.is_map())
      throw InputError(item.where(), where +
                                         ": expected a mapping {name, count, radius, ...}, "
                                         "got " +
                                         item.brief());
    for (const auto& [key, v] : item.as_map()) {
      bool ok = false;
      for (const auto& n : known) ok = ok || n == key;
      if (!ok)
        throw InputError(v.key_where(), where + ": unknown key '" + key +
                                            "' (known: name, count, radius, density, "
                                            "youngs_modulus, poisson_ratio, restitution, "
                                            "friction, stiffness, dipole_moment)");
    }
    SpeciesSpec s;
    const Value& name = item.at("name");
    if (!name.is_string() || name.as_string().empty() ||
        name.as_string().find('-') != std::string::npos)
      throw InputError(name.where(),
                       where + ".name: expected a word without '-', got " + name.brief());
    for (const auto& prev : out)
      if (prev.species.name == name.as_string())
        throw InputError(name.where(), where + ".name: '" + name.as_string() + "' is used twice");
    s.species.name = name.as_string();
    const Value& count = item.at("count");
    const std::int64_t c = count.as_int();
    if (c < 0 || c > 10000000)
      throw InputError(count.where(), where + ".count: " + std::to_string(c) +
                                          " is outside the allowed range [0, 1e7]");
    s.count = static_cast<int>(c);
    auto& sp = s.species;
    sp.radius = si_field(item, where, "radius", dim::length, true, 0);
    check(sp.radius > 0 && std::isfinite(sp.radius), item, where, "radius", "(0, inf) m",
          sp.radius);
    sp.density = si_field(item, where, "density", dim::density, true, 0);
    check(sp.density > 0 && std::isfinite(sp.density), item, where, "density", "(0, inf) kg/m^3",
          sp.density);
    auto& m = sp.material;
    m.youngs = si_field(item, where, "youngs_modulus", dim::pressure, !takes_stiffness, m.youngs);
    check(m.youngs > 0 && std::isfinite(m.youngs), item, where, "youngs_modulus", "(0, inf) Pa",
          m.youngs);
    m.poisson = si_field(item, where, "poisson_ratio", dim::none, false, m.poisson);
    check(m.poisson > -1 && m.poisson < 0.5, item, where, "poisson_ratio", "(-1, 0.5)", m.poisson);
    m.restitution = si_field(item, where, "restitution", dim::none, false, m.restitution);
    check(m.restitution > 0 && m.restitution <= 1, item, where, "restitution", "(0, 1]",
          m.restitution);
    m.friction = si_field(item, where, "friction", dim::none, false, m.friction);
    check(m.friction >= 0 && std::isfinite(m.friction), item, where, "friction", "[0, inf)",
          m.friction);
    m.kn = si_field(item, where, "stiffness", dim::stiffness, takes_stiffness, 0.0);
    if (takes_stiffness || item.find("stiffness"))
      check(m.kn > 0 && std::isfinite(m.kn), item, where, "stiffness", "(0, inf) N/m", m.kn);
    sp.dipole = si_field(item, where, "dipole_moment", dim::magnetic_moment, false, 0.0);
    check(sp.dipole >= 0 && std::isfinite(sp.dipole), item, where, "dipole_moment",
          "[0, inf) A m^2", sp.dipole);
    out.push_back(s);
  }
  return out;
}

void apply_counts(std::vector<SpeciesSpec>& species, const Value& counts) {
  if (counts.is_null() || (counts.is_map() && counts.as_map().empty())) return;
  if (!counts.is_map())
    throw InputError(
        counts.where(),
        "counts: expected a mapping {species: count}, e.g. {magnet: 20}, got " + counts.brief());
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
    if (!v.is_number() || v.as_real() != std::floor(v.as_real()) || v.as_real() < 0 ||
        v.as_real() > 1e7)
      throw InputError(v.where(), "counts." + name + ": " + v.brief() +
                                      " is outside the allowed range: a whole number in [0, 1e7]");
    target->count = static_cast<int>(v.as_real());
  }
}

}  // namespace maic::dem_plugin
