// The floor contacts of floor_kernel.hpp, four per block in V4 lanes (particle_lanes.hpp). Every
// line is an operation of the scalar path (system_walls.hpp, contact_touch.hpp, contact.hpp,
// contact_walton_friction.hpp) with the floor's normal n = (0, 0, -1) as lane constants, so that
// products with its zeros keep their signs as there.

// V4 values cross only inlined calls here (see particle_lanes.hpp), the headers' too
#pragma GCC diagnostic ignored "-Wpsabi"

#include "engine/floor_kernel.hpp"

#include <cmath>
#include <cstring>

#include "engine/contact_touch.hpp"
#include "engine/cube_root.hpp"
#include "engine/particle_lanes.hpp"

namespace maic::dem::detail {

namespace {

constexpr int kFloor = 4;  // wall z- (system_walls.hpp's numbering)

// detail::power(x, 1/3) (contact_walton_friction.hpp) for x = clamp(...) in [0, 1] or NaN: the
// ends by selects, x in [2^-128, 1) by cube_root's operations in lanes, anything else (tiny,
// subnormal, NaN) by the scalar function; only the lanes in `need` count. There the biased
// exponent is in [895, 1022], so with d = 1022 - biased in [0, 127], e = biased - 1023 = -1 - d
// = 3q + r gives q = -((d + 3) / 3) and r = e - 3q, and n / 3 = (683 n) >> 11 for n < 140
// (exact: checked for every such n), so q and r come from integer lanes, as cube_root's s / 3
// and s % 3 do.
[[gnu::always_inline]] inline V4 cube_root_power(V4 x, M4 need) {
  using I4 = M4;  // four 64-bit integers
  const I4 bits = reinterpret_cast<I4>(x);
  const I4 biased = bits >> 52;
  const I4 fast = (biased >= 895) & (biased <= 1022);
  const I4 d = 1022 - biased;
  const I4 q = -(((d + 3) * 683) >> 11);
  const I4 r = (-1 - d) - 3 * q;
  const V4 m = reinterpret_cast<V4>((bits & 0x000fffffffffffffL) | (1023L << 52));
  const V4 zero = V4{} + 0.0;
  const V4 z = m * select(r == 0, zero + 1.0, select(r == 1, zero + 2.0, zero + 4.0));
  V4 y = (kCbrtLineA + kCbrtLineB * m) *
         select(r == 0, zero + 1.0, select(r == 1, zero + kCbrtOf2, zero + kCbrtOf4));
  y = halley_cube_root_step(y, z);
  y = halley_cube_root_step(y, z);
  const V4 scale = reinterpret_cast<V4>((1023 + q) << 52);
  V4 res = y * scale;
  res = select(x == 0.0, zero, select(x == 1.0, zero + 1.0, res));
  const M4 odd = need & ~fast & (x != 0.0) & (x != 1.0);
  if (any(odd))
    for (int l = 0; l < 4; ++l)
      if (odd[l]) res[l] = power(x[l], 1.0 / 3.0);
  return res;
}

// Block of entries e[0..3] (inlined into both clones of floor_contacts).
[[gnu::always_inline]] inline void floor_block(const FloorContacts& a, const FloorEntry* e,
                                               double& ratio) {
  V4 R, alpha, k1, k2, unload, k0, mu, friction;
  Vec3<V4> v, w, f0, s0, tt;
  V4 amax, fn_prev, tstar, dir;
  for (int l = 0; l < 4; ++l) {
    const int i = e[l].i;
    const PairCoeffs& c = *e[l].coeffs;
    R[l] = a.radius[i];
    alpha[l] = e[l].alpha;
    k1[l] = c.k1;
    k2[l] = c.k2;
    unload[l] = c.unload;
    k0[l] = c.k0;
    mu[l] = c.friction;  // PairMix's mu: the law's cap and the ratio's denominator alike
    v.x[l] = a.velocity.x[i];
    v.y[l] = a.velocity.y[i];
    v.z[l] = a.velocity.z[i];
    w.x[l] = a.omega.x[i];
    w.y[l] = a.omega.y[i];
    w.z[l] = a.omega.z[i];
    const bool on = a.touched[i] != 0;  // PairSums::force_sum, tangential_sum
    f0.x[l] = on ? a.pair_force.x[i] : 0.0;
    f0.y[l] = on ? a.pair_force.y[i] : 0.0;
    f0.z[l] = on ? a.pair_force.z[i] : 0.0;
    s0.x[l] = on ? a.pair_tangential.x[i] : 0.0;
    s0.y[l] = on ? a.pair_tangential.y[i] : 0.0;
    s0.z[l] = on ? a.pair_tangential.z[i] : 0.0;
    const ContactHistory& h = a.history[6 * static_cast<std::size_t>(i) + kFloor];
    tt.x[l] = h.t.x();
    tt.y[l] = h.t.y();
    tt.z[l] = h.t.z();
    amax[l] = h.alpha_max;
    fn_prev[l] = h.fn_prev;
    tstar[l] = h.tstar;
    dir[l] = h.dir;
  }
  friction = mu;
  const V4 zero = V4{} + 0.0;
  const Vec3<V4> n{zero, zero, zero - 1.0};  // the floor's normal, towards the wall

  // system_walls.hpp: vc = -(v + R w x n) (wall at rest); contact.hpp: vn, vt
  const Vec3<V4> wxn = cross(w, n);
  const Vec3<V4> vc{-(v.x + R * wxn.x), -(v.y + R * wxn.y), -(v.z + R * wxn.z)};
  const V4 vn = dot(vc, n);
  const Vec3<V4> vt{vc.x - vn * n.x, vc.y - vn * n.y, vc.z - vn * n.z};

  // Walton–Braun normal force (thesis eq 4.5): loading, or the unloading line
  const M4 loading = alpha >= amax;
  const V4 alpha0 = amax * unload;
  const V4 unloaded = k2 * (alpha - alpha0);
  const V4 fn = select(loading, k1 * alpha, select(0.0 < unloaded, unloaded, zero));
  amax = select(loading, alpha, amax);

  // Walton's friction (thesis eqs 4.6–4.15; contact_walton_friction.hpp step by step)
  const Vec3<V4> ds{vt.x * a.dt, vt.y * a.dt, vt.z * a.dt};
  const V4 tmag = sqrtv(dot(tt, tt));
  const V4 nt = dot(n, tt);
  const Vec3<V4> tv{tt.x - n.x * nt, tt.y - n.y * nt, tt.z - n.z * nt};  // eq 7
  M4 flat = nt == 0.0;
  const V4 pn = all(flat) ? tmag : select(flat, tmag, sqrtv(dot(tv, tv)));
  const M4 have = (pn > 0.0) & (tmag > 0.0);
  Vec3<V4> that{zero, zero, zero};
  if (any(have)) that = {tv.x / pn, tv.y / pn, tv.z / pn};
  if (!all(have)) {  // no friction yet: the direction of the displacement
    const V4 dsn = sqrtv(dot(ds, ds));
    const M4 some = dsn > 0.0;
    const Vec3<V4> dhat =
        select3(some, Vec3<V4>{ds.x / dsn, ds.y / dsn, ds.z / dsn}, Vec3<V4>{zero, zero, zero});
    that = select3(have, that, dhat);
  }
  V4 tcur = select(have, tmag, zero);
  const V4 fnp = max0(fn);
  const V4 limit = mu * fnp;
  tstar = select(fn_prev > 0.0, tstar * (fnp / fn_prev), tstar);                           // eq 11
  const V4 dpar = dot(ds, that);                                                           // eq 9
  const Vec3<V4> dperp{ds.x - dpar * that.x, ds.y - dpar * that.y, ds.z - dpar * that.z};  // eq 10
  const V4 newdir = select(dpar > 0.0, zero + 1.0, zero - 1.0);
  const M4 turn = (dpar != 0.0) & (newdir != dir);  // turning point
  tstar = select(turn, tcur, tstar);
  dir = select(turn, newdir, dir);
  const M4 up = dir > 0.0;  // eq 6
  const V4 den = select(up, limit - tstar, limit + tstar);
  const V4 q = select(up, tcur - tstar, tstar - tcur) / den;  // one division for both branches
  const V4 b = 1.0 - q;  // std::clamp(b, 0, 1): (b < 0) ? 0 : (1 < b) ? 1 : b
  const V4 x = select(b < 0.0, zero, select(1.0 < b, zero + 1.0, b));
  const M4 stiff = den > 0.0;
  const V4 kt = select(stiff, k0 * cube_root_power(x, stiff), zero);
  V4 tpar = tcur + kt * dpar;                  // eq 12
  const M4 rev = (dpar < 0.0) & (tpar < 0.0);  // eq 13: reversal
  that = select3(rev, Vec3<V4>{-that.x, -that.y, -that.z}, that);
  tpar = select(rev, -tpar, tpar);
  tstar = select(rev, -tstar, tstar);
  dir = select(rev, zero + 1.0, dir);
  Vec3<V4> tn{tpar * that.x + k0 * dperp.x, tpar * that.y + k0 * dperp.y,
              tpar * that.z + k0 * dperp.z};  // eqs 14, 15
  V4 ft2 = dot(tn, tn);
  const M4 cap = sqrt_exceeds_lanes(ft2, limit);
  if (any(cap)) {  // back to the cap |T'| = mu F_N
    const V4 tnn = sqrtv(ft2);
    const V4 s = select(tnn > 0.0, limit / tnn, zero);
    tn = select3(cap, Vec3<V4>{tn.x * s, tn.y * s, tn.z * s}, tn);
    ft2 = select(cap, dot(tn, tn), ft2);
  }

  // contact.hpp: the total force on the particle; system_walls.hpp: its sums
  const V4 mfn = -fn;
  const Vec3<V4> force{mfn * n.x + tn.x, mfn * n.y + tn.y, mfn * n.z + tn.z};
  const Vec3<V4> f = f0 + force;
  const Vec3<V4> nxt = cross(n, tn);
  const Vec3<V4> torque{R * s0.x + R * nxt.x, R * s0.y + R * nxt.y, R * s0.z + R * nxt.z};

  // contact_touch.hpp: the record's maxima, the largest friction ratio
  for (int l = 0; l < 4; ++l) {
    const int i = e[l].i;
    const std::size_t slot = 6 * static_cast<std::size_t>(i) + kFloor;
    ContactHistory& h = a.history[slot];
    h.t = Eigen::Vector3d(tn.x[l], tn.y[l], tn.z[l]);
    h.alpha_max = amax[l];
    h.fn_prev = fnp[l];
    h.tstar = tstar[l];
    h.dir = dir[l] > 0.0 ? 1 : -1;
    // (the law computed no root: ftn = -1, as its ContactResult's)
    if (a.log) record_step(a.log[slot], fn[l], alpha[l], a.t_force_end, -1.0, ft2[l]);
    raise_friction_ratio(ratio, friction[l], fn[l], -1.0, ft2[l]);
    a.pair_force.x[i] = f.x[l];
    a.pair_force.y[i] = f.y[l];
    a.pair_force.z[i] = f.z[l];
    a.pair_tangential.x[i] = torque.x[l];
    a.pair_tangential.y[i] = torque.y[l];
    a.pair_tangential.z[i] = torque.z[l];
    a.touched[i] = 1;
  }
}

}  // namespace

// Compiled for AVX2 and for the default x86-64, picked at load time (no -march flag).
__attribute__((target_clones("avx2", "default"))) int floor_contacts(const FloorContacts& views,
                                                                     double& ratio) {
  const FloorContacts a = views;  // a local copy: GCC keeps its pointers in registers
  double r = ratio;
  const int full = a.count - a.count % 4;
  for (int k = 0; k < full; k += 4) {
    for (int p = k + 8; p < k + 12 && p < a.count; ++p) {  // two blocks ahead: scattered slots
      const std::size_t slot = 6 * static_cast<std::size_t>(a.entries[p].i) + kFloor;
      __builtin_prefetch(&a.history[slot]);
      if (a.log) __builtin_prefetch(&a.log[slot]);
    }
    floor_block(a, a.entries + k, r);
  }
  ratio = r;
  return full;
}

}  // namespace maic::dem::detail
