// The `pairs` mapping of dem.device: contact values of one species pair, {"magnet-host":
// {restitution, friction, stiffness}, "host-wall": {...}}, replacing the mixing rules of the
// engine (engine/contact.hpp) for that pair. The thesis sets one spring per contact class
// (sec. 4.2.1); measured restitutions are pair properties too (a PMMA sphere on a steel wall
// rebounds differently from two PMMA spheres).
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "maic/errors.hpp"
#include "maic/record.hpp"
#include "plugin/parse.hpp"

namespace maic::dem_plugin {

namespace {

// (a, b) for "a-b" with a, b species names or b = "wall" (-1); either order of two species.
bool match_pair(const std::string& key, const std::vector<SpeciesSpec>& species, int& a, int& b) {
  const int ns = static_cast<int>(species.size());
  for (int i = 0; i < ns; ++i)
    for (int j = -1; j < ns; ++j) {
      const std::string& ni = species[i].species.name;
      const std::string nj = j < 0 ? std::string("wall") : species[j].species.name;
      if (key == ni + "-" + nj || (j >= 0 && key == nj + "-" + ni)) {
        a = i;
        b = j;
        return true;
      }
    }
  return false;
}

std::string pair_names(const std::vector<SpeciesSpec>& species) {
  std::string out;
  for (std::size_t i = 0; i < species.size(); ++i) {
    for (std::size_t j = i; j < species.size(); ++j)
      out += (out.empty() ? "" : ", ") + species[i].species.name + "-" + species[j].species.name;
    out += ", " + species[i].species.name + "-wall";
  }
  return out;
}

}  // namespace

std::vector<dem::PairOverride> parse_pairs(const Value& tree,
                                           const std::vector<SpeciesSpec>& species,
                                           bool takes_stiffness) {
  std::vector<dem::PairOverride> out;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const Record& item : records(pairs_param(), tree)) {
    const std::string& key = item.key();
    dem::PairOverride o;
    const Location& at = tree.find(key)->key_where();
    if (!match_pair(key, species, o.a, o.b))
      throw InputError(at, "pairs: '" + key + "' is not a pair of the species list (" +
                               pair_names(species) + ")");
    for (const dem::PairOverride& prev : out)
      if ((prev.a == o.a && prev.b == o.b) || (o.b >= 0 && prev.a == o.b && prev.b == o.a))
        throw InputError(at, "pairs: '" + key + "' is given twice (in either order)");
    o.restitution = item.real_or("restitution", nan);
    o.friction = item.real_or("friction", nan);
    o.kn = item.real_or("stiffness", nan);
    if (!std::isnan(o.kn) && !takes_stiffness)
      throw InputError(item.where("stiffness"),
                       item.path() +
                           ".stiffness: the Walton-Braun K1; hertz_mindlin takes the species' "
                           "youngs_modulus and poisson_ratio");
    out.push_back(o);
  }
  return out;
}

}  // namespace maic::dem_plugin
