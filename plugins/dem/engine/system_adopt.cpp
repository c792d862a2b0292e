// System::adopt_state: the state of the same device stepped elsewhere (dem_lammps), for the
// diagnostics and tables that read a System.
#include <stdexcept>

#include "engine/system.hpp"

namespace maic::dem {

void System::adopt_state(const std::vector<Eigen::Vector3d>& x,
                         const std::vector<Eigen::Vector3d>& v,
                         const std::vector<Eigen::Vector3d>& w, double t, long steps,
                         const std::vector<CollisionRecord>& ended) {
  const std::size_t n = particles_.position.size();
  if (x.size() != n || v.size() != n || w.size() != n)
    throw std::invalid_argument(
        "dem: adopt_state needs one position, velocity and angular "
        "velocity per particle");
  particles_.position = x;
  particles_.velocity = v;
  particles_.omega = w;
  particles_.position_at_build.clear();
  forces_valid_ = false;
  time_ = t;
  steps_ = steps;
  collisions_.insert(collisions_.end(), ended.begin(), ended.end());
  adopted_ = true;
}

}  // namespace maic::dem
