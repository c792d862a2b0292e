// Checkpoint and restart of a System: the dynamic state, the pair list with its contact
// histories, the wall histories and the collision log, as raw binary (binary_io.hpp). The
// derived values are recomputed on load from the species, so a restart needs a System built from
// the same Params.
#include <cstring>
#include <istream>
#include <ostream>
#include <stdexcept>

#include "engine/binary_io.hpp"
#include "engine/system.hpp"

namespace maic::dem {

using namespace bin;

namespace {

void write_record(std::ostream& os, const CollisionRecord& r) {
  write_str(os, r.pair_type);
  write_pod(os, r.i);
  write_pod(os, r.j);
  write_pod(os, r.wall);
  const double d[9] = {r.t_start,          r.duration,     r.normal_velocity,
                       r.max_normal_force, r.max_overlap,  r.max_tangential_force,
                       r.rebound_velocity, r.reduced_mass, r.effective_radius};
  os.write(reinterpret_cast<const char*>(d), sizeof d);
}

void read_record(std::istream& is, CollisionRecord& r) {
  read_str(is, r.pair_type);
  read_pod(is, r.i);
  read_pod(is, r.j);
  read_pod(is, r.wall);
  double d[9];
  is.read(reinterpret_cast<char*>(d), sizeof d);
  r.t_start = d[0];
  r.duration = d[1];
  r.normal_velocity = d[2];
  r.max_normal_force = d[3];
  r.max_overlap = d[4];
  r.max_tangential_force = d[5];
  r.rebound_velocity = d[6];
  r.reduced_mass = d[7];
  r.effective_radius = d[8];
}

}  // namespace

// Format 4; the order of the fields is the format (it predates the state's structures).
void System::save(std::ostream& os) const {
  const detail::ParticleState& ps = particles_;
  os.write("MAICDEM4", 8);
  const std::int64_t n = size(), ns = species_count_;
  write_pod(os, n);
  write_pod(os, ns);
  write_pod(os, time_);
  write_pod(os, steps_);
  const std::int32_t fv = forces_valid_ ? 1 : 0;
  write_pod(os, fv);
  write_vec(os, ps.position);
  write_vec(os, ps.velocity);
  write_vec(os, ps.omega);
  write_vec(os, ps.force);
  write_vec(os, ps.torque);
  write_vec(os, ps.body_dipole);
  write_vec(os, ps.position_at_build);
  write_vec(os, ps.orientation);
  write_vec(os, ps.species);
  write_vec(os, pairs_.i);
  write_vec(os, pairs_.j);
  write_vec(os, pairs_.history);
  write_vec(os, pairs_.log);
  write_vec(os, pairs_.own_begin);
  const std::vector<int> unused;  // format slots of an earlier pair layout
  write_vec(os, unused);
  write_vec(os, unused);
  write_vec(os, walls_.history);
  write_vec(os, walls_.log);
  write_pod(os, neighbour_builds_);
  write_pod(os, max_friction_ratio_);
  write_pod(os, static_cast<std::uint64_t>(collisions_.size()));
  for (const auto& r : collisions_) write_record(os, r);
}

void System::load(std::istream& is) {
  detail::ParticleState& ps = particles_;
  char magic[8];
  is.read(magic, 8);
  // Format 4 (the collision log's force-end time). 1-3 came before it; their open contacts would
  // log durations of another definition, so they are refused rather than converted.
  if (!is || std::memcmp(magic, "MAICDEM", 7) != 0)
    throw std::runtime_error("dem: not a DEM checkpoint");
  if (magic[7] != '4')
    throw std::runtime_error(std::string("dem: checkpoint format ") + magic[7] +
                             " is from an older maic (this one reads format 4); rerun without "
                             "restart_from");
  std::int64_t n = 0, ns = 0;
  read_pod(is, n);
  read_pod(is, ns);
  if (ns != species_count_)
    throw std::runtime_error("dem: checkpoint has a different number of species");
  read_pod(is, time_);
  read_pod(is, steps_);
  std::int32_t fv = 0;
  read_pod(is, fv);
  forces_valid_ = fv != 0;
  read_vec(is, ps.position);
  read_vec(is, ps.velocity);
  read_vec(is, ps.omega);
  read_vec(is, ps.force);
  read_vec(is, ps.torque);
  read_vec(is, ps.body_dipole);
  read_vec(is, ps.position_at_build);
  read_vec(is, ps.orientation);
  read_vec(is, ps.species);
  read_vec(is, pairs_.i);
  read_vec(is, pairs_.j);
  read_vec(is, pairs_.history);
  read_vec(is, pairs_.log);
  read_vec(is, pairs_.own_begin);
  std::vector<int> unused;
  read_vec(is, unused);
  read_vec(is, unused);
  read_vec(is, walls_.history);
  read_vec(is, walls_.log);
  read_pod(is, neighbour_builds_);
  read_pod(is, max_friction_ratio_);
  if (static_cast<std::int64_t>(ps.position.size()) != n)
    throw std::runtime_error("dem: corrupt checkpoint");
  const std::size_t np = pairs_.i.size();
  if (walls_.history.size() != 6 * ps.position.size() ||
      walls_.log.size() != walls_.history.size() || pairs_.j.size() != np ||
      pairs_.history.size() != np || pairs_.log.size() != np)
    throw std::runtime_error("dem: corrupt checkpoint");
  for (int i = 0; i < static_cast<int>(n); ++i)
    if (ps.species[i] < 0 || ps.species[i] >= species_count_)
      throw std::runtime_error("dem: corrupt checkpoint");
  derive_per_particle();
  pairs_.derive_open();
  schedule_.threads = 0;
  std::uint64_t nl = 0;
  read_pod(is, nl);
  collisions_.resize(nl);
  for (auto& r : collisions_) read_record(is, r);
}

}  // namespace maic::dem
