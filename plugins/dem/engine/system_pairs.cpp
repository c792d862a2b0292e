// Pair forces of a System and their split among the threads: one neighbour pair's contact and
// van der Waals force, the per-thread pair loop that sums them per particle in one fixed order
// for any thread count, and the partition of the particles into thread ranges (balanced by an
// estimated cost corrected by measured times) with the cross pairs that span two ranges.
#include <algorithm>
#include <bit>
#include <cmath>

#include "engine/contact_touch.hpp"
#include "engine/system.hpp"
#include "engine/system_detail.hpp"

namespace maic::dem {

// One neighbour pair: contact (history, collision record) and vdW. Returns false when the pair
// exerts no force this step (fo, to untouched).
inline bool System::pair_force(int k, long stepno, double t, std::vector<EndedContact>& ended,
                               double& ratio, Eigen::Vector3d& fo, Eigen::Vector3d& to) {
  const std::vector<Eigen::Vector3d>& x = particles_.position;
  const std::vector<Eigen::Vector3d>& v = particles_.velocity;
  const std::vector<Eigen::Vector3d>& w = particles_.omega;
  const std::vector<double>& rad = properties_.radius;
  const int i = pairs_.i[k], j = pairs_.j[k];
  const Eigen::Vector3d d = x[j] - x[i];
  const double r2 = d.squaredNorm();
  const double rs = rad[i] + rad[j];
  const double rc = rs + vdw_range_;
  // the history is read for every pair, far ones too: a sequential stream that the hardware
  // prefetches (a separate "active" byte array, reading only the histories in range, measured
  // 1.6x slower on the dense 20,000-sphere case)
  ContactHistory& h = pairs_.history[k];
  if (!(r2 < rc * rc) && !h.active) return false;
  fo.setZero();
  to.setZero();
  const double r = std::sqrt(r2);
  const Eigen::Vector3d nrm = d * (1.0 / r);
  const double alpha = rs - r;
  const PairCoeffs& c = pair_coeffs(particles_.species[i], particles_.species[j]);
  const bool logc = params_.collision_log;
  if (alpha > 0.0) {
    const Eigen::Vector3d vc =
        (v[j] - rad[j] * w[j].cross(nrm)) - (v[i] + rad[i] * w[i].cross(nrm));
    const ContactResult res =
        detail::touch(params_, c, h, logc ? &pairs_.log[k] : nullptr, nrm, alpha, vc, t, ratio);
    fo = res.force_i;
    to = nrm.cross(res.ft);
  } else if (h.active) {
    if (logc) {
      const Eigen::Vector3d vc =
          (v[j] - rad[j] * w[j].cross(nrm)) - (v[i] + rad[i] * w[i].cross(nrm));
      end_contact(ended, stepno, t, i, j, -1, pairs_.log[k], vc.dot(nrm), c);
    }
    h = ContactHistory{};
  }
  if (params_.hamaker > 0.0 && -alpha < params_.vdw_cutoff) {
    // thesis eq 4.3 (Hamaker 1937): F = A R1 R2 / (6 z^2 (R1 + R2)), attractive [N]
    const double z = std::max(-alpha, params_.vdw_min_sep);
    fo += params_.hamaker * c.r_eff / (6.0 * z * z) * nrm;
  }
  return true;
}

// Pair forces summed per particle into pair_sums_ in ONE order for any thread count: the order
// of a serial loop over the pairs (k ascending) that adds each pair's force to i and subtracts it
// from j as it goes. Particle j therefore receives its pairs (a, j), a < j, by a, then its own
// pairs (j, b) by b. Thread t owns the particles of its range and their pairs, and adds directly
// when both members are its own; a pair whose j belongs to a later thread ("cross") is evaluated
// first into slots (phase 1), and after a barrier (phase 2) every thread starts its particles'
// sums with their cross terms (all from smaller k, so first in the serial order too), then walks
// its pairs in order. One thread: no cross pairs, the serial loop itself.
void System::pair_forces(long stepno, double t, std::vector<EndedContact>& ended, double& ratio,
                         std::size_t tid) {
  detail::PairSchedule& sched = schedule_;
  std::vector<Eigen::Vector3d>& sF = pair_sums_.force;
  std::vector<Eigen::Vector3d>& sT = pair_sums_.tangential;
  // cross pairs into slots ordered by (j, k): the receiving thread reads them in sequence
  for (const detail::CrossPair& c : sched.cross_pairs[tid])
    sched.cross_on[c.slot] = pair_force(c.k, stepno, t, ended, ratio, sched.cross_force[c.slot],
                                        sched.cross_tangential[c.slot]);
  barrier_.wait();
  scratch_.busy[tid].start = detail::now_seconds();
  const int i0 = sched.range_begin[tid], i1 = sched.range_begin[tid + 1];
  for (int j = i0; j < i1; ++j) {
    Eigen::Vector3d F = Eigen::Vector3d::Zero(), T = Eigen::Vector3d::Zero();
    for (int x = sched.cross_begin[j]; x < sched.cross_begin[j + 1]; ++x)
      if (sched.cross_on[x]) {
        F -= sched.cross_force[x];
        T += sched.cross_tangential[x];
      }
    sF[j] = F;
    sT[j] = T;
  }
  Eigen::Vector3d fo, to;
  const detail::CrossPair* cross = sched.cross_pairs[tid].data();  // this thread's, k ascending
  for (int k = pairs_.own_begin[i0]; k < pairs_.own_begin[i1]; ++k) {
    const int i = pairs_.i[k], j = pairs_.j[k];
    if (j >= i1) {  // cross: evaluated before the barrier
      const int x = (cross++)->slot;
      if (sched.cross_on[x]) {
        sF[i] += sched.cross_force[x];
        sT[i] += sched.cross_tangential[x];
      }
      continue;
    }
    if (pair_force(k, stepno, t, ended, ratio, fo, to)) {
      sF[i] += fo;
      sT[i] += to;
      sF[j] -= fo;
      sT[j] += to;
    }
  }
}

// Thread ranges with about equal estimated cost, and the cross pairs (see pair_forces).
void System::partition_pairs(int nth) {
  const int n = size();
  const auto nt = static_cast<std::size_t>(nth);
  detail::PairSchedule& sched = schedule_;
  estimate_costs();
  correct_costs_by_timing(nth);
  const std::vector<double>& cost = sched.cost;
  sched.range_begin.assign(nt + 1, n);
  sched.range_begin[0] = 0;
  for (int t = 1, i = 0; t < nth; ++t) {
    const double goal = cost[n] * t / nth;
    while (i < n && cost[i] < goal) ++i;
    sched.range_begin[t] = i;
  }
  sched.previous_range_begin = sched.range_begin;
  if (scratch_.busy.size() < nt) scratch_.busy.resize(nt);
  for (auto& b : scratch_.busy) b.busy = 0.0;
  assign_cross_pairs(nth);
  sched.threads = nth;
}

// Cumulative estimated cost of the particles' steps, cost[i] for the particles before i [~ns on
// the benchmark machine, fitted to the settled 1050 bed and the dense 20,000 lattice]:
// integration and the wall test 10, a contact (wall or pair) 60, a far neighbour pair 4, a
// magnet 1.5 per magnet (its dipole sum) + 20; the contact states are those of the last step.
void System::estimate_costs() {
  const int n = size();
  const double mag = 20.0 + 1.5 * static_cast<double>(properties_.magnets.size());
  std::vector<double>& cost = schedule_.cost;
  cost.assign(static_cast<std::size_t>(n) + 1, 0.0);
  for (int i = 0; i < n; ++i) {
    double c = 10.0 + 60.0 * std::popcount(static_cast<unsigned>(walls_.active_mask[i]));
    for (int k = pairs_.own_begin[i]; k < pairs_.own_begin[i + 1]; ++k)
      c += pairs_.history[k].active ? 60.0 : 4.0;
    if (properties_.magnet_index[i] >= 0) c += mag;
    cost[i + 1] = cost[i] + c;
  }
}

// Corrects the estimate by the time each thread spent on its range since the last partition
// (pair sums and particle loop; the waits excluded). The partition only decides who computes
// what, never the order of any sum, so timing-based balancing keeps the results identical.
void System::correct_costs_by_timing(int nth) {
  const int n = size();
  const auto nt = static_cast<std::size_t>(nth);
  const std::vector<int>& old = schedule_.previous_range_begin;
  if (!(old.size() == nt + 1 && old[nt] == n && nth > 1)) return;
  std::vector<double>& cost = schedule_.cost;
  const std::vector<detail::ThreadBusy>& busy = scratch_.busy;
  std::vector<double> f(nt, 1.0);
  double tb = 0.0, tc = 0.0;
  for (std::size_t t = 0; t < nt; ++t) {
    tb += busy[t].busy;
    tc += cost[old[t + 1]] - cost[old[t]];
  }
  if (tb > 0.0 && tc > 0.0)
    for (std::size_t t = 0; t < nt; ++t) {
      const double ct = cost[old[t + 1]] - cost[old[t]];
      if (ct > 0.0 && busy[t].busy > 0.0)
        // damped (square root): one interval's timing may include a preemption
        f[t] = std::clamp(std::sqrt((busy[t].busy / tb) / (ct / tc)), 0.5, 2.0);
    }
  std::vector<double> c(cost);
  for (std::size_t t = 0; t < nt; ++t)
    for (int i = old[t]; i < old[t + 1]; ++i) c[i + 1] = c[i] + f[t] * (cost[i + 1] - cost[i]);
  cost.swap(c);
}

// The pairs whose j lies beyond their thread's range, and their slots: each particle's slots
// contiguous (CSR cross_begin) and in k order.
void System::assign_cross_pairs(int nth) {
  const int n = size();
  const auto nt = static_cast<std::size_t>(nth);
  detail::PairSchedule& sched = schedule_;
  const std::vector<int>& rb = sched.range_begin;
  if (sched.cross_pairs.size() < nt) sched.cross_pairs.resize(nt);
  sched.cross_begin.assign(static_cast<std::size_t>(n) + 1, 0);
  for (std::size_t t = 0; t < nt; ++t) {
    sched.cross_pairs[t].clear();
    for (int k = pairs_.own_begin[rb[t]]; k < pairs_.own_begin[rb[t + 1]]; ++k)
      if (pairs_.j[k] >= rb[t + 1]) {
        sched.cross_pairs[t].push_back(detail::CrossPair{k, 0});
        ++sched.cross_begin[pairs_.j[k] + 1];
      }
  }
  for (int i = 0; i < n; ++i) sched.cross_begin[i + 1] += sched.cross_begin[i];
  const auto nx = static_cast<std::size_t>(sched.cross_begin[n]);
  sched.cross_force.resize(nx);
  sched.cross_tangential.resize(nx);
  sched.cross_on.assign(nx, 0);
  sched.fill.assign(sched.cross_begin.begin(), sched.cross_begin.end() - 1);
  for (std::size_t t = 0; t < nt; ++t)  // k ascending overall: each j's slots are in k order
    for (detail::CrossPair& c : sched.cross_pairs[t]) c.slot = sched.fill[pairs_.j[c.k]]++;
}

}  // namespace maic::dem
