// The real-material peak force of each collision of a log, rebuilt from its impact speed by
// Hertz impact (hertz_impact.hpp) with the two colliding species' elastic constants (issue 8;
// ERRATA I40, I41). A DEM with springs softer than the real material (chosen for a longer time
// step) gives peak forces that scale as the square root of its stiffness; the rebuilt force does
// not depend on the DEM's stiffness at all. One implementation for every scale that rebuilds
// loads (impact.guest_host, coating.contact_area_time), in std types only. SI throughout.
#pragma once

#include <cstddef>
#include <map>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace maic::contact {

// A species' elastic constants and the name of their material (for messages and notes).
struct ElasticMaterial {
  std::string name;
  double youngs_modulus = 0;  // E [Pa]
  double poisson_ratio = 0;   // nu
};

// A collision log's columns, one element per row.
struct ImpactLog {
  std::span<const std::string> pair;         // "a-b" (species names may contain '-')
  std::span<const double> normal_velocity;   // normal relative speed at impact [m/s]
  std::span<const double> reduced_mass;      // m* = m1 m2/(m1 + m2) [kg]
  std::span<const double> effective_radius;  // R* = R1 R2/(R1 + R2) [m]
};

// E* of one pair of species, 1/E* = (1 - nu_a^2)/E_a + (1 - nu_b^2)/E_b [Pa].
struct PairModulus {
  std::string pair, material_a, material_b;
  double e_star = 0;
};

struct RebuiltForces {
  std::vector<double> force;        // per row of the log, 0 where not rebuilt [N]
  std::vector<PairModulus> moduli;  // one per pair met, in the order the rows meet them
};

// A pair whose species has no material. Where materials come from is the caller's business, so
// it may say how to give the missing one.
class MissingMaterial : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Rebuilds the peak force of each row in `rows`: F_max = (4/3) E* sqrt(R*) delta_max^{3/2},
// delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^{2/5} (Johnson 1985, eqs 11.22-11.24). species: the
// materials by species name. Throws MissingMaterial, or std::invalid_argument naming the row, its
// pair and the value outside the allowed range (v in [0, inf), m* and R* in (0, inf)).
RebuiltForces hertz_impact_forces(const ImpactLog& log, std::span<const std::size_t> rows,
                                  const std::map<std::string, ElasticMaterial>& species);

}  // namespace maic::contact
