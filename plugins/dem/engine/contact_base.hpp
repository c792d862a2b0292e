// What every normal contact model of the DEM engine shares (SI units; vectors in the space
// frame): the contact's conventions, its memory and collision-log accumulators, the result of a
// contact step, and the pair values that every model mixes the same way. The models themselves
// (contact_walton_braun.hpp, contact_hertz_mindlin.hpp) are listed in contact_models.hpp;
// contact.hpp is what the rest of the engine includes.
//
// Conventions for a contact between i and j (or i and a wall, j = the wall):
//   n        unit normal from the centre of i towards j (towards the wall) [-]
//   overlap  alpha = R_i + R_j - |r_j - r_i| (wall: R_i - distance to the plane) [m]
//   vc       velocity of j's surface point at the contact minus i's [m/s]:
//              vc = (v_j - R_j w_j x n) - (v_i + R_i w_i x n)
//            so vn = vc.n > 0 means separating. (Thesis eq 4.8 writes +r_j w x k for the j term;
//            the form above is the kinematics of the two contact points, which we follow.)
//   force_i  force on i [N]; j receives -force_i; the tangential part ft gives the torques
//            tau_i = R_i n x ft, tau_j = R_j n x ft.
//
// Pair mixing rules of every model (documented choices; the thesis gives one spring set per
// contact class): e, mu = arithmetic means; m* = m_i m_j/(m_i+m_j), R* likewise; a wall has
// infinite mass and radius (m* = m_i, R* = R_i). Each model mixes its own springs (its header).
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace maic::dem {

// The values of a pair that every model uses.
struct PairMix {
  double m_eff = 0.0, r_eff = 0.0;  // reduced mass [kg], effective radius [m]
  double restitution = 1.0;         // e [-]
  double friction = 0.0;            // Coulomb mu [-]
};

// Per-contact mechanical memory (trivially copyable: checkpointed as raw bytes, so a model that
// needs more memory changes the checkpoint format). 56 bytes: the force loop streams one per
// neighbour pair, so the collision-log accumulators live apart (ContactLog).
struct ContactHistory {
  Eigen::Vector3d t = Eigen::Vector3d::Zero();  // Walton: friction force on i [N];
                                                // Mindlin: shear displacement [m]
  double alpha_max = 0.0;                       // WB: largest overlap so far [m]
  double fn_prev = 0.0;                         // normal force at the previous step [N]
  double tstar = 0.0;  // Walton turning point T* (signed along the current friction) [N]
  int dir = 1;         // Walton: +1 T increasing, -1 decreasing
  int active = 0;      // 1 while in contact
};

// Collision-log accumulators of an open contact (trivially copyable).
struct ContactLog {
  double t_start = 0.0;      // first touch [s]
  double vn_impact = 0.0;    // approach speed along the normal at first touch [m/s]
  double max_fn = 0.0;       // [N]
  double max_overlap = 0.0;  // [m]
  double max_ft = 0.0;       // [N]
  // End of the last step with a non-zero normal force [s]: a Walton-Braun contact ends where its
  // unloading spring is relaxed, at the residual overlap alpha_max (1 - K1/K2), and coasts
  // force-free through the dent (Walton & Braun 1986); the logged duration stops here.
  double t_force_end = 0.0;
};

struct ContactResult {
  Eigen::Vector3d force_i = Eigen::Vector3d::Zero();  // total contact force on i [N]
  Eigen::Vector3d ft = Eigen::Vector3d::Zero();       // tangential part on i [N]
  double fn = 0.0;                                    // normal force (repulsive > 0) [N]
  double ft2 = 0.0;   // |ft|^2 [N^2]: most consumers compare it, so the square root is theirs
  double ftn = -1.0;  // |ft| [N] when the law computed it anyway (at the friction cap), else -1
  double ft_norm() const { return ftn >= 0.0 ? ftn : std::sqrt(ft2); }
};

// sqrt(b) > a, exactly as that comparison, for a >= 0, taking the square root only when the
// squares say it may hold (most contacts of a step are neither at their friction limit nor at
// a new maximum of the force, and a square root is the slowest operation in a contact).
inline bool sqrt_exceeds(double b, double a) {
  // a^2 may round up by 2^-52 relative: the margin keeps every case sqrt(b) > a in the test
  return b > a * a * (1.0 - 1e-15) && std::sqrt(b) > a;
}

// ft_norm() > a, without the square root when it cannot hold.
inline bool ft_exceeds(const ContactResult& r, double a) {
  return r.ftn >= 0.0 ? r.ftn > a : sqrt_exceeds(r.ft2, a);
}

}  // namespace maic::dem
