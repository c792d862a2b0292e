// The Hertz–Mindlin pair contacts of pair_kernel.hpp, four per block in V4 lanes
// (particle_lanes.hpp; the block is written for a lane width W). Every line is an operation of
// the scalar path (system_pair_forces.hpp's pair_force, contact_touch.hpp, contact.hpp's
// contact_force, contact_hertz_mindlin.hpp's force) in its order; where the scalar code branches,
// both sides are computed and selected.

// V4 values cross only inlined calls here (see particle_lanes.hpp), the headers' too
#pragma GCC diagnostic ignored "-Wpsabi"

#include "engine/pair_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <utility>

#include "engine/contact_touch.hpp"
#include "engine/particle_lanes.hpp"

namespace maic::dem::detail {

namespace {

template <class V>
using MaskOf = decltype(V{} < V{});
template <class V>
constexpr int kWidth = sizeof(V) / sizeof(double);

// A vector of f(0) .. f(W - 1), built in registers (lane stores into a vector on the stack cost
// a failed store forwarding at the vector's load)
template <class V, class F, std::size_t... L>
[[gnu::always_inline]] inline V lanes_of(F f, std::index_sequence<L...>) {
  return V{f(L)...};
}
template <class V, class F>
[[gnu::always_inline]] inline V lanes_of(F f) {
  return lanes_of<V>(f, std::make_index_sequence<kWidth<V>>{});
}
template <class V>
[[gnu::always_inline]] inline V gather(const double* p, const int* idx) {
  return lanes_of<V>([&](std::size_t l) { return p[idx[l]]; });
}
template <class V>
[[gnu::always_inline]] inline Vec3<V> gather(const Lanes3& p, const int* idx) {
  return {gather<V>(p.x, idx), gather<V>(p.y, idx), gather<V>(p.z, idx)};
}
template <class V>
[[gnu::always_inline]] inline void store_lanes(double* p, int i, V v) {
  std::memcpy(p + i, &v, sizeof v);
}
// lane masks from per-lane truths
template <class V, class F>
[[gnu::always_inline]] inline MaskOf<V> mask_of(F f) {
  return lanes_of<MaskOf<V>>([&](std::size_t l) { return -static_cast<long long>(f(l)); });
}

// One block's inputs, gathered lane by lane from the pair list and the particle arrays.
template <class V>
struct PairLanes {
  Vec3<V> xi, xj, vi, vj, wi, wj;         // the two particles' position, velocity, spin
  V ri, rj;                               // radii [m]
  Vec3<V> shear;                          // the history's shear displacement [m]
  MaskOf<V> open;                         // the history is open (a contact of the last step)
  V r_eff, mu, e_eff, g_eff, gn_c, gt_c;  // the pair's coefficients (contact_hertz_mindlin.hpp)
};

template <class V>
[[gnu::always_inline]] inline PairLanes<V> gather_pairs(const PairContacts& a, const int* ks) {
  constexpr int W = kWidth<V>;
  int i[W], j[W];
  const ContactHistory* h[W];
  const PairCoeffs* c[W];
  for (int l = 0; l < W; ++l) {
    i[l] = a.pi[ks[l]];
    j[l] = a.pj[ks[l]];
    h[l] = &a.history[ks[l]];
    int si = a.species[i[l]], sj = a.species[j[l]];  // System::pair_coeffs
    if (sj < si) std::swap(si, sj);
    c[l] = &a.coeffs[si * (a.species_count + 1) + sj];
  }
  PairLanes<V> p;
  p.xi = gather<V>(a.position, i);
  p.xj = gather<V>(a.position, j);
  p.vi = gather<V>(a.velocity, i);
  p.vj = gather<V>(a.velocity, j);
  p.wi = gather<V>(a.omega, i);
  p.wj = gather<V>(a.omega, j);
  p.ri = gather<V>(a.radius, i);
  p.rj = gather<V>(a.radius, j);
  p.shear = {lanes_of<V>([&](std::size_t l) { return h[l]->t.x(); }),
             lanes_of<V>([&](std::size_t l) { return h[l]->t.y(); }),
             lanes_of<V>([&](std::size_t l) { return h[l]->t.z(); })};
  p.open = mask_of<V>([&](std::size_t l) { return h[l]->active != 0; });
  p.r_eff = lanes_of<V>([&](std::size_t l) { return c[l]->r_eff; });
  p.mu = lanes_of<V>([&](std::size_t l) { return c[l]->friction; });
  p.e_eff = lanes_of<V>([&](std::size_t l) { return c[l]->e_eff; });
  p.g_eff = lanes_of<V>([&](std::size_t l) { return c[l]->g_eff; });
  p.gn_c = lanes_of<V>([&](std::size_t l) { return c[l]->gn_c; });
  p.gt_c = lanes_of<V>([&](std::size_t l) { return c[l]->gt_c; });
  return p;
}

// HertzMindlin::force's results in lanes (its ContactResult, and the new shear history).
template <class V>
struct ForceLanes {
  V fn, ft2, ftn;  // ftn: |F_t| at the cap, else -1
  Vec3<V> ft, shear;
};

// HertzMindlin::force (contact_hertz_mindlin.hpp), line by line; s: the shear history, zero
// where the contact starts (touch's fresh history).
template <class V>
[[gnu::always_inline]] inline ForceLanes<V> hertz_mindlin(const PairLanes<V>& p, const Vec3<V>& n,
                                                          V alpha, V vn, const Vec3<V>& vt,
                                                          Vec3<V> s, double dt) {
  ForceLanes<V> r;
  const V zero = V{} + 0.0;
  const V sq = sqrtv(p.r_eff * alpha);
  const V st = 8.0 * p.g_eff * sq;
  const V kn = 4.0 / 3.0 * p.e_eff * sq;
  const V q4 = sqrtv(sq);
  const V gn = p.gn_c * q4;
  const V gt = p.gt_c * q4;
  r.fn = kn * alpha - gn * vn;
  // the history rotated into the tangent plane, its magnitude kept
  const V s2 = dot(s, s);
  const V ns = dot(n, s);
  s = {s.x - n.x * ns, s.y - n.y * ns, s.z - n.z * ns};
  const V sp2 = dot(s, s);
  const auto rescale = (sp2 > 0.0) & (sp2 != s2);
  if (any(rescale)) s = select3(rescale, sqrtv(s2 / sp2) * s, s);
  s = {s.x + vt.x * dt, s.y + vt.y * dt, s.z + vt.z * dt};
  const V lim = p.mu * max0(r.fn);
  Vec3<V> ft = st * s;
  V ft2 = dot(ft, ft);
  r.ftn = zero - 1.0;
  const auto slide = sqrt_exceeds_lanes(ft2, lim);
  if (any(slide)) {  // the spring at the cap, s consistent with it
    const Vec3<V> capped = (lim / sqrtv(ft2)) * ft;
    s = select3(slide, (1.0 / st) * capped, s);
    ft = select3(slide, capped, ft);
    ft2 = select(slide, lim * lim, ft2);
    r.ftn = select(slide, lim, r.ftn);
  }
  // sticking: spring and dashpot, within the cap
  Vec3<V> fs = {ft.x + gt * vt.x, ft.y + gt * vt.y, ft.z + gt * vt.z};
  V fs2 = dot(fs, fs);
  const auto cap = not_mask(slide) & sqrt_exceeds_lanes(fs2, lim);
  if (any(cap)) {
    fs = select3(cap, (lim / sqrtv(fs2)) * fs, fs);
    fs2 = select(cap, lim * lim, fs2);
    r.ftn = select(cap, lim, r.ftn);
  }
  r.ft = select3(slide, ft, fs);
  r.ft2 = select(slide, ft2, fs2);
  r.shear = s;
  return r;
}

// Block of entries ks[0 .. W - 1], written at out (inlined into every copy of pair_contacts).
template <class V>
[[gnu::always_inline]] inline void pair_block(const PairContacts& a, const int* ks, int out,
                                              double& ratio) {
  const PairLanes<V> p = gather_pairs<V>(a, ks);
  const V zero = V{} + 0.0;
  const Vec3<V> zero3{zero, zero, zero};
  // pair_force: the normal, the overlap, the contact points' relative velocity
  const Vec3<V> d = p.xj - p.xi;
  const V r = sqrtv(dot(d, d));
  const Vec3<V> n = (1.0 / r) * d;
  const V alpha = (p.ri + p.rj) - r;
  const auto touching = alpha > 0.0;
  const Vec3<V> vc = (p.vj - p.rj * cross(p.wj, n)) - (p.vi + p.ri * cross(p.wi, n));
  // contact_force: vn, vt; touch: a contact that starts has a fresh history
  const V vn = dot(vc, n);
  const Vec3<V> vt{vc.x - vn * n.x, vc.y - vn * n.y, vc.z - vn * n.z};
  const ForceLanes<V> c = hertz_mindlin(p, n, alpha, vn, vt, select3(p.open, p.shear, zero3), a.dt);
  const V mfn = -c.fn;
  Vec3<V> fo =
      select3(touching, Vec3<V>{mfn * n.x + c.ft.x, mfn * n.y + c.ft.y, mfn * n.z + c.ft.z}, zero3);
  const Vec3<V> to = select3(touching, cross(n, c.ft), zero3);
  if (a.hamaker > 0.0) {  // thesis eq 4.3 (Hamaker 1937): F = A R* / (6 z^2) [N], attractive
    const V gap = -alpha;
    const V z = select(gap < a.vdw_min_sep, zero + a.vdw_min_sep, gap);
    const V f = a.hamaker * p.r_eff / (6.0 * z * z);
    fo = select3(gap < a.vdw_cutoff, Vec3<V>{fo.x + f * n.x, fo.y + f * n.y, fo.z + f * n.z}, fo);
  }
  const V fnp = max0(c.fn);
  const auto ends = not_mask(touching) & p.open;
  // every lane's force as whole vectors (a lane the scalar code takes is not read from them)
  store_lanes(a.force.x, out, fo.x);
  store_lanes(a.force.y, out, fo.y);
  store_lanes(a.force.z, out, fo.z);
  store_lanes(a.tangential.x, out, to.x);
  store_lanes(a.tangential.y, out, to.y);
  store_lanes(a.tangential.z, out, to.z);
  // raise_friction_ratio's test in lanes, against the block's first ratio: the test can only
  // fail more as the ratio grows (ratio * mufn and the comparisons are monotone), so a block in
  // which no lane passes it leaves the ratio as the lane-by-lane calls would
  const V mufn = p.mu * c.fn, cap = ratio * mufn;
  const auto by_norm = c.ftn >= 0.0;
  const auto exceeds =
      (by_norm & (c.ftn > cap)) | (not_mask(by_norm) & sqrt_exceeds_lanes(c.ft2, cap));
  const bool may_raise = any(touching & (mufn > 0.0) & exceeds);
  for (int l = 0; l < kWidth<V>; ++l) {
    a.scalar[out + l] = ends[l] != 0;
    if (ends[l]) continue;  // its record closes: the scalar code's
    if (!touching[l]) continue;
    // contact_touch.hpp: the history (fresh at first touch), the record, the friction ratio
    const int k = ks[l];
    ContactHistory& h = a.history[k];
    if (!h.active) {
      h = ContactHistory{};
      h.active = 1;
      a.open[k] = 1;
      if (a.log) {
        a.log[k] = ContactLog{};
        a.log[k].t_start = a.t;
        a.log[k].vn_impact = -vn[l];
      }
    }
    h.t = Eigen::Vector3d(c.shear.x[l], c.shear.y[l], c.shear.z[l]);
    h.fn_prev = fnp[l];
    if (a.log) record_step(a.log[k], c.fn[l], alpha[l], a.t + a.dt, c.ftn[l], c.ft2[l]);
    if (may_raise) raise_friction_ratio(ratio, p.mu[l], c.fn[l], c.ftn[l], c.ft2[l]);
  }
}

}  // namespace

// Compiled for AVX2 and for the default x86-64, picked at load time (no -march flag).
__attribute__((target_clones("avx2", "default"))) int pair_contacts(const PairContacts& views,
                                                                    double& ratio) {
  const PairContacts a = views;  // a local copy: GCC keeps its pointers in registers
  double r = ratio;
  const int full = a.count - a.count % 4;
  for (int b = 0; b < full; b += 4) pair_block<V4>(a, a.pairs + b, b, r);
  ratio = r;
  return full;
}

}  // namespace maic::dem::detail
