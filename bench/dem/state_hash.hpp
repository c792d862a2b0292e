// FNV-1a over the positions, velocities and angular velocities of a DEM state: equal hashes =
// bitwise-equal states (the benchmarks print it so that an optimisation can be checked to leave
// the results unchanged, and thread counts to agree).
#pragma once

#include <cstdint>
#include <cstring>

#include "engine/system.hpp"

namespace maic::dem {

inline std::uint64_t state_hash(const System& s) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](const Eigen::Vector3d& v) {
    unsigned char b[sizeof(double) * 3];
    std::memcpy(b, v.data(), sizeof b);
    for (unsigned char c : b) h = (h ^ c) * 1099511628211ull;
  };
  for (int i = 0; i < s.size(); ++i) {
    mix(s.position(i));
    mix(s.velocity(i));
    mix(s.omega(i));
  }
  return h;
}

}  // namespace maic::dem
