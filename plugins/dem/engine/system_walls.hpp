// The six box walls of a System: one particle's wall contacts (history, collision record) for
// normal model M and van der Waals attraction, added to its force and torque. Included by
// system_integration.cpp alone, whose particle loop inlines it (it runs for every particle of every
// step).
#pragma once

#include "engine/contact_touch.hpp"
#include "engine/system.hpp"

namespace maic::dem {

// Wall w = 2 axis + (1 for the upper wall): x-, x+, y-, y+, z-, z+. Only a particle within reach
// of a wall (contact or vdW range), or closing a contact, visits them.
template <class M>
[[gnu::always_inline]] inline void System::wall_forces(const StepConstants& c, int i, long stepno,
                                                       double t, std::vector<EndedContact>& ended,
                                                       double& ratio, Eigen::Vector3d& F,
                                                       Eigen::Vector3d& T) {
  const double R = properties_.radius[i];
  const Eigen::Vector3d& xi = particles_.position[i];
  const Eigen::Vector3d& lo = c.box_lo;
  const Eigen::Vector3d& hi = c.box_hi;
  std::uint8_t& mask = walls_.active_mask[i];
  const double reach = R + (c.vdw ? c.vdw_cutoff : 0.0);
  const bool walls = (mask != 0) | (xi.x() - lo.x() < reach) | (xi.y() - lo.y() < reach) |
                     (xi.z() - lo.z() < reach) | (hi.x() - xi.x() < reach) |
                     (hi.y() - xi.y() < reach) | (hi.z() - xi.z() < reach);
  for (int w = 0; walls && w < 6; ++w) {
    const int ax = w / 2;
    const bool up = (w % 2) == 1;
    const double dist = up ? hi[ax] - xi[ax] : xi[ax] - lo[ax];
    const double alpha = R - dist;
    const bool on = (mask >> w) & 1;
    const bool near = c.vdw && -alpha < c.vdw_cutoff;
    if (!(alpha > 0.0) && !on && !near) continue;
    Eigen::Vector3d nrm = Eigen::Vector3d::Zero();
    nrm[ax] = up ? 1.0 : -1.0;  // towards the wall
    const PairCoeffs& cw = pair_coeffs(particles_.species[i], -1);
    const std::size_t slot = 6 * static_cast<std::size_t>(i) + static_cast<std::size_t>(w);
    ContactHistory& h = walls_.history[slot];
    if (alpha > 0.0) {
      const Eigen::Vector3d vc =
          -(particles_.velocity[i] + R * particles_.omega[i].cross(nrm));  // wall at rest
      const ContactResult res = detail::touch<M>(
          params_, cw, h, c.collision_log ? &walls_.log[slot] : nullptr, nrm, alpha, vc, t, ratio);
      mask |= static_cast<std::uint8_t>(1u << w);
      F += res.force_i;
      T += R * nrm.cross(res.ft);
    } else if (on) {
      if (c.collision_log) {
        const Eigen::Vector3d vc = -(particles_.velocity[i] + R * particles_.omega[i].cross(nrm));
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
