// The six box walls of a System: one particle's wall contacts (history, collision record) for
// normal model M and van der Waals attraction, added to its force and torque. Included by
// system_integration.cpp alone, whose particle loop inlines it (it runs for every particle of every
// step).
#pragma once

#include "engine/contact_touch.hpp"
#include "engine/floor_kernel.hpp"
#include "engine/system.hpp"

namespace maic::dem {

// Particle i is in contact with a wall, or within reach of one (contact or vdW range).
[[gnu::always_inline]] inline bool System::near_walls(const StepConstants& c, int i) const {
  const double x = run_.position.x[i], y = run_.position.y[i], z = run_.position.z[i];
  const Eigen::Vector3d& lo = c.box_lo;
  const Eigen::Vector3d& hi = c.box_hi;
  const double reach = properties_.radius[i] + (c.vdw ? c.vdw_cutoff : 0.0);
  return (walls_.active_mask[i] != 0) | (x - lo.x() < reach) | (y - lo.y() < reach) |
         (z - lo.z() < reach) | (hi.x() - x < reach) | (hi.y() - y < reach) | (hi.z() - z < reach);
}

// Wall w = 2 axis + (1 for the upper wall): x-, x+, y-, y+, z-, z+. Only a particle within reach
// of a wall (contact or vdW range), or closing a contact, visits them.
template <class M>
[[gnu::always_inline]] inline void System::wall_forces(const StepConstants& c, int i, long stepno,
                                                       double t, std::vector<EndedContact>& ended,
                                                       double& ratio, Eigen::Vector3d& F,
                                                       Eigen::Vector3d& T) {
  if (near_walls(c, i)) wall_contacts<M>(c, i, stepno, t, ended, ratio, F, T);
}

// The outward normal of wall w (x-, x+, y-, y+, z-, z+): from the particle towards the wall.
inline constexpr double kWallNormal[6][3] = {{-1.0, 0.0, 0.0}, {1.0, 0.0, 0.0},  {0.0, -1.0, 0.0},
                                             {0.0, 1.0, 0.0},  {0.0, 0.0, -1.0}, {0.0, 0.0, 1.0}};

// Particle i touches the floor and no other wall, its floor contact open since the last step,
// and there is no vdW (the common case of a resting particle, which floor_kernel.hpp takes four
// at a time); alpha: its overlap with the floor, as wall_contacts computes it.
[[gnu::always_inline]] inline bool System::on_floor_only(const StepConstants& c, int i,
                                                         double& alpha) const {
  constexpr int kFloor = 4;
  if (c.vdw || walls_.active_mask[i] != (1u << kFloor)) return false;
  const double R = properties_.radius[i];
  const double x = run_.position.x[i], y = run_.position.y[i], z = run_.position.z[i];
  const Eigen::Vector3d& lo = c.box_lo;
  const Eigen::Vector3d& hi = c.box_hi;
  alpha = R - (z - lo.z());
  // the other walls' overlaps R - dist, as wall_contacts computes them, all <= 0
  return alpha > 0.0 && !(R - (x - lo.x()) > 0.0) && !(R - (hi.x() - x) > 0.0) &&
         !(R - (y - lo.y()) > 0.0) && !(R - (hi.y() - y) > 0.0) && !(R - (hi.z() - z) > 0.0);
}

// The walls of a particle near them, in the order x-, x+, y-, y+, z-, z+ (the order of the sums):
// the ones it touches, touched at the last step (mask) or is within vdW range of, found first,
// so that the loop visits only those (one, resting on the floor) without a branch per wall.
template <class M>
[[gnu::always_inline]] inline void System::wall_contacts(const StepConstants& c, int i, long stepno,
                                                         double t, std::vector<EndedContact>& ended,
                                                         double& ratio, Eigen::Vector3d& F,
                                                         Eigen::Vector3d& T) {
  const double R = properties_.radius[i];
  const Eigen::Vector3d xi = run_.position[i];
  const Eigen::Vector3d vi = run_.velocity[i], wi = run_.omega[i];
  const Eigen::Vector3d& lo = c.box_lo;
  const Eigen::Vector3d& hi = c.box_hi;
  std::uint8_t& mask = walls_.active_mask[i];
  double alphas[6];
  unsigned visit = mask;
  for (int w = 0; w < 6; ++w) {
    const int ax = w / 2;
    const double dist = (w % 2) == 1 ? hi[ax] - xi[ax] : xi[ax] - lo[ax];
    alphas[w] = R - dist;
    const bool near = c.vdw && -alphas[w] < c.vdw_cutoff;
    visit |= static_cast<unsigned>((alphas[w] > 0.0) | near) << w;
  }
  for (; visit != 0; visit &= visit - 1) {
    const int w = __builtin_ctz(visit);
    const double alpha = alphas[w];
    const bool on = (mask >> w) & 1;
    const bool near = c.vdw && -alpha < c.vdw_cutoff;
    // towards the wall; from a table, not set by index in a zeroed vector: that stored the
    // vector by halves and loaded it whole (a store-forwarding stall, ~9 % of a late mixture step)
    const Eigen::Vector3d nrm(kWallNormal[w][0], kWallNormal[w][1], kWallNormal[w][2]);
    const PairCoeffs& cw = pair_coeffs(particles_.species[i], -1);
    const std::size_t slot = 6 * static_cast<std::size_t>(i) + static_cast<std::size_t>(w);
    ContactHistory& h = walls_.history[slot];
    if (alpha > 0.0) {
      const Eigen::Vector3d vc = -(vi + R * wi.cross(nrm));  // wall at rest
      const ContactResult res = detail::touch<M>(
          params_, cw, h, c.collision_log ? &walls_.log[slot] : nullptr, nrm, alpha, vc, t, ratio);
      mask |= static_cast<std::uint8_t>(1u << w);
      F += res.force_i;
      T += R * nrm.cross(res.ft);
    } else if (on) {
      if (c.collision_log) {
        const Eigen::Vector3d vc = -(vi + R * wi.cross(nrm));
        end_contact(ended, stepno, t, i, -1, w, walls_.log[slot], vc.dot(nrm), cw);
      }
      h = ContactHistory{};
      mask &= static_cast<std::uint8_t>(~(1u << w));
    }
    if (near) {
      // thesis eq 4.4: sphere–plane F = A R / (6 z^2), attractive [N]
      const double z = std::max(-alpha, c.vdw_min_sep);
      F += c.hamaker * R / (6.0 * z * z) * nrm;
    }
  }
}

}  // namespace maic::dem
