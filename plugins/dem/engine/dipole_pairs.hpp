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
// ranged) all pairs are needed: O(M^2), 72 bytes a pair (3,200 magnets: 370 MB, ~35 ms a step).
// With a finite cutoff r_c the pairs come from a list of the magnets within r_c + skin
// (build_list: a cell search, O(M)), rebuilt with the particles' neighbour list: ~M^2 (4 pi
// r_c^3 / 3) / V pairs instead of M^2 / 2 (thesis box, r_c = 3 diameters: ~12x fewer). The terms
// are those of the all-pairs loop, summed in the same order, so a cutoff run gives the same bits
// either way (the pairs beyond r_c add exact zeros there). docs/performance.md gives the
// measured costs.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/magnetics.hpp"
#include "engine/neighbour_search.hpp"

namespace maic::dem {

// Dipole forces and torques among M magnets, in two passes that may be split over threads with
// the same result: row(a) evaluates the pairs (a, b > a) into per-pair slots (any thread, any
// order), then sum(a) adds magnet a's slots in a fixed order (b ascending). The inner loop of a
// row runs on structure-of-arrays copies and vectorises.
class DipolePairs {
 public:
  void resize(int nm, double cutoff);  // M magnets; centre distances >= cutoff are skipped
  int size() const { return nm_; }
  // With a finite cutoff: the pair list of the magnets closer than cutoff + extra at the current
  // positions. extra = the skin when built with the particles' neighbour list (every magnet then
  // stays within skin/2 of where it was), twice the skin when built between two such builds.
  // Rows need a list (needs_list()); without a cutoff it is a no-op.
  void build_list(double extra);
  bool needs_list() const { return cut_ && !listed_; }
  std::size_t pairs() const;                                            // pair evaluations a step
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
  void resize_slots(std::size_t np);
  int nm_ = 0;
  double rc_ = 0.0, rc2_ = 0.0;
  bool cut_ = false, listed_ = false;
  // the list (cutoff only): pairs (a, lb_[s]) for s in [lbegin_[a], lbegin_[a + 1]), b > a
  // ascending; in_[k] for k in [ibegin_[a], ibegin_[a + 1]): the slots (b, a), b < a ascending
  std::vector<std::int32_t> la_, lb_;
  std::vector<int> lbegin_, ibegin_, fill_;
  std::vector<std::size_t> in_;
  NeighbourSearch search_;
  std::vector<Eigen::Vector3d> lx_;
  std::vector<double> lr_;
  std::vector<double> px_, py_, pz_, mx_, my_, mz_;
  // per pair (a, b): force on a, torque on a, torque on b
  std::vector<double> gx_, gy_, gz_, ax_, ay_, az_, bx_, by_, bz_;
};

}  // namespace maic::dem
