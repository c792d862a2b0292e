// Simulation's cluster-pair paths (core.hpp "Kernel"; cluster_list.hpp, cluster_kernel.hpp): the
// kernel choice, the force pass over the tiles and its reduction into atom order, the energy
// computed on demand.
#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#include "engine/core.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace maic::md {

Kernel parse_kernel(const std::string& name) {
  if (name == "auto") return Kernel::Auto;
  if (name == "atom") return Kernel::Atom;
  if (name == "cluster") return Kernel::Cluster;
  if (name == "avx2") return Kernel::Avx2;
  if (name == "avx512") return Kernel::Avx512;
  throw std::invalid_argument("md: unknown kernel '" + name +
                              "'; allowed: auto, atom, cluster, avx2, avx512");
}

const char* kernel_name(Kernel k) {
  switch (k) {
    case Kernel::Auto:
      return "auto";
    case Kernel::Atom:
      return "atom";
    case Kernel::Cluster:
      return "cluster";
    case Kernel::Avx2:
      return "avx2";
    case Kernel::Avx512:
      return "avx512";
  }
  return "?";
}

bool cpu_has_avx2() {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  return avx2_kernels_built() && __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  return false;
#endif
}

bool cpu_has_avx512() {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  return avx512_kernels_built() && __builtin_cpu_supports("avx512f") && cpu_has_avx2();
#else
  return false;
#endif
}

Kernel resolve_kernel(const MDParams& p) {
  switch (p.kernel) {
    case Kernel::Auto:
      return cpu_has_avx512() ? Kernel::Avx512 : cpu_has_avx2() ? Kernel::Avx2 : Kernel::Atom;
    case Kernel::Avx512:
      if (!cpu_has_avx512())
        throw std::invalid_argument(
            "md: kernel avx512 needs an x86-64 CPU with AVX-512F, AVX2 and FMA, which this one "
            "lacks; allowed here: " +
            std::string(cpu_has_avx2() ? "auto, atom, cluster, avx2" : "auto, atom, cluster"));
      return p.kernel;
    case Kernel::Avx2:
      if (!cpu_has_avx2())
        throw std::invalid_argument(
            "md: kernel avx2 needs an x86-64 CPU with AVX2 and FMA, which this one lacks; "
            "allowed here: auto, atom, cluster");
      return p.kernel;
    default:
      return p.kernel;
  }
}

// The tile kernel of a cluster path, with or without the energy and virial.
static ClusterKernel pick_kernel(Kernel k, bool energy) {
  switch (k) {
    case Kernel::Avx512:
      return energy ? cluster_energy_avx512 : cluster_forces_avx512;
    case Kernel::Avx2:
      return energy ? cluster_energy_avx2 : cluster_forces_avx2;
    default:
      return energy ? cluster_energy_scalar : cluster_forces_scalar;
  }
}

// One pass of the tile kernel: each thread's range of entries into its own packed buffer, then
// (store_forces) each atom's force summed over the buffers in thread order 0..T-1. gather_pos:
// the positions are first copied into the clusters in the same parallel region (one fork and
// join a step less; only compute_forces, which may change the clusters, passes them).
void Simulation::cluster_pass(bool energy, bool store_forces, const double* gather_pos) const {
  const ClusterKernel kern = prepare_pass(energy);
#pragma omp parallel num_threads(nthreads_)
  {
#ifdef _OPENMP
    const int t = omp_get_thread_num();
#else
    const int t = 0;
#endif
    cluster_pass_part(t, kern, store_forces, gather_pos);
  }
}

// The buffers sized for the clusters, and the tile kernel of the pass.
ClusterKernel Simulation::prepare_pass(bool energy) const {
  const std::size_t nq = 12 * static_cast<std::size_t>(clusters_.clusters());
  for (auto& b : cbuf_) b.resize(nq);
  return pick_kernel(kernel_, energy);
}

// Thread t's part of a pass, inside a parallel region of nthreads_ threads (its barriers are the
// region's): cluster_pass, or the fused step of kick_drift_forces_slots.
void Simulation::cluster_pass_part(int t, ClusterKernel kern, bool store_forces,
                                   const double* gather_pos) const {
  const ClusterList& cl = clusters_;
  const int T = nthreads_;
  const std::size_t nq = 12 * static_cast<std::size_t>(cl.clusters());
  // store_forces: only from compute_forces. The packed forces are the integrator's inside
  // run()/step(); outside them the atom-order copy is written too.
  double* out = const_cast<double*>(force_.data());
  double* fq = fq_.data();
  const bool to_atoms = !in_slots_;
  const auto [s0, s1] = cl.owned_slots(t);
  if (gather_pos) {
    ClusterList& g = const_cast<ClusterList&>(cl);
    for (int s = s0; s < s1; ++s) g.gather_slot(gather_pos, s);
#pragma omp barrier
  }
  // Only the blocks this range writes to are zeroed (and later read): the rest of a
  // thread's buffer is not touched, so a core does not pull the other's lines.
  double* f = cbuf_[t].data();
  const std::vector<std::uint8_t>& mine = cl.touched(t);
  constexpr std::size_t kBlockDoubles = 12 * ClusterList::kBlock;
  for (std::size_t b = 0; b < mine.size(); ++b)
    if (mine[b]) std::fill(f + b * kBlockDoubles, f + std::min(nq, (b + 1) * kBlockDoubles), 0.0);
  ClusterKernelArgs a;
  a.entries = cl.entries().data();
  a.e0 = cl.ranges()[t];
  a.e1 = cl.ranges()[t + 1];
  a.jc = cl.j_clusters().data();
  a.xq = cl.coords();
  a.side = cl.sides();
  a.shifts = cl.shift(0);
  a.f = f;
  a.rc2 = lj_.rc2;
  a.eshift = lj_.eshift;
  a.e12 = p_.epsilon_12;
  a.cross = cross();
  kern(a);
  partial_[t] = {a.pe, a.vir};
  if (!store_forces) return;
#pragma omp barrier
  const int* perm = cl.perm();
  for (int s = s0; s < s1; ++s) {
    const int at = perm[s];
    if (at < 0) continue;
    const int c = s / kClusterSize, b = c / ClusterList::kBlock;
    const std::size_t k = 12 * static_cast<std::size_t>(c) + s % kClusterSize;
    // an untouched buffer is read as the 0.0 it would hold: the sum is the full one's bits
    for (int d = 0; d < 3; ++d) {
      double sum = cl.touched(0)[b] ? cbuf_[0][k + 4 * d] : 0.0;
      for (int u = 1; u < T; ++u) sum += cl.touched(u)[b] ? cbuf_[u][k + 4 * d] : 0.0;
      fq[k + 4 * d] = sum;
      if (to_atoms) out[3 * static_cast<std::size_t>(at) + d] = sum;
    }
  }
}

const EnergyTerms& Simulation::terms() const {
  if (!terms_valid_) {
    cluster_pass(true, false);
    terms_ = {};
    for (const auto& e : partial_) {
      terms_.potential += e.potential;
      terms_.virial += e.virial;
    }
    terms_valid_ = true;
  }
  return terms_;
}

std::size_t Simulation::pairs_evaluated() const {
  if (kernel_ == Kernel::Atom) return list_.pair_count();
  return kClusterSize * kClusterSize * clusters_.tiles();
}

}  // namespace maic::md
