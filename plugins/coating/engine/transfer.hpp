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
  std::size_t collisions = 0;   // collisions evaluated
  std::size_t bonded = 0;       // bonded by the adhesion model
  std::size_t too_fast = 0;     // bonded, but faster than v_crit
  std::size_t transferred = 0;  // bonded and not faster than v_crit
  double probability = 0;       // transferred / collisions
};

// bonded[i] != 0 marks a bonded collision, speed[i] its impact speed [m/s]; v_crit [m/s] > 0
// (+infinity: no sticking criterion). Requires equal, non-zero lengths.
Transfer transfer_probability(const std::vector<std::int64_t>& bonded,
                              const std::vector<double>& speed, double v_crit);

}  // namespace maic::coating
