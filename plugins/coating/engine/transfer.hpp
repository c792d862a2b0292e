// The transfer probability P_t of Alonso's model (thesis sec. 4.4.2) from the two finer scales:
// a guest riding on a host in a host-host collision is transferred when the adhesion model says
// it bonds (its van der Waals attraction exceeds the separation force, impact.guest_host) and
// its impact is not faster than the critical sticking velocity of the MD (a faster impact
// bounces or fragments instead of sticking, thesis ch. 2).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace maic::coating {

struct Transfer {
  std::size_t collisions = 0;  // collisions evaluated
  std::size_t bonded = 0;      // bonded by the adhesion model
  double too_fast = 0;         // bonded, but expected to be faster than v_crit
  double transferred = 0;      // bonded and expected to stick
  double probability = 0;      // transferred / collisions
};

// bonded[i] != 0 marks a bonded collision, speed[i] its impact speed [m/s]. v_crit: the
// critical velocities [m/s] of the impact geometries the MD sampled (offsets, orientations,
// seeds); an impact at speed v sticks in the fraction of them with v <= v_crit, so a bonded
// collision counts as that fraction of a transfer (one geometry: a step at v_crit). An empty
// v_crit means no sticking criterion (every bonded collision transfers). Requires equal,
// non-zero lengths of bonded and speed, and every v_crit > 0.
Transfer transfer_probability(const std::vector<std::int64_t>& bonded,
                              const std::vector<double>& speed, std::vector<double> v_crit);

}  // namespace maic::coating
