// The vectorised particle loop and wall test of particle_kernel.hpp: one template for a particle
// (double lanes: the ends of a range) and for four (V4 lanes, particle_lanes.hpp), so that both
// do the same operations.
#include "engine/particle_kernel.hpp"

#include <algorithm>
#include <cstring>

#include "engine/particle_lanes.hpp"

// V4 values cross only inlined calls here (see particle_lanes.hpp)
#pragma GCC diagnostic ignored "-Wpsabi"

namespace maic::dem::detail {

namespace {

// The step of one particle (T = double, Mask = bool) or of four (T = V4, Mask = M4), the same
// operations on every lane.
template <class T, class Mask>
struct Particle {
  Vec3<T> pair_force, pair_tangential, position, velocity, omega, position_at_build;
  Quat<T> orientation;
  T mass, radius, inv_mass, inv_inertia;
  Mask walled;  // the torque is complete (the wall torques are in)
};

template <class T, class Mask>
struct Stepped {
  Vec3<T> force, torque, position, velocity, omega;
  Quat<T> orientation;
  Mask nonfinite, moved, large_rotation;
};

// q <- exp(dt w / 2) q by the two Taylor tiers of System's rotate (system_integration.cpp: sin
// and cos of the half angle h = |w| dt / 2 in h^2, to h^4 below h^2 = 1e-6, to h^8 below
// kRotationSeriesLimit, then one Newton step for 1/|q|). `large` where the angle needs libm; q is
// untouched there and for w = 0.
template <class T, class Mask>
[[gnu::always_inline]] inline Quat<T> rotate_series(const Quat<T>& q, const Vec3<T>& w, double dt,
                                                    Mask& large) {
  const T wn2 = (w.x * w.x + w.y * w.y) + w.z * w.z;
  const T h2 = 0.25 * dt * dt * wn2;
  constexpr double s3 = -1.0 / 6.0, s5 = 1.0 / 120.0, s7 = -1.0 / 5040.0, s9 = 1.0 / 362880.0;
  constexpr double c2 = -0.5, c4 = 1.0 / 24.0, c6 = -1.0 / 720.0, c8 = 1.0 / 40320.0;
  // the short tier, and where a lane needs it the long one, then a select (exact)
  const double hdt = 0.5 * dt;
  T s_over_w = hdt * (1.0 + h2 * (s3 + h2 * s5));
  T c = 1.0 + h2 * (c2 + h2 * c4);
  const Mask lo = h2 < 1e-6;
  if (!all(lo)) {  // rare: |w| > 4e-3 / dt (4000 rad/s at dt = 0.5 us)
    const T s_hi = hdt * (1.0 + h2 * (s3 + h2 * (s5 + h2 * (s7 + h2 * s9))));
    const T c_hi = 1.0 + h2 * (c2 + h2 * (c4 + h2 * (c6 + h2 * c8)));
    s_over_w = select(lo, s_over_w, s_hi);
    c = select(lo, c, c_hi);
  }
  const T x = w.x * s_over_w, y = w.y * s_over_w, z = w.z * s_over_w;
  // (c, x, y, z) * q in the operation order of Eigen's SSE2 quat_product (Geometry_SIMD.h)
  const T px = (c * q.x + y * q.z) - (z * q.y - x * q.w);
  const T py = (c * q.y + y * q.w) + (z * q.x - x * q.z);
  const T pz = (c * q.z - y * q.x) + (z * q.w + x * q.y);
  const T pw = (c * q.w - y * q.y) - (z * q.z + x * q.x);
  const T f = 0.5 * (3.0 - ((px * px + pz * pz) + (py * py + pw * pw)));
  const Mask spin = wn2 > 0.0;
  const Mask turn = spin & (h2 < kRotationSeriesLimit);
  large = spin & not_mask(h2 < kRotationSeriesLimit);
  return {select(turn, px * f, q.x), select(turn, py * f, q.y), select(turn, pz * f, q.z),
          select(turn, pw * f, q.w)};
}

// finish_particle and drift of system_integration.cpp for a plain particle, operation by
// operation (Eigen's v + s * F is v + (s * F) per component).
template <bool Rotate, class T, class Mask>
[[gnu::always_inline]] inline Stepped<T, Mask> step(const Particle<T, Mask>& p,
                                                    const PlainParticles& a) {
  Stepped<T, Mask> s;
  s.force = {p.pair_force.x + p.mass * a.gx, p.pair_force.y + p.mass * a.gy,
             p.pair_force.z + p.mass * a.gz};
  const Vec3<T>& t = p.pair_tangential;
  s.torque = {select(p.walled, t.x, p.radius * t.x), select(p.walled, t.y, p.radius * t.y),
              select(p.walled, t.z, p.radius * t.z)};
  const T hm = a.half_dt * p.inv_mass, hj = a.half_dt * p.inv_inertia;
  // second half kick of this step and the finiteness check (nonfinite: 0 * (the sum of
  // x + v + w) is NaN for any non-finite component)
  const Vec3<T> v1 = p.velocity + hm * s.force, w1 = p.omega + hj * s.torque;
  const Vec3<T> sum = (p.position + v1) + w1;
  const T z = 0.0 * ((sum.x + sum.y) + sum.z);
  s.nonfinite = z != z;
  // first half kick and drift of the next step
  s.velocity = v1 + hm * s.force;
  s.omega = w1 + hj * s.torque;
  s.position = p.position + a.dt * s.velocity;
  if constexpr (Rotate)
    s.orientation = rotate_series(p.orientation, s.omega, a.dt, s.large_rotation);
  else
    s.large_rotation = Mask{};
  const Vec3<T> d = s.position - p.position_at_build;
  s.moved = (d.x * d.x + d.y * d.y) + d.z * d.z > a.rebuild_distance2;
  return s;
}

// One particle, scalar: the ends of a range that are not a whole block of four.
template <bool Rotate>
void step_one(const PlainParticles& a, int i, PlainResult& r) {
  Particle<double, bool> p{};  // untouched: zero sums
  if (a.touched[i]) {
    p.pair_force = load1(a.pair_force, i);
    p.pair_tangential = load1(a.pair_tangential, i);
  }
  p.position = load1(a.position, i);
  p.velocity = load1(a.velocity, i);
  p.omega = load1(a.omega, i);
  p.position_at_build = load1(a.position_at_build, i);
  if constexpr (Rotate) p.orientation = load1(a.orientation, i);
  p.mass = a.mass[i];
  p.radius = a.radius[i];
  p.inv_mass = a.inv_mass[i];
  p.inv_inertia = a.inv_inertia[i];
  p.walled = a.walled[i] != 0;
  const Stepped<double, bool> s = step<Rotate>(p, a);
  if (a.store_forces) {
    store1(a.force, i, s.force);
    store1(a.torque, i, s.torque);
  }
  store1(a.position, i, s.position);
  store1(a.velocity, i, s.velocity);
  store1(a.omega, i, s.omega);
  if constexpr (Rotate) store1(a.orientation, i, s.orientation);
  if (s.nonfinite) r.first_nonfinite = std::min(r.first_nonfinite, i);
  r.moved |= s.moved;
  r.large_rotation |= s.large_rotation;
}

// Particles i .. i + 3.
template <bool Rotate>
[[gnu::always_inline]] inline void step_four(const PlainParticles& a, int i, PlainResult& r) {
  Particle<V4, M4> p{};  // untouched lanes: zero sums
  if (bytes4(a.touched, i) != 0) {
    const M4 on = mask4(a.touched, i);
    const Vec3<V4> f = load4(a.pair_force, i), t = load4(a.pair_tangential, i);
    const V4 zero{};
    p.pair_force = {select(on, f.x, zero), select(on, f.y, zero), select(on, f.z, zero)};
    p.pair_tangential = {select(on, t.x, zero), select(on, t.y, zero), select(on, t.z, zero)};
  }
  p.position = load4(a.position, i);
  p.velocity = load4(a.velocity, i);
  p.omega = load4(a.omega, i);
  p.position_at_build = load4(a.position_at_build, i);
  if constexpr (Rotate) p.orientation = load4(a.orientation, i);
  p.mass = load4(a.mass, i);
  p.radius = load4(a.radius, i);
  p.inv_mass = load4(a.inv_mass, i);
  p.inv_inertia = load4(a.inv_inertia, i);
  p.walled = mask4(a.walled, i);
  const Stepped<V4, M4> s = step<Rotate>(p, a);
  if (a.store_forces) {
    store4(a.force, i, s.force);
    store4(a.torque, i, s.torque);
  }
  store4(a.position, i, s.position);
  store4(a.velocity, i, s.velocity);
  store4(a.omega, i, s.omega);
  if constexpr (Rotate) store4(a.orientation, i, s.orientation);
  if (any(s.nonfinite))
    for (int l = 0; l < 4; ++l)
      if (s.nonfinite[l]) r.first_nonfinite = std::min(r.first_nonfinite, i + l);
  r.moved |= any(s.moved);
  r.large_rotation |= any(s.large_rotation);
}

template <bool Rotate>
[[gnu::always_inline]] inline PlainResult plain_range(const PlainParticles& a, int begin, int end) {
  PlainResult r{end, false, false};
  int i = begin;
  for (; i + 4 <= end; i += 4) step_four<Rotate>(a, i, r);
  for (; i < end; ++i) step_one<Rotate>(a, i, r);
  return r;
}

template <class T, class Mask>
[[gnu::always_inline]] inline Mask within_reach(const WallReach& w, T x, T y, T z, T r) {
  const T reach = r + w.extra;
  return (((x - w.lo[0] < reach) | (y - w.lo[1] < reach)) | (z - w.lo[2] < reach)) |
         (((w.hi[0] - x < reach) | (w.hi[1] - y < reach)) | (w.hi[2] - z < reach));
}

}  // namespace

__attribute__((target_clones("avx2", "default"))) int near_walls(const WallReach& reach, int begin,
                                                                 int end, std::uint8_t* near,
                                                                 int* list) {
  const WallReach w = reach;  // a local copy (the byte stores may alias the caller's)
  int n = 0, i = begin;
  for (; i + 4 <= end; i += 4) {
    const M4 m = mask4(w.active_mask, i) | within_reach<V4, M4>(w, load4(w.x, i), load4(w.y, i),
                                                                load4(w.z, i), load4(w.radius, i));
    for (int l = 0; l < 4; ++l) near[i + l] = m[l] != 0;
    if (any(m))
      for (int l = 0; l < 4; ++l)
        if (m[l]) list[n++] = i + l;
  }
  for (; i < end; ++i) {
    const bool m = (w.active_mask[i] != 0) |
                   within_reach<double, bool>(w, w.x[i], w.y[i], w.z[i], w.radius[i]);
    near[i] = m;
    if (m) list[n++] = i;
  }
  return n;
}

// Compiled for AVX2 and for the default x86-64, picked at load time (no -march flag): a block
// of four particles in one 256-bit register per quantity, or in two 128-bit ones.
__attribute__((target_clones("avx2", "default"))) PlainResult plain_particles(
    const PlainParticles& views, int begin, int end) {
  const PlainParticles a = views;  // a local copy: GCC keeps its pointers in registers
  return a.rotate ? plain_range<true>(a, begin, end) : plain_range<false>(a, begin, end);
}

}  // namespace maic::dem::detail
