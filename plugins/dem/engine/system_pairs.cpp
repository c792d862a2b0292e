// The split of a System's pair forces among the threads: the partition of the particles into
// thread ranges (balanced by an estimated cost corrected by measured times) with the cross pairs
// that span two ranges. The pair loop that follows this split is system_pair_forces.hpp.
#include <algorithm>
#include <bit>
#include <cmath>

#include "engine/system.hpp"
#include "engine/system_detail.hpp"

namespace maic::dem {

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
  ++pruned_.generation;  // the pruned lists follow the ranges (and the list)
  pruned_.on = pairs_.i.size() >= 2 * static_cast<std::size_t>(n);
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
