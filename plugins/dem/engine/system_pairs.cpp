// The split of a System's pair forces among the threads: the partition of the particles into
// thread ranges (balanced by an estimated cost and each thread's measured slowness) with the cross
// pairs that span two ranges. The pair loop that follows this split is system_pair_forces.hpp.
#include <algorithm>
#include <bit>
#include <cmath>

#include "engine/system.hpp"
#include "engine/system_detail.hpp"

namespace maic::dem {

// Thread ranges whose estimated cost is shared in inverse proportion to each thread's measured
// slowness, and the cross pairs (see pair_forces).
void System::partition_pairs(int nth) {
  const int n = size();
  const auto nt = static_cast<std::size_t>(nth);
  detail::PairSchedule& sched = schedule_;
  estimate_costs();
  update_slowness(nth);
  const std::vector<double>& cost = sched.cost;
  const std::vector<double>& slow = sched.slowness;
  double speed = 0.0;  // the threads' summed speeds, 1 / slowness
  for (std::size_t t = 0; t < nt; ++t) speed += 1.0 / slow[t];
  sched.range_begin.assign(nt + 1, n);
  sched.range_begin[0] = 0;
  double share = 0.0;
  for (int t = 1, i = 0; t < nth; ++t) {
    share += 1.0 / slow[static_cast<std::size_t>(t - 1)];
    const double goal = cost[n] * share / speed;
    while (i < n && cost[i] < goal) ++i;
    sched.range_begin[t] = i;
  }
  sched.range_cost.resize(nt);
  for (std::size_t t = 0; t < nt; ++t)
    sched.range_cost[t] = cost[sched.range_begin[t + 1]] - cost[sched.range_begin[t]];
  if (scratch_.busy.size() < nt) scratch_.busy.resize(nt);
  for (auto& b : scratch_.busy) b.busy = 0.0, b.steps = 0;
  assign_cross_pairs(nth);
  sched.threads = nth;
  ++thread_splits_;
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

// Each thread's time per unit of estimated cost since the last split (pair sums and particle
// loop; the waits excluded), relative to the mean, folded into its slowness: damped (the
// geometric mean of the old value and the new one, each measurement clamped to [1/2, 2]), as
// one interval's timing may include a preemption. Reset to 1 for a new thread count. The split
// only decides who computes what, never the order of any sum, so timing-based balancing keeps
// the results identical.
void System::update_slowness(int nth) {
  const auto nt = static_cast<std::size_t>(nth);
  detail::PairSchedule& sched = schedule_;
  std::vector<double>& slow = sched.slowness;
  if (slow.size() != nt || sched.threads != nth || sched.range_cost.size() != nt) {
    slow.assign(nt, 1.0);
    return;
  }
  const std::vector<detail::ThreadBusy>& busy = scratch_.busy;
  std::vector<double> q(nt, 0.0);
  double mean = 0.0;
  for (std::size_t t = 0; t < nt; ++t) {
    if (!(busy[t].busy > 0.0 && sched.range_cost[t] > 0.0)) return;  // nothing measured
    q[t] = busy[t].busy / sched.range_cost[t];
    mean += q[t] / static_cast<double>(nt);
  }
  double norm = 0.0;
  for (std::size_t t = 0; t < nt; ++t) {
    slow[t] = std::sqrt(slow[t] * std::clamp(q[t] / mean, 0.5, 2.0));
    norm += slow[t] / static_cast<double>(nt);
  }
  for (double& s : slow) s /= norm;
}

// Whether a thread's time since the split exceeds the mean by more than
// Params::balance_tolerance, over at least balance_interval steps and, unless the tolerance is
// negative (the tests), kMinBusy seconds: a split costs about a step's work, and the timing of a
// small system's few-microsecond steps is mostly noise.
bool System::split_unbalanced() const {
  constexpr double kMinBusy = 0.02;  // [s]
  const auto nt = static_cast<std::size_t>(schedule_.threads);
  if (nt < 2 || scratch_.busy.size() < nt) return false;
  double mean = 0.0, most = 0.0;
  for (std::size_t t = 0; t < nt; ++t) {
    const detail::ThreadBusy& b = scratch_.busy[t];
    if (b.steps < params_.balance_interval) return false;
    mean += b.busy / static_cast<double>(nt);
    most = std::max(most, b.busy);
  }
  if (params_.balance_tolerance >= 0.0 && mean < kMinBusy) return false;
  return most > (1.0 + params_.balance_tolerance) * mean;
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
