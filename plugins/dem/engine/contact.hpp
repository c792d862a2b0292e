// Contact laws (SI units). All vectors in the space frame.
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
// Pair mixing rules (documented choices; the thesis gives one spring set per contact class):
//   K1 = 2 k_i k_j / (k_i + k_j) (harmonic mean; equal materials give k), wall: with wall.kn;
//   e, mu = arithmetic means; E* = 1/((1-nu_i^2)/E_i + (1-nu_j^2)/E_j);
//   G* = 1/(2(2-nu_i)(1+nu_i)/E_i + 2(2-nu_j)(1+nu_j)/E_j); m* = m_i m_j/(m_i+m_j), R* likewise;
//   a wall has infinite mass and radius (m* = m_i, R* = R_i).
#pragma once

#include <Eigen/Core>

#include "engine/params.hpp"

namespace maic::dem {

struct PairCoeffs {
  double m_eff = 0.0, r_eff = 0.0;  // reduced mass [kg], effective radius [m]
  double restitution = 1.0, friction = 0.0;
  // Walton–Braun (thesis eq 4.5; Walton & Braun 1986)
  double k1 = 0.0, k2 = 0.0, k0 = 0.0;  // loading, unloading, initial tangential [N/m]
  // Hertz–Mindlin (Hertz 1882; Mindlin 1949; damping Tsuji et al. 1992 / LIGGGHTS 'hertz')
  double e_eff = 0.0, g_eff = 0.0;  // E*, G* [Pa]
  double beta = 0.0;                // gamma_n = 2 sqrt(5/6) beta sqrt(S_n m*) [-]
  // 2 sqrt(5/6) beta sqrt(2 E* m*) and 2 sqrt(5/6) beta sqrt(8 G* m*): gamma_n, gamma_t divided by
  // (R* alpha)^(1/4), so that a contact takes one square root for both [N s/m^(3/2)]
  double gn_c = 0.0, gt_c = 0.0;
  double collision_time = 0.0;  // t_c used by the time-step check [s]
};

PairCoeffs make_pair_coeffs(const Params& p, const Material& a, const Material& b, double m_eff,
                            double r_eff);

// Per-contact mechanical memory (trivially copyable: checkpointed as raw bytes). 56 bytes: the
// force loop streams one per neighbour pair, so the collision-log accumulators live apart
// (ContactLog).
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
};

struct ContactResult {
  Eigen::Vector3d force_i = Eigen::Vector3d::Zero();  // total contact force on i [N]
  Eigen::Vector3d ft = Eigen::Vector3d::Zero();       // tangential part on i [N]
  double fn = 0.0;                                    // normal force (repulsive > 0) [N]
  double ftn = 0.0;                                   // |ft| [N]
};

// Walton–Braun normal force (thesis eq 4.5; Walton & Braun 1986) [N]:
//   loading (alpha >= alpha_max): F = K1 alpha; unloading: F = max(0, K2 (alpha - alpha0)),
//   alpha0 = alpha_max (1 - K1/K2) so that F is continuous at alpha_max; e = sqrt(K1/K2)
//   (ERRATA M24). Reloading after partial unloading follows the K2 line back up to K1 alpha.
double walton_braun_normal(ContactHistory& h, double alpha, double k1, double k2);

// Walton's 2-D friction model (thesis eqs 4.6–4.15; Walton 1993), see contact.cpp for the
// step-by-step reading. ds: relative tangential surface displacement of j w.r.t. i during the
// step [m]; fn: current normal force [N]. Returns the friction force on i [N] and updates h.
Eigen::Vector3d walton_tangential(ContactHistory& h, const Eigen::Vector3d& n,
                                  const Eigen::Vector3d& ds, double fn, double k0, double mu,
                                  double gamma);

// Full contact: normal + tangential, for the selected model. dt [s].
ContactResult contact_force(const Params& p, const PairCoeffs& c, ContactHistory& h,
                            const Eigen::Vector3d& n, double alpha, const Eigen::Vector3d& vc,
                            double dt);

// Elastic energy stored in the normal spring [J] (WB: recoverable part; Hertz: 8/15 E* sqrt(R*)
// alpha^{5/2}).
double normal_elastic_energy(const Params& p, const PairCoeffs& c, const ContactHistory& h,
                             double alpha);

// Dimensionless Hertz collision with damping: x'' = -x^{3/2} - c x^{1/4} x', x(0)=0, x'(0)=1.
// Returns the restitution -x'(end) and (optionally) the dimensionless duration.
double hertz_restitution_from_c(double c, double* duration = nullptr);
// Inverse of the above by bisection (|error| < 1e-10 in e).
double hertz_c_exact(double e);
// LIGGGHTS closed form expressed as the same c: c = sqrt(5) |ln e| / sqrt(ln^2 e + pi^2).
double hertz_c_liggghts(double e);

}  // namespace maic::dem
