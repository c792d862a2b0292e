// Explicit placement in dem.device (validation cases, restarts from other codes): the
// `particles` list, each {species, position, velocity?, angular_velocity?, dipole_direction?}
// with 3-vectors in SI or with units ([1 mm, 2 mm, 3 mm]), and the rows of `particles_file`.
// Together they must lie inside the box and not overlap; the random insertion then places the
// species' counts clear of them.
#include <cmath>
#include <string>
#include <vector>

#include "maic/errors.hpp"
#include "maic/record.hpp"
#include "plugin/parse.hpp"

namespace maic::dem_plugin {

Eigen::Vector3d vector3_value(const Value& v, const std::string& at, Dimension d) {
  if (!v.is_list() || v.as_list().size() != 3)
    throw InputError(v.where(), at + ": expected a list of 3 components, got " + v.brief());
  Eigen::Vector3d out;
  for (int k = 0; k < 3; ++k) {
    const Value& c = v.as_list()[k];
    try {
      out[k] = c.as_si(d);
    } catch (const InputError& e) {
      throw InputError(c.where(), at + "[" + std::to_string(k) + "]: " + e.message);
    }
    if (!std::isfinite(out[k]))
      throw InputError(c.where(), at + "[" + std::to_string(k) + "]: not a finite number");
  }
  return out;
}

namespace {

void check_placement(const std::vector<Placed>& placed, const std::vector<SpeciesSpec>& species,
                     const Eigen::Vector3d& box) {
  for (std::size_t k = 0; k < placed.size(); ++k) {
    const Placed& p = placed[k];
    const double r = species[p.init.species].species.radius;
    for (int d = 0; d < 3; ++d)
      if (p.init.x[d] < r || p.init.x[d] > box[d] - r) {
        std::string msg = p.label + ".position: the sphere (radius ";
        msg += format_g(r);
        msg += " m) is not inside the box [0, ";
        msg += format_g(box[d]);
        msg += "] m along ";
        msg += "xyz"[d];
        throw InputError(p.at, msg);
      }
    // O(n^2): explicit lists are validation cases and restarts of up to ~10^4 particles
    for (std::size_t j = 0; j < k; ++j) {
      const double gap =
          (p.init.x - placed[j].init.x).norm() - r - species[placed[j].init.species].species.radius;
      if (gap < 0.0) {
        std::string msg = p.label + ".position: overlaps " + placed[j].label + " by ";
        msg += format_g(-gap);
        msg += " m";
        throw InputError(p.at, msg);
      }
    }
  }
}

}  // namespace

std::vector<Placed> parse_particles(const Value& tree, const std::vector<SpeciesSpec>& species) {
  std::vector<Placed> out;
  for (const Record& item : records(particles_param(), tree)) {
    dem::ParticleInit p;
    const std::string& name = item.string("species");
    p.species = -1;
    for (std::size_t s = 0; s < species.size(); ++s)
      if (species[s].species.name == name) p.species = static_cast<int>(s);
    if (p.species < 0)
      throw InputError(item.where("species"),
                       item.path() + ".species: '" + name + "' is not a name in the species list");
    auto vec = [&](const char* field) {
      const std::vector<double> v = item.reals(field);
      return Eigen::Vector3d(v[0], v[1], v[2]);
    };
    p.x = vec("position");
    p.v = vec("velocity");
    p.omega = vec("angular_velocity");
    p.dipole_dir = vec("dipole_direction");
    if (species[p.species].species.dipole > 0.0 && p.dipole_dir.norm() == 0.0)
      throw InputError(item.where("dipole_direction"),
                       item.path() + ".dipole_direction: the zero vector has no direction");
    out.push_back({p, item.where("position"), item.path()});
  }
  return out;
}

std::vector<dem::ParticleInit> placed_particles(const Params& p,
                                                const std::vector<SpeciesSpec>& species,
                                                const Eigen::Vector3d& box) {
  std::vector<Placed> all = parse_particles(p.value("particles"), species);
  const std::string file = particles_file_path(p);
  if (!file.empty()) {
    std::vector<Placed> rows = read_particles_csv(file, species);
    all.insert(all.end(), rows.begin(), rows.end());
  }
  check_placement(all, species, box);
  std::vector<dem::ParticleInit> out;
  out.reserve(all.size());
  for (const Placed& q : all) out.push_back(q.init);
  return out;
}

}  // namespace maic::dem_plugin
