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
// benchmark machine, vectorised), a fraction of the step. The pair terms go to per-pair slots and
// each magnet adds its own in a fixed order, so the rows can be shared among threads and the result
// does not depend on the thread count. Without a cutoff (the default: the dipole field is long-
// ranged) all pairs are needed anyway. With a cutoff r_c a cell list would evaluate ~M^2 (4 pi
// r_c^3 / 3) / V pairs instead of M^2 / 2; at the thesis box (37.5 cm^3) and r_c = 3 diameters (7.1
// mm) that is ~12x fewer, but it only pays for its rebuilds once the all-pairs loop dominates the
// step, i.e. beyond a few hundred magnets (~500: M^2/2 = 125,000 evaluations, ~0.7 ms a step). Not
// implemented: the workflows have at most 200.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/magnetics.hpp"

namespace maic::dem {

// Dipole forces and torques among M magnets, in two passes that may be split over threads with
// the same result: row(a) evaluates the pairs (a, b > a) into per-pair slots (any thread, any
// order), then sum(a) adds magnet a's slots in a fixed order (b ascending). The inner loop of a
// row runs on structure-of-arrays copies and vectorises.
class DipolePairs {
 public:
  void resize(int nm, double cutoff);  // M magnets; centre distances >= cutoff are skipped
  int size() const { return nm_; }
  void set(int a, const Eigen::Vector3d& x, const Eigen::Vector3d& m);  // position, moment
  void row(int a);
  void sum(int a, Eigen::Vector3d& f, Eigen::Vector3d& t) const;  // overwrites f, t

  // all of the above on one thread (f, t resized to M)
  void compute(const std::vector<Eigen::Vector3d>& x, const std::vector<Eigen::Vector3d>& m,
               double cutoff, std::vector<Eigen::Vector3d>& f, std::vector<Eigen::Vector3d>& t);

 private:
  std::size_t offset(int a) const {  // first slot of row a
    const auto aa = static_cast<std::size_t>(a), n = static_cast<std::size_t>(nm_);
    return aa * n - aa * (aa + 1) / 2;
  }
  int nm_ = 0;
  double rc2_ = 0.0;
  bool cut_ = false;
  std::vector<double> px_, py_, pz_, mx_, my_, mz_;
  // per pair (a, b): force on a, torque on a, torque on b
  std::vector<double> gx_, gy_, gz_, ax_, ay_, az_, bx_, by_, bz_;
};

}  // namespace maic::dem
