// The LJ potential and the NVE integrator of core.hpp; the neighbour list is built in
// neighbor_list.cpp.
#include "engine/core.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace maic::md {

namespace {

int max_threads() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

int thread_id() {
#ifdef _OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// LJ (Jones 1924), truncated at rc and shifted by phi(rc) (Allen & Tildesley 1987, sec. 5.2.3).

LJ::LJ(double cutoff, bool shift) : rc(cutoff), rc2(cutoff * cutoff) {
  if (!(cutoff > 0.0)) throw std::invalid_argument("md: the LJ cutoff must be > 0 sigma");
  const double s6 = 1.0 / (rc2 * rc2 * rc2);
  eshift = shift ? 4.0 * s6 * (s6 - 1.0) : 0.0;
}

double LJ::energy(double r) const {
  if (r >= rc) return 0.0;
  const double s6 = std::pow(r, -6);
  return 4.0 * s6 * (s6 - 1.0) - eshift;
}

double LJ::force(double r) const {
  if (r >= rc) return 0.0;
  const double s6 = std::pow(r, -6);
  return 24.0 * s6 * (2.0 * s6 - 1.0) / r;
}

// ---------------------------------------------------------------------------------------------
// Simulation

Simulation::Simulation(std::vector<double> pos, std::vector<double> vel, const MDParams& p)
    : p_(p), lj_(p.cutoff, p.shift), pos_(std::move(pos)), vel_(std::move(vel)) {
  if (pos_.size() % 3 != 0) throw std::invalid_argument("md: positions must be flat xyz");
  n_ = static_cast<int>(pos_.size() / 3);
  if (vel_.empty()) vel_.assign(pos_.size(), 0.0);
  if (vel_.size() != pos_.size())
    throw std::invalid_argument("md: velocities and positions differ in size");
  if (!(p_.dt > 0.0)) throw std::invalid_argument("md: time step must be > 0 tau");
  if (!(p_.skin >= 0.0)) throw std::invalid_argument("md: skin must be >= 0 sigma");
  if (!(p_.outer_skin >= 0.0)) throw std::invalid_argument("md: outer_skin must be >= 0 sigma");
  if (p_.box.periodic && !(p_.box.length > 0.0))
    throw std::invalid_argument("md: periodic box needs a length > 0");
  if (p_.box.periodic && std::floor(p_.box.length / (p_.cutoff + p_.skin)) < 3)
    throw std::invalid_argument(
        "md: periodic box edge " + std::to_string(p_.box.length) +
        " sigma is shorter than 3 (rc + skin) = " + std::to_string(3 * (p_.cutoff + p_.skin)));
  if (!(p_.epsilon_12 >= 0.0) || !std::isfinite(p_.epsilon_12))
    throw std::invalid_argument("md: epsilon_12 must be >= 0 (a fraction of epsilon)");
  if (p_.split < 0 || p_.split > n_)
    throw std::invalid_argument("md: split must lie in [0, number of atoms]");
  nthreads_ = p_.threads > 0 ? p_.threads : max_threads();
  nthreads_ = std::max(1, std::min(nthreads_, std::max(1, n_ / 64)));
  kernel_ = resolve_kernel(p_);
  force_.assign(pos_.size(), 0.0);
  if (nthreads_ > 1 && kernel_ == Kernel::Atom)
    buffers_.assign(nthreads_, std::vector<double>(pos_.size(), 0.0));
  if (kernel_ != Kernel::Atom) cbuf_.resize(nthreads_);
  partial_.assign(nthreads_, {});
  compute_forces();
}

void Simulation::positions_changed() {
  list_valid_ = false;
  compute_forces();
}

// Periodic boxes: at most L/3 - rc, as the cluster search images each column once.
double Simulation::outer_skin() const {
  if (kernel_ == Kernel::Atom) return p_.skin;
  const double cap = p_.box.periodic ? p_.box.length / 3.0 - p_.cutoff : p_.outer_skin;
  return std::max(p_.skin, std::min(p_.outer_skin, cap));
}

// Verlet's rule (header comment) for the search's skin (the atom kernel; the cluster paths
// have kick_drift_part, which also applies it to the pruned list's skin): 2 = search again,
// 0 = keep. Fused with the first half kick and the drift of velocity Verlet (header comment):
// one pass over the atoms and one parallel region a step instead of two; close_kick adds the
// previous step's closing half kick first (run()). Each element sees the operations of the
// separate loops in their order, so the bits are those of kick; drift; test.
int Simulation::kick_drift(double h, double dt, bool close_kick) {
  const double lim_b = 0.25 * p_.skin * p_.skin;
  double mb = 0.0;
  double* x = pos_.data();
  double* v = vel_.data();
  const double* f = force_.data();
  const double* xb = pos_at_build_.data();
#pragma omp parallel for num_threads(nthreads_) schedule(static) reduction(max : mb)
  for (int i = 0; i < n_; ++i) {
    double db = 0.0;
    for (int d = 0; d < 3; ++d) {
      const std::size_t k = 3 * static_cast<std::size_t>(i) + d;
      if (close_kick) v[k] += h * f[k];
      v[k] += h * f[k];
      x[k] += dt * v[k];
      const double u = x[k] - xb[k];
      db += u * u;
    }
    mb = std::max(mb, db);
  }
  return mb > lim_b ? 2 : 0;
}

// Only inside run()/step() (advance): the packed coordinates are the current positions.
void Simulation::prune_list() {
  clusters_.prune(p_.cutoff + p_.skin, nthreads_);
  const double* xq = clusters_.coords();
  std::copy(xq, xq + xpq_.size(), xpq_.begin());
  ++prunes_;
}

void Simulation::rebuild_list() {
  if (in_slots_) leave_slots();  // the search sorts the atom-order positions
  const long n3 = static_cast<long>(pos_.size());
  const bool atom = kernel_ == Kernel::Atom;  // the cluster paths keep xbq_ instead
  if (atom) pos_at_build_.resize(pos_.size());
  double* x = pos_.data();
  double* x0 = pos_at_build_.data();
  const bool periodic = p_.box.periodic;
  const double L = p_.box.length;
#pragma omp parallel for num_threads(nthreads_) schedule(static)
  for (long k = 0; k < n3; ++k) {
    if (periodic) {
      x[k] -= L * std::floor(x[k] / L);
      if (x[k] >= L) x[k] -= L;
    }
    if (atom) x0[k] = x[k];
  }
  ++builds_;
  list_valid_ = true;
  if (kernel_ != Kernel::Atom) {
    // the AVX-512 path keeps the AVX2 list tests: the same arithmetic, so the same list
    const bool avx2 = kernel_ == Kernel::Avx2 || kernel_ == Kernel::Avx512;
    clusters_.build(pos_.data(), n_, p_.box, p_.cutoff + outer_skin(), cross() ? p_.split : 0,
                    nthreads_, avx2 ? tile_within_avx2 : tile_within_scalar,
                    avx2 ? prune_entry_avx2 : prune_entry_scalar);
    clusters_.prune(p_.cutoff + p_.skin, nthreads_);
    reset_slot_state();
    return;
  }
  list_.build(pos_.data(), n_, p_.box, p_.cutoff + p_.skin, nthreads_);
  if (nthreads_ > 1) {
    // Blocks of kBlock atoms that each thread's half list writes to (its own atoms and their
    // neighbours): only these are zeroed and summed in the force reduction.
    const int nblk = (n_ + kBlock - 1) / kBlock;
    touched_.resize(nthreads_);
#pragma omp parallel num_threads(nthreads_)
    {
      const int t = thread_id();
      const NeighborList::Chunk& c = list_.chunks()[t];
      std::vector<char>& mask = touched_[t];
      mask.assign(nblk, 0);
      for (int i = c.i0; i < c.i1; ++i) mask[i / kBlock] = 1;
      for (const std::uint32_t code : c.nbr) mask[(code & NeighborList::kIndexMask) / kBlock] = 1;
    }
  }
}

bool Simulation::cross() const {
  return p_.split > 0 && p_.split < n_ && p_.epsilon_12 != 1.0;
}

void Simulation::compute_forces() {
  if (!list_valid_) rebuild_list();
  if (kernel_ != Kernel::Atom) {
    cluster_pass(false, true, in_slots_ ? nullptr : pos_.data());
    terms_valid_ = false;
    return;
  }
  if (p_.box.periodic)
    cross() ? force_kernel<true, true>() : force_kernel<true, false>();
  else
    cross() ? force_kernel<false, true>() : force_kernel<false, false>();
  terms_valid_ = true;
}

template <bool Periodic, bool Cross>
void Simulation::force_kernel() {
  const int T = nthreads_;
  const int split = p_.split;
  const double e12 = p_.epsilon_12;
  const std::size_t n3 = pos_.size();
  const double rc2 = lj_.rc2, eshift = lj_.eshift;
  const double* __restrict x = pos_.data();
  const int nblk = (n_ + kBlock - 1) / kBlock;
#pragma omp parallel num_threads(T)
  {
    const int t = thread_id();
    double* __restrict f = T == 1 ? force_.data() : buffers_[t].data();
    if (T == 1) {
      std::fill(f, f + n3, 0.0);
    } else {
      const char* mask = touched_[t].data();
      for (int b = 0; b < nblk; ++b)
        if (mask[b]) {
          const std::size_t k0 = 3 * static_cast<std::size_t>(b) * kBlock;
          std::fill(f + k0, f + std::min(n3, k0 + 3 * kBlock), 0.0);
        }
    }
    const NeighborList::Chunk& c = list_.chunks()[t];
    const std::uint32_t* nb = c.nbr.data();
    const int* st = c.start.data();
    double pe = 0.0, vir = 0.0;
    for (int i = c.i0; i < c.i1; ++i) {
      const double xi = x[3 * i], yi = x[3 * i + 1], zi = x[3 * i + 2];
      double fx = 0.0, fy = 0.0, fz = 0.0;
      const int k1 = st[i - c.i0 + 1];
      for (int k = st[i - c.i0]; k < k1; ++k) {
        const std::uint32_t code = nb[k];
        const std::size_t j = code & NeighborList::kIndexMask;
        double dx = xi - x[3 * j], dy = yi - x[3 * j + 1], dz = zi - x[3 * j + 2];
        if constexpr (Periodic) {
          const double* s = list_.shift(static_cast<int>(code >> NeighborList::kImageShift));
          dx -= s[0];
          dy -= s[1];
          dz -= s[2];
        }
        const double r2 = dx * dx + dy * dy + dz * dz;
        if (r2 < rc2) {
          const double sr2 = 1.0 / r2;
          const double sr6 = sr2 * sr2 * sr2;
          double fr = 24.0 * sr6 * (2.0 * sr6 - 1.0) * sr2;  // |F|/r [epsilon/sigma^2]
          if constexpr (Cross) {
            const double s = (i < split) != (static_cast<int>(j) < split) ? e12 : 1.0;
            fr *= s;
            pe += s * (4.0 * sr6 * (sr6 - 1.0) - eshift);
          } else {
            pe += 4.0 * sr6 * (sr6 - 1.0) - eshift;
          }
          vir += fr * r2;
          fx += fr * dx;
          fy += fr * dy;
          fz += fr * dz;
          f[3 * j] -= fr * dx;
          f[3 * j + 1] -= fr * dy;
          f[3 * j + 2] -= fr * dz;
        }
      }
      f[3 * i] += fx;
      f[3 * i + 1] += fy;
      f[3 * i + 2] += fz;
    }
    partial_[t] = {pe, vir};
    if (T > 1) {
#pragma omp barrier
      // Sum the touched blocks of the T buffers in thread order 0..T-1 (deterministic).
#pragma omp for schedule(static)
      for (int b = 0; b < nblk; ++b) {
        const std::size_t k0 = 3 * static_cast<std::size_t>(b) * kBlock;
        const std::size_t k1 = std::min(n3, k0 + 3 * kBlock);
        bool first = true;
        for (int u = 0; u < T; ++u) {
          if (!touched_[u][b]) continue;
          const double* src = buffers_[u].data();
          if (first)
            std::copy(src + k0, src + k1, force_.data() + k0);
          else
            for (std::size_t k = k0; k < k1; ++k) force_[k] += src[k];
          first = false;
        }
        if (first) std::fill(force_.data() + k0, force_.data() + k1, 0.0);
      }
    }
  }
  terms_ = {};
  for (const auto& e : partial_) {
    terms_.potential += e.potential;
    terms_.virial += e.virial;
  }
}

void Simulation::step(double dt) {
  if (!list_valid_) compute_forces();
  enter_slots();
  advance(dt, false);
  closing_kick(0.5 * dt);
  leave_slots();
  in_slots_ = false;
}

// One step up to its forces: kick, drift, list update, forces (the closing half kick is left to
// the caller: step(), or run() fused with the next step's first one).
void Simulation::advance(double dt, bool close_kick) {
  if (in_slots_) {  // the forces computed with the kick unless the list needs an update
    const int update = kick_drift_forces_slots(0.5 * dt, dt, close_kick);
    if (update == 2) rebuild_list();
    if (update == 1) prune_list();
    if (update != 0) compute_forces();
  } else {
    const int update = kick_drift(0.5 * dt, dt, close_kick);
    if (update == 2) rebuild_list();
    compute_forces();
  }
  ++steps_;
}

void Simulation::closing_kick(double h) {
  if (in_slots_) return closing_kick_slots(h);
  const long n3 = static_cast<long>(pos_.size());
  double* v = vel_.data();
  const double* f = force_.data();
#pragma omp parallel for num_threads(nthreads_) schedule(static)
  for (long k = 0; k < n3; ++k) v[k] += h * f[k];
}

// The closing half kick of each step is fused with the next step's first (kick_drift): the
// same operations on each element in the same order as nsteps calls of step().
void Simulation::run(long nsteps) {
  if (nsteps <= 0) return;
  if (!list_valid_) compute_forces();
  enter_slots();
  for (long s = 0; s < nsteps;) {
    if (in_slots_) {
      s = run_slots(s, nsteps);
    } else {
      advance(p_.dt, s > 0);
      ++s;
    }
  }
  closing_kick(0.5 * p_.dt);
  leave_slots();
  in_slots_ = false;
}

double Simulation::kinetic_energy() const {
  double s = 0.0;
  for (double v : vel_) s += v * v;
  return 0.5 * s;
}

double Simulation::pressure() const {
  if (!p_.box.periodic) return 0.0;
  const double V = p_.box.length * p_.box.length * p_.box.length;
  return (2.0 * kinetic_energy() + virial()) / (3.0 * V);
}

}  // namespace maic::md
