// Simulation's state in the clusters' slot order (core.hpp, "Cluster paths"; cluster_list.hpp).
//
// Why: the caller's atom order is not the spatial order of the clusters, so when the velocity
// Verlet update ran over atom indices and the force pass over clusters, each step moved an
// atom's position, velocity and force between the two cores' caches three times (the update,
// the gather into the clusters, the reduction out of them); on the 2 x 1004 deck the update
// and the gather and reduction took 3-4x their one-thread CPU time on two threads. Inside
// run() and step() the positions stay in the list's packed coordinates, and the velocities and
// forces are packed the same way, and every per-atom loop gives each thread the slots of its
// own work range (ClusterList::owned_slots), so a core mostly touches lines it wrote itself.
// Each element sees the same operations in the same order as in the atom-order loops, so the
// results are the same bits.
#include <algorithm>

#include "engine/core.hpp"
#include "engine/prefetch_write.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace maic::md {

namespace {

int this_thread() {
#ifdef _OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}

// Index of coordinate d of slot s in a packed array (12 doubles a cluster: x0..x3 y0..y3 z0..z3).
inline std::size_t packed(int s, int d) {
  return 12 * static_cast<std::size_t>(s / kClusterSize) + 4 * d + s % kClusterSize;
}

}  // namespace

// After a search: the velocities into the new slots, the reference positions of the
// displacement tests, and zero forces (the force pass follows; fillers keep zero velocity and
// force, so the update leaves them where they are parked).
void Simulation::reset_slot_state() {
  const std::size_t nq = 12 * static_cast<std::size_t>(clusters_.clusters());
  vq_.resize(nq);
  fq_.resize(nq);
  xbq_.resize(nq);
  xpq_.resize(nq);
  const int* perm = clusters_.perm();
  const double* xq = clusters_.coords();
#pragma omp parallel num_threads(nthreads_)
  {
    const auto [s0, s1] = clusters_.owned_slots(this_thread());
    const std::size_t k0 = 3 * static_cast<std::size_t>(s0), k1 = 3 * static_cast<std::size_t>(s1);
    std::fill(vq_.begin() + k0, vq_.begin() + k1, 0.0);
    std::fill(fq_.begin() + k0, fq_.begin() + k1, 0.0);
    std::copy(xq + k0, xq + k1, xbq_.begin() + k0);
    std::copy(xq + k0, xq + k1, xpq_.begin() + k0);
    for (int s = s0; s < s1; ++s)
      if (perm[s] >= 0)
        for (int d = 0; d < 3; ++d)
          vq_[packed(s, d)] = vel_[3 * static_cast<std::size_t>(perm[s]) + d];
  }
}

namespace {

// Calls fn(k, a) for every coordinate of every atom in the slots of each thread's own clusters:
// k its index in the packed arrays, a in the atom-order ones.
template <class Fn>
void for_each_owned_coordinate(const ClusterList& cl, int nthreads, Fn&& fn) {
  const int* perm = cl.perm();
#pragma omp parallel num_threads(nthreads)
  {
    const auto [s0, s1] = cl.owned_slots(this_thread());
    for (int s = s0; s < s1; ++s) {
      const int at = perm[s];
      if (at < 0) continue;
      for (int d = 0; d < 3; ++d) fn(packed(s, d), 3 * static_cast<std::size_t>(at) + d);
    }
  }
}

// One cluster's 12 coordinates (x0..x3 y0..y3 z0..z3): the kicks, the drift, and the squared
// displacements of its four atoms from b and p (summed over x, y, z in that order) raising mb
// and mp. Why its own function: the arrays are distinct, and saying so (restrict) lets GCC
// vectorise the loops, which it did not do across the aliasing pointers of the caller (perf: the
// update ran scalar, a twelfth of a 2 x 1004 step). Each element sees the same operations in
// the same order, so the bits are those of the scalar loop.
inline void kick_drift_cluster(double* __restrict x, double* __restrict v,
                               const double* __restrict f, const double* __restrict xb,
                               const double* __restrict xp, double h, double dt, bool close_kick,
                               double& mb, double& mp) {
  if (close_kick)
    for (int k = 0; k < 12; ++k) v[k] += h * f[k];
  for (int k = 0; k < 12; ++k) v[k] += h * f[k];
  for (int k = 0; k < 12; ++k) x[k] += dt * v[k];
  double db[kClusterSize], dp[kClusterSize];
  for (int p = 0; p < kClusterSize; ++p) {
    const double u = x[p] - xb[p], w = x[p] - xp[p];
    db[p] = u * u;
    dp[p] = w * w;
  }
  for (int d = 1; d < 3; ++d)
    for (int p = 0; p < kClusterSize; ++p) {
      const double u = x[4 * d + p] - xb[4 * d + p], w = x[4 * d + p] - xp[4 * d + p];
      db[p] += u * u;
      dp[p] += w * w;
    }
  for (int p = 0; p < kClusterSize; ++p) {
    mb = std::max(mb, db[p]);
    mp = std::max(mp, dp[p]);
  }
}

}  // namespace

// Atom order -> slots: the caller may have written positions or velocities since the last call
// (FIRE sets velocities, tests move atoms).
void Simulation::enter_slots() {
  if (kernel_ == Kernel::Atom) return;
  double* xq = clusters_.coords();
  for_each_owned_coordinate(clusters_, nthreads_, [&](std::size_t k, std::size_t a) {
    xq[k] = pos_[a];
    vq_[k] = vel_[a];
  });
  in_slots_ = true;
}

// Slots -> atom order: positions, velocities and forces, for the caller and for the search.
void Simulation::leave_slots() const {
  if (kernel_ == Kernel::Atom) return;
  const double* xq = clusters_.coords();
  double* x = const_cast<double*>(pos_.data());
  double* v = const_cast<double*>(vel_.data());
  double* f = const_cast<double*>(force_.data());
  for_each_owned_coordinate(clusters_, nthreads_, [&](std::size_t k, std::size_t a) {
    x[a] = xq[k];
    v[a] = vq_[k];
    f[a] = fq_[k];
  });
}

// kick_drift (core.cpp) on the packed arrays, thread t's slots: the same operations on each
// element, the same squared displacements (summed over x, y, z in that order); their maxima
// over the thread's atoms (from the search's positions: b; the prune's: p) raise mb and mp.
void Simulation::kick_drift_part(int t, double h, double dt, bool close_kick, double& mb,
                                 double& mp) {
  double* x = clusters_.coords();
  double* v = vq_.data();
  const double* f = fq_.data();
  const double* xb = xbq_.data();
  const double* xp = xpq_.data();
  const auto [s0, s1] = clusters_.owned_slots(t);
  const int c1 = s1 / kClusterSize;
  for (int c = s0 / kClusterSize; c < c1; ++c) {
    const std::size_t q = 12 * static_cast<std::size_t>(c);
    // the coordinates ahead, for writing: the other thread's kernel read them (the j side of
    // its tiles across the split), so each line needs an invalidation before our store, and
    // asked for early these overlap instead of stalling the loop one by one
    if (c + 8 < c1) {  // cluster c + 8's 96 bytes: two lines
      prefetch_for_write(x + q + 96);
      prefetch_for_write(x + q + 104);
    }
    kick_drift_cluster(x + q, v + q, f + q, xb + q, xp + q, h, dt, close_kick, mb, mp);
  }
}

// A step of the cluster paths up to its forces, in one parallel region: the kick and drift,
// then, after a barrier, every thread's maxima read by each; when the list holds (no search, no
// prune), the force pass follows in the same region (its fork and join, ~2 us on a two-vCPU
// VM, were a twentieth of a 2 x 1004 step). Returns what the list needs, as kick_drift: 2 =
// search again, 1 = prune, 0 = the forces are computed.
int Simulation::kick_drift_forces_slots(double h, double dt, bool close_kick) {
  const double lim_b = 0.25 * outer_skin() * outer_skin(), lim_p = 0.25 * p_.skin * p_.skin;
  const ClusterKernel kern = prepare_pass(false);
  const int T = nthreads_;
  if (static_cast<int>(moved_.size()) < T) moved_.resize(T);
  int update = 0;
#pragma omp parallel num_threads(T)
  {
    const int t = this_thread();
    double mb = 0.0, mp = 0.0;
    kick_drift_part(t, h, dt, close_kick, mb, mp);
    moved_[t] = {mb, mp};
#pragma omp barrier
    for (int u = 0; u < T; ++u) mb = std::max(mb, moved_[u].b), mp = std::max(mp, moved_[u].p);
    const int need = mb > lim_b ? 2 : (mp > lim_p ? 1 : 0);
    if (t == 0) update = need;
    if (need == 0) cluster_pass_part(t, kern, true, nullptr);
  }
  if (update == 0) terms_valid_ = false;
  return update;
}

// Steps first.. of run() in one parallel region while the list holds: per step two barriers
// (after the kick and drift; between the tile kernel and the reduction) and no fork or join. A
// step's reduction writes only the thread's own slots, which the next kick reads, so no barrier
// follows it. The first step whose list needs a search or a prune leaves the region (every
// thread reads the same maxima, so all leave together); its update and forces are done here,
// as advance() does them. Returns the next step to run. The same operations on every element in
// the same order as advance() step by step: the same bits.
long Simulation::run_slots(long first, long nsteps) {
  const double dt = p_.dt, h = 0.5 * dt;
  const double lim_b = 0.25 * outer_skin() * outer_skin(), lim_p = 0.25 * p_.skin * p_.skin;
  const ClusterKernel kern = prepare_pass(false);
  const int T = nthreads_;
  if (static_cast<int>(moved_.size()) < T) moved_.resize(T);
  long stop = nsteps;
  int update = 0;
#pragma omp parallel num_threads(T)
  {
    const int t = this_thread();
    for (long k = first; k < nsteps; ++k) {
      double mb = 0.0, mp = 0.0;
      kick_drift_part(t, h, dt, k > 0, mb, mp);
      moved_[t] = {mb, mp};
#pragma omp barrier
      for (int u = 0; u < T; ++u) mb = std::max(mb, moved_[u].b), mp = std::max(mp, moved_[u].p);
      const int need = mb > lim_b ? 2 : (mp > lim_p ? 1 : 0);
      if (need != 0) {
        if (t == 0) update = need, stop = k;
        break;
      }
      cluster_pass_part(t, kern, true, nullptr);
    }
  }
  if (stop > first) terms_valid_ = false;
  steps_ += stop - first;
  if (stop == nsteps) return nsteps;
  if (update == 2) rebuild_list();
  if (update == 1) prune_list();
  compute_forces();
  ++steps_;
  return stop + 1;
}

void Simulation::closing_kick_slots(double h) {
  double* v = vq_.data();
  const double* f = fq_.data();
#pragma omp parallel num_threads(nthreads_)
  {
    const auto [s0, s1] = clusters_.owned_slots(this_thread());
    const std::size_t k0 = 3 * static_cast<std::size_t>(s0), k1 = 3 * static_cast<std::size_t>(s1);
    for (std::size_t k = k0; k < k1; ++k) v[k] += h * f[k];
  }
}

}  // namespace maic::md
