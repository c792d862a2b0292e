// Pair forces of a System for normal model M: one neighbour pair's contact and van der Waals
// force, and the per-thread pair loop that sums them per particle in one fixed order for any
// thread count (on the split of system_pairs.cpp). Included by system_integration.cpp alone,
// whose step loop instantiates it once per model (contact_models.hpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "engine/contact_touch.hpp"
#include "engine/system.hpp"
#include "engine/system_detail.hpp"

namespace maic::dem {

// Inline in the pair loops, so that a far pair (three in four of a dense bed's listed pairs)
// costs its distance test and not a call: measured by callgrind, ~95 instructions a far pair
// with the test inside the out-of-line pair_force.
// An open contact is read from PairList::open, a byte per pair, and the histories only for the
// pairs in reach.
[[gnu::always_inline]] inline detail::ReachTest System::reach_test() const {
  const detail::Soa3& x = run_.position;
  return {pairs_.i.data(), pairs_.j.data(),           x.x.data(), x.y.data(),
          x.z.data(),      properties_.radius.data(), vdw_range_};
}
[[gnu::always_inline]] inline bool System::pair_near(int k) const {
  return reach_test().near(k);
}
[[gnu::always_inline]] inline bool System::pair_in_reach(int k) const {
  return pair_near(k) || pairs_.open[k];
}

// A pair's force fo on i and n x F_t (to) into the pair sums: i receives fo, j -fo. kTouch:
// whether the sums may be untouched (own_pairs, and own_pairs_lanes on a dilute list).
template <bool kTouch = true>
[[gnu::always_inline]] inline void add_pair(detail::PairSums::View& s, int i, int j,
                                            const Eigen::Vector3d& fo, const Eigen::Vector3d& to) {
  if constexpr (kTouch) {
    s.touch(i);
    s.touch(j);
  }
  s.add(i, fo, to);
  s.add_reaction(j, fo, to);
}

// A cross pair's term for its first particle (its slot written before pair_forces' barrier).
template <bool kTouch>
inline void System::add_cross_pair(detail::PairSums::View& s, const detail::CrossPair& c) {
  const int x = c.slot;
  if (!schedule_.cross_on[x]) return;
  const int i = pairs_.i[c.k];
  if constexpr (kTouch) s.touch(i);
  s.add(i, schedule_.cross_force[x], schedule_.cross_tangential[x]);
}

// One neighbour pair in reach (pair_in_reach): contact (history, collision record) and vdW.
template <class M>
inline void System::pair_force(int k, long stepno, double t, std::vector<EndedContact>& ended,
                               double& ratio, Eigen::Vector3d& fo, Eigen::Vector3d& to) {
  const detail::Soa3& x = run_.position;
  const detail::Soa3& v = run_.velocity;
  const detail::Soa3& w = run_.omega;
  const std::vector<double>& rad = properties_.radius;
  const int i = pairs_.i[k], j = pairs_.j[k];
  const Eigen::Vector3d d(x.x[j] - x.x[i], x.y[j] - x.y[i], x.z[j] - x.z[i]);  // x_j - x_i
  const double r2 = d.squaredNorm();
  const double rs = rad[i] + rad[j];
  // callers test pair_in_reach first: that one test decides, so no second distance computed in
  // another order can disagree with it at the boundary
  ContactHistory& h = pairs_.history[k];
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
        detail::touch<M>(params_, c, h, logc ? &pairs_.log[k] : nullptr, nrm, alpha, vc, t, ratio);
    fo = res.force_i;
    to = nrm.cross(res.ft);
    pairs_.open[k] = 1;
  } else if (h.active) {
    if (logc) {
      const Eigen::Vector3d vc =
          (v[j] - rad[j] * w[j].cross(nrm)) - (v[i] + rad[i] * w[i].cross(nrm));
      end_contact(ended, stepno, t, i, j, -1, pairs_.log[k], vc.dot(nrm), c);
    }
    h = ContactHistory{};
    pairs_.open[k] = 0;
  }
  if (params_.hamaker > 0.0 && -alpha < params_.vdw_cutoff) {
    // thesis eq 4.3 (Hamaker 1937): F = A R1 R2 / (6 z^2 (R1 + R2)), attractive [N]
    const double z = std::max(-alpha, params_.vdw_min_sep);
    fo += params_.hamaker * c.r_eff / (6.0 * z * z) * nrm;
  }
}

// Pair forces summed per particle into pair_sums_ in ONE order for any thread count: the order
// of a serial loop over the pairs (k ascending) that adds each pair's force to i and subtracts it
// from j as it goes. Particle j therefore receives its pairs (a, j), a < j, by a, then its own
// pairs (j, b) by b. Thread t owns the particles of its range and their pairs, and adds directly
// when both members are its own; a pair whose j belongs to a later thread ("cross") is evaluated
// first into slots (phase 1), and after a barrier (phase 2) every thread starts its particles'
// sums with their cross terms (all from smaller k, so first in the serial order too), then walks
// its pairs in order. One thread: no cross pairs, the serial loop itself.
template <class M>
void System::pair_forces(long stepno, double t, std::vector<EndedContact>& ended, double& ratio,
                         std::size_t tid) {
  detail::PairSchedule& sched = schedule_;
  detail::Soa3& sF = pair_sums_.force;
  detail::Soa3& sT = pair_sums_.tangential;
  constexpr bool kLanesModel = std::is_same_v<M, HertzMindlin>;
  const bool lanes = kLanesModel && !params_.scalar_pairs;
  // whether the pruned lists hold: every thread's flag is read after the barrier
  if (lanes) pruned_.moved[tid].moved = moved_since_prune(tid);
  cross_pair_forces<M>(stepno, t, ended, ratio, tid);
  barrier_.wait();
  scratch_.busy[tid].start = detail::now_seconds();
  const int i0 = sched.range_begin[tid], i1 = sched.range_begin[tid + 1];
  // a particle's sums start at zero: "untouched" stands for that (most particles of a dilute
  // system have no acting pair, and their sums are then not written and read at every step).
  // The lanes path on a dense list (PrunedPairs::on) writes every sum here instead: a dense bed
  // touches nearly all, and the test and zeroing at each pair cost more than these stores (an
  // untouched sum reads as the +0.0 written here, so the bits are the same). On a dilute one
  // they cost more than they save (the 1050 bed: +15 % a step).
  const bool all = lanes && pruned_.on;
  std::uint8_t* touched = pair_sums_.touched.data();
  for (int j = i0; j < i1; ++j) {
    Eigen::Vector3d F = Eigen::Vector3d::Zero(), T = Eigen::Vector3d::Zero();
    bool on = all;
    for (int x = sched.cross_begin[j]; x < sched.cross_begin[j + 1]; ++x)
      if (sched.cross_on[x]) {
        F -= sched.cross_force[x];
        T += sched.cross_tangential[x];
        on = true;
      }
    touched[j] = on;
    if (on) {
      sF.set(j, F);
      sT.set(j, T);
    }
  }
  if constexpr (kLanesModel) {
    if (lanes) {
      if (prune_is_stale(tid)) prune_pairs(tid);
      own_pairs_lanes(stepno, t, ended, ratio, tid);
      return;
    }
  }
  own_pairs<M>(stepno, t, ended, ratio, tid);
}

// Cross pairs into their slots (ordered by (j, k): the receiving thread reads them in sequence),
// before pair_forces' barrier. All threads' cross pairs, in thread order, are shared out evenly:
// a pair's evaluation writes its own history, record and slot alone, and the contacts that end
// are sorted after the run, so any thread may take any of them. (Each thread took its own: all
// fell to thread 0 of two, 2-3 % of the pairs by the scalar path while thread 1 waited.)
template <class M>
void System::cross_pair_forces(long stepno, double t, std::vector<EndedContact>& ended,
                               double& ratio, std::size_t tid) {
  detail::PairSchedule& sched = schedule_;
  const auto nt = static_cast<std::size_t>(sched.threads);  // the split's (partition_pairs)
  std::size_t total = 0;
  for (std::size_t u = 0; u < nt; ++u) total += sched.cross_pairs[u].size();
  const std::size_t g0 = total * tid / nt, g1 = total * (tid + 1) / nt;
  std::size_t base = 0;
  for (std::size_t u = 0; u < nt && base < g1; ++u) {
    const std::vector<detail::CrossPair>& cp = sched.cross_pairs[u];
    const std::size_t b = std::max(g0, base) - base, e = std::min(g1, base + cp.size()) - base;
    for (std::size_t x = b; x < e; ++x) {
      const detail::CrossPair& c = cp[x];
      sched.cross_on[c.slot] = pair_in_reach(c.k);
      if (sched.cross_on[c.slot])
        pair_force<M>(c.k, stepno, t, ended, ratio, sched.cross_force[c.slot],
                      sched.cross_tangential[c.slot]);
    }
    base += cp.size();
  }
}

// Thread tid's own pairs, k ascending, after the cross terms (pair_forces).
template <class M>
void System::own_pairs(long stepno, double t, std::vector<EndedContact>& ended, double& ratio,
                       std::size_t tid) {
  detail::PairSchedule& sched = schedule_;
  const int i0 = sched.range_begin[tid], i1 = sched.range_begin[tid + 1];
  Eigen::Vector3d fo, to;
  detail::PairSums::View sums = pair_sums_.view();
  const detail::CrossPair* cross = sched.cross_pairs[tid].data();  // this thread's, k ascending
  for (int k = pairs_.own_begin[i0]; k < pairs_.own_begin[i1]; ++k) {
    const int i = pairs_.i[k], j = pairs_.j[k];
    if (j >= i1) {  // cross: evaluated before the barrier
      add_cross_pair<true>(sums, *cross++);
      continue;
    }
    if (pair_in_reach(k)) {
      pair_force<M>(k, stepno, t, ended, ratio, fo, to);
      add_pair(sums, i, j, fo, to);
    }
  }
}

// Whether a particle of thread tid's range has moved PrunedPairs::kRedo buffers since the prune
// (a vectorised loop; its positions are the thread's own, as are the prune's).
inline bool System::moved_since_prune(std::size_t tid) const {
  const detail::PrunedPairs& pp = pruned_;
  if (pp.made[tid] != pp.generation) return true;  // the lists are made again in any case
  if (!pp.on) return false;                        // a whole list holds until the next build
  const double lim = (pp.kRedo * pp.buffer) * (pp.kRedo * pp.buffer);
  const double *x = run_.position.x.data(), *y = run_.position.y.data(),
               *z = run_.position.z.data();
  const double *x0 = pp.position.x.data(), *y0 = pp.position.y.data(), *z0 = pp.position.z.data();
  int moved = 0;
  for (int i = schedule_.range_begin[tid]; i < schedule_.range_begin[tid + 1]; ++i) {
    const double dx = x[i] - x0[i], dy = y[i] - y0[i], dz = z[i] - z0[i];
    moved |= (dx * dx + dy * dy) + dz * dz > lim;
  }
  return moved != 0;
}

// After the barrier of pair_forces: every thread reads every flag, so all prune at one step.
inline bool System::prune_is_stale(std::size_t tid) const {
  if (pruned_.made[tid] != pruned_.generation) return true;
  for (std::size_t t = 0; t < pruned_.moved.size(); ++t)
    if (pruned_.moved[t].moved) return true;
  return false;
}

// Thread tid's pruned list from its own pairs (PrunedPairs), and the positions it holds for.
inline void System::prune_pairs(std::size_t tid) {
  detail::PrunedPairs& pp = pruned_;
  const int i0 = schedule_.range_begin[tid], i1 = schedule_.range_begin[tid + 1];
  detail::ReachTest wide = reach_test();
  wide.extra += pp.buffer;
  std::vector<int>& list = pp.inner[tid];
  list.clear();
  for (int k = pairs_.own_begin[i0]; k < pairs_.own_begin[i1]; ++k)
    if (!pp.on || pairs_.j[k] >= i1 || pairs_.open[k] || wide.near(k)) list.push_back(k);
  for (int i = i0; i < i1; ++i) pp.position.set(i, run_.position[i]);
  pp.made[tid] = pp.generation;
  if (tid == 0 && pp.on) ++pair_prunes_;  // every thread prunes at the same step
}

// The pairs list[p], list[p + 1], ... into chunk ch until it is full (PairChunk), in reach by
// pair_in_reach's test, and their histories (and records) prefetched for the kernel: lines the
// range test no longer reads. Returns the first position not scanned.
inline int System::scan_chunk(detail::PairChunk& ch, const int* list, int p, int pend,
                              int i1) const {
  const detail::ReachTest reach = reach_test();
  const std::uint8_t* open = pairs_.open.data();
  int* const pairs = ch.pairs.data();
  int* const order = ch.order.data();
  int n = 0, m = 0;
  // without branches: whether a pair is in reach is as good as random in a dense bed (one in
  // four), and its branch mispredicted (a quarter of the loop's time, perf)
  for (; p < pend && m < detail::PairChunk::kSize; ++p) {
    const int k = list[p];
    const bool cross = reach.j[k] >= i1;
    const bool on = !cross && (reach.near(k) | (open[k] != 0));  // pair_in_reach
    order[m] = cross ? -1 : n;
    pairs[n] = k;
    m += cross | on;
    n += on;
  }
  for (int e = 0; e < n; ++e) {  // a history is 56 bytes: its first and last byte's lines
    const char* h = reinterpret_cast<const char*>(&pairs_.history[pairs[e]]);
    __builtin_prefetch(h);
    __builtin_prefetch(h + sizeof(ContactHistory) - 1);
  }
  if (params_.collision_log)
    for (int e = 0; e < n; ++e) {  // and a record's 48
      const char* r = reinterpret_cast<const char*>(&pairs_.log[pairs[e]]);
      __builtin_prefetch(r);
      __builtin_prefetch(r + sizeof(ContactLog) - 1);
    }
  ch.n = n;
  ch.m = m;
  return p;
}

// Chunk ch's pairs through the kernel (those it leaves through pair_force), summed with the
// thread's cross terms in k order; cross: the thread's next cross pair. kTouch: the sums were
// not all written before (pair_forces).
template <bool kTouch>
inline void System::sum_chunk(detail::PairChunk& ch, const detail::PairContacts& views, long stepno,
                              double t, std::vector<EndedContact>& ended, double& ratio,
                              const detail::CrossPair*& cross) {
  detail::PairContacts a = views;
  a.pairs = ch.pairs.data();
  a.count = ch.n;
  a.force = detail::lanes(ch.force);
  a.tangential = detail::lanes(ch.tangential);
  a.scalar = ch.scalar.data();
  for (int e = detail::pair_contacts(a, ratio); e < ch.n; ++e) ch.scalar[e] = 1;
  detail::PairSums::View sums = pair_sums_.view();
  const std::int32_t *pi = pairs_.i.data(), *pj = pairs_.j.data();
  Eigen::Vector3d fo, to;
  for (int x = 0; x < ch.m; ++x) {
    const int e = ch.order[x];
    if (e < 0) {
      add_cross_pair<kTouch>(sums, *cross++);
      continue;
    }
    const int q = ch.pairs[e];
    if (ch.scalar[e]) {
      pair_force<HertzMindlin>(q, stepno, t, ended, ratio, fo, to);
    } else {
      fo = ch.force[e];
      to = ch.tangential[e];
    }
    add_pair<kTouch>(sums, pi[q], pj[q], fo, to);
  }
}

// own_pairs for Hertz–Mindlin, its contacts four at a time (pair_kernel.hpp): chunk by chunk,
// the pairs in reach are listed (scan_chunk), and each chunk is evaluated and summed in the
// order of own_pairs (sum_chunk) after the next one is listed, so that its histories arrive
// meanwhile.
inline void System::own_pairs_lanes(long stepno, double t, std::vector<EndedContact>& ended,
                                    double& ratio, std::size_t tid) {
  detail::PairSchedule& sched = schedule_;
  const int i1 = sched.range_begin[tid + 1];
  const Params& p = params_;
  const detail::PairContacts views{nullptr,
                                   0,
                                   pairs_.i.data(),
                                   pairs_.j.data(),
                                   detail::lanes(run_.position),
                                   detail::lanes(run_.velocity),
                                   detail::lanes(run_.omega),
                                   properties_.radius.data(),
                                   particles_.species.data(),
                                   coeff_table_.data(),
                                   species_count_,
                                   pairs_.history.data(),
                                   pairs_.open.data(),
                                   p.collision_log ? pairs_.log.data() : nullptr,
                                   p.dt,
                                   t,
                                   p.hamaker,
                                   p.vdw_cutoff,
                                   p.vdw_min_sep,
                                   {},
                                   {},
                                   nullptr};
  const detail::CrossPair* cross = sched.cross_pairs[tid].data();  // this thread's, k ascending
  detail::PairChunk* now = &scratch_.chunks[2 * tid];
  detail::PairChunk* next = &scratch_.chunks[2 * tid + 1];
  const std::vector<int>& list = pruned_.inner[tid];
  const int pend = static_cast<int>(list.size());
  int q = scan_chunk(*now, list.data(), 0, pend, i1);
  while (now->m > 0) {
    next->m = 0;
    if (q < pend) q = scan_chunk(*next, list.data(), q, pend, i1);
    if (pruned_.on)  // the sums were all written before (pair_forces)
      sum_chunk<false>(*now, views, stepno, t, ended, ratio, cross);
    else
      sum_chunk<true>(*now, views, stepno, t, ended, ratio, cross);
    std::swap(now, next);
  }
}

}  // namespace maic::dem
