// All-pairs magnetic dipole–dipole interaction among the magnets, each pair evaluated once.
//
// Formulas (Jackson, Classical Electrodynamics, 3rd ed., eqs 5.56 and 5.69–5.72; the same as
// magnetics.hpp's dipole_force and dipole_torque, which the tests compare against), with
// r = x_i - x_j and c = mu0 / (4 pi |r|^3):
//   field of j at i:  B_j = c [3 (m_j.r) r / r^2 - m_j]
//   field of i at j:  B_i = c [3 (m_i.r) r / r^2 - m_i]
//   force on i:       F_i = (3 c / r^2) [(m_i.r) m_j + (m_j.r) m_i + (m_i.m_j) r
//                                        - 5 (m_i.r)(m_j.r) r / r^2] = -F_j   [N]
//   torques:          tau_i = m_i x B_j,  tau_j = m_j x B_i                      [N m]
// Fusing the pair shares r^-3 and the dot products and halves the evaluations of a per-magnet
// loop (M (M-1) / 2 instead of M (M-1)). Ill-posed if two magnets coincide (r = 0), as the
// formulas are; contacts keep them apart.
//
// Cost and crossover: at M = 50 that is 1225 pair evaluations a step (~7 us on one core of the
// benchmark machine, vectorised), a fraction of the step. The loop is serial (one thread, while
// the others start on the contact pairs), so the sums run in a fixed order whatever the thread
// count. Without a cutoff (the default: the dipole field is long-ranged) all pairs are needed
// anyway. With a cutoff r_c a cell list would evaluate ~M^2 (4 pi r_c^3 / 3) / V pairs instead
// of M^2 / 2; at the thesis box (37.5 cm^3) and r_c = 3 diameters (7.1 mm) that is ~12x fewer, but
// it only pays for its rebuilds once the all-pairs loop dominates the step, i.e. beyond a few
// hundred magnets (~500: M^2/2 = 125,000 evaluations, ~0.7 ms a step). Not implemented: the
// workflows have at most 200.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/magnetics.hpp"

namespace maic::dem {

// Dipole forces and torques on M magnets at positions x with space-frame moments m; centre
// distances >= cutoff are skipped. f, t are overwritten (size M). The formulas above, on
// structure-of-arrays copies so that the inner loop (over j > i) vectorises: the sums on i are
// SIMD reductions and each j receives one term per i, so the summation order is fixed by the
// code and the same for every call (one thread runs it, whatever the thread count).
class DipolePairs {
 public:
  void compute(const std::vector<Eigen::Vector3d>& x, const std::vector<Eigen::Vector3d>& m,
               double cutoff, std::vector<Eigen::Vector3d>& f, std::vector<Eigen::Vector3d>& t);

 private:
  std::vector<double> px_, py_, pz_, mx_, my_, mz_, fx_, fy_, fz_, tx_, ty_, tz_;
};

}  // namespace maic::dem
