#include "engine/insertion.hpp"

namespace maic::dem {

void insert_random_below(System& sys, const std::vector<ParticleInit>& placed,
                         const std::vector<int>& counts, std::uint64_t seed, double height) {
  const Params& p = sys.params();
  sys.insert(placed);
  if (!(height > 0.0) || height >= p.box_hi.z() - p.box_lo.z()) {
    sys.insert_random(counts, seed);
    return;
  }
  Params low = p;
  low.box_hi.z() = p.box_lo.z() + height;
  low.collision_log = false;
  System fill(low);
  fill.insert(placed);
  fill.insert_random(counts, seed);
  const int n0 = static_cast<int>(placed.size());
  std::vector<ParticleInit> parts(static_cast<std::size_t>(fill.size() - n0));
  for (int i = n0; i < fill.size(); ++i) {
    ParticleInit& pi = parts[i - n0];
    pi.species = fill.species_of(i);
    pi.x = fill.position(i);
    const Eigen::Vector3d m = fill.dipole(i);
    if (m.squaredNorm() > 0.0) pi.dipole_dir = m.normalized();
  }
  sys.insert(parts);
}

}  // namespace maic::dem
