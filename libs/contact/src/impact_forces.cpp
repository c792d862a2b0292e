#include "maic/contact/impact_forces.hpp"

#include <charconv>
#include <cmath>
#include <utility>

#include "maic/contact/elastic.hpp"
#include "maic/contact/hertz_impact.hpp"

namespace maic::contact {

namespace {

// The shortest text that reads back to x: this library includes no maic header, so not
// maic/format.hpp.
std::string text(double x) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

// The materials of the two species of a pair "a-b"; every '-' is tried as the split.
std::pair<const ElasticMaterial*, const ElasticMaterial*> pair_materials(
    const std::string& pair, const std::map<std::string, ElasticMaterial>& species) {
  for (std::size_t k = pair.find('-'); k != std::string::npos; k = pair.find('-', k + 1)) {
    auto a = species.find(pair.substr(0, k)), b = species.find(pair.substr(k + 1));
    if (a != species.end() && b != species.end()) return {&a->second, &b->second};
  }
  std::string known;
  for (const auto& [name, m] : species) known += (known.empty() ? "" : ", ") + name;
  throw MissingMaterial("hertz_impact needs the material of both species of pair '" + pair +
                        "' (species with a material: " + known + ")");
}

void check_row(const ImpactLog& log, std::size_t r) {
  struct Value {
    const char* name;
    double x;
    const char *unit, *range;
    bool ok;
  };
  const double v = log.normal_velocity[r], m = log.reduced_mass[r], R = log.effective_radius[r];
  for (const Value& c : {Value{"normal_velocity", v, "m/s", "[0, inf)", v >= 0},
                         Value{"reduced_mass", m, "kg", "(0, inf)", m > 0},
                         Value{"effective_radius", R, "m", "(0, inf)", R > 0}})
    if (!c.ok || !std::isfinite(c.x))
      throw std::invalid_argument("row " + std::to_string(r) + " (pair '" + log.pair[r] +
                                  "'): " + c.name + " = " + text(c.x) + " " + c.unit +
                                  " is outside the allowed range " + c.range + " " + c.unit +
                                  " of Hertz impact (force_from: hertz_impact)");
}

}  // namespace

RebuiltForces hertz_impact_forces(const ImpactLog& log, std::span<const std::size_t> rows,
                                  const std::map<std::string, ElasticMaterial>& species) {
  RebuiltForces out;
  out.force.assign(log.pair.size(), 0.0);
  std::map<std::string, double> e_star;  // per pair name
  for (std::size_t r : rows) {
    auto it = e_star.find(log.pair[r]);
    if (it == e_star.end()) {
      const auto [a, b] = pair_materials(log.pair[r], species);
      const double E =
          reduced_modulus(a->youngs_modulus, a->poisson_ratio, b->youngs_modulus, b->poisson_ratio);
      it = e_star.emplace(log.pair[r], E).first;
      out.moduli.push_back({log.pair[r], a->name, b->name, E});
    }
    check_row(log, r);
    // Johnson (1985) eqs 11.22-11.24: F_max = (4/3) E* sqrt(R*) delta_max^{3/2} [N]
    out.force[r] = hertz_impact(log.normal_velocity[r], log.reduced_mass[r],
                                log.effective_radius[r], it->second)
                       .force;
  }
  return out;
}

}  // namespace maic::contact
