// Four particles in the lanes of a GCC vector (vector_size(32): one AVX register, or two SSE2
// ones in the default build), for particle_kernel.cpp: 3-vectors and quaternions of double or of
// V4, their element-wise operations, and their loads and stores from the structure-of-arrays
// views. Lane l holds particle i + l and goes through the operations of the scalar code, so every
// lane has the scalar result's bits (no FMA: none is asked for).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

#include "engine/particle_kernel.hpp"

// Every function here is inlined: no V4 crosses a call, so GCC's note that passing one by value
// depends on -mavx (-Wpsabi) does not apply.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

namespace maic::dem::detail {

typedef double V4 __attribute__((vector_size(32)));
using M4 = decltype(V4{} < V4{});  // lane masks: all bits set or clear

template <class T>
struct Vec3 {
  T x, y, z;
};
template <class T>
struct Quat {
  T x, y, z, w;  // Eigen's coefficient order
};

template <class T>
[[gnu::always_inline]] inline Vec3<T> operator+(const Vec3<T>& a, const Vec3<T>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T>
[[gnu::always_inline]] inline Vec3<T> operator-(const Vec3<T>& a, const Vec3<T>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class T, class S>
[[gnu::always_inline]] inline Vec3<T> operator*(const S& s, const Vec3<T>& a) {
  return {s * a.x, s * a.y, s * a.z};
}

[[gnu::always_inline]] inline double select(bool m, double a, double b) {
  return m ? a : b;
}
[[gnu::always_inline]] inline V4 select(M4 m, V4 a, V4 b) {
  return m ? a : b;
}
[[gnu::always_inline]] inline bool not_mask(bool m) {
  return !m;
}
[[gnu::always_inline]] inline M4 not_mask(M4 m) {
  return ~m;
}
[[gnu::always_inline]] inline bool any(bool m) {
  return m;
}
[[gnu::always_inline]] inline bool any(M4 m) {
  return ((m[0] | m[1]) | (m[2] | m[3])) != 0;
}
[[gnu::always_inline]] inline bool all(bool m) {
  return m;
}
[[gnu::always_inline]] inline bool all(M4 m) {
  return ((m[0] & m[1]) & (m[2] & m[3])) != 0;
}

// lane by lane square roots (IEEE: the scalar's bits; GCC makes one vector instruction of them)
[[gnu::always_inline]] inline V4 sqrtv(V4 a) {
  return V4{std::sqrt(a[0]), std::sqrt(a[1]), std::sqrt(a[2]), std::sqrt(a[3])};
}
// --- the contact laws' vector algebra in lanes (floor_kernel.cpp, pair_kernel.cpp) ---
template <class V>
[[gnu::always_inline]] inline V dot(const Vec3<V>& a, const Vec3<V>& b) {
  return (a.x * b.x + a.y * b.y) + a.z * b.z;  // Eigen's order for a Vector3d
}
template <class V>
[[gnu::always_inline]] inline Vec3<V> cross(const Vec3<V>& a, const Vec3<V>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};  // Eigen's
}
template <class V, class M>
[[gnu::always_inline]] inline Vec3<V> select3(M m, const Vec3<V>& a, const Vec3<V>& b) {
  return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}
// std::max(a, 0.0), which is (a < 0) ? 0 : a (std::max(0.0, a) differs for -0 and NaN)
template <class V>
[[gnu::always_inline]] inline V max0(V a) {
  return select(a < 0.0, V{} + 0.0, a);
}
// sqrt_exceeds(b, a) lane by lane (contact_base.hpp): the roots only when a lane may need one
template <class V>
[[gnu::always_inline]] inline auto sqrt_exceeds_lanes(V b, V a) {
  const auto may = b > a * a * (1.0 - 1e-15);
  if (!any(may)) return may;
  return may & (sqrtv(b) > a);
}

// --- one particle i, or four: i .. i + 3 ---
[[gnu::always_inline]] inline Vec3<double> load1(const Lanes3& p, int i) {
  return {p.x[i], p.y[i], p.z[i]};
}
[[gnu::always_inline]] inline void store1(const Lanes3& p, int i, const Vec3<double>& v) {
  p.x[i] = v.x;
  p.y[i] = v.y;
  p.z[i] = v.z;
}
[[gnu::always_inline]] inline Quat<double> load1(const LanesQuat& p, int i) {
  return {p.x[i], p.y[i], p.z[i], p.w[i]};
}
[[gnu::always_inline]] inline void store1(const LanesQuat& p, int i, const Quat<double>& v) {
  p.x[i] = v.x;
  p.y[i] = v.y;
  p.z[i] = v.z;
  p.w[i] = v.w;
}

[[gnu::always_inline]] inline V4 load4(const double* p, int i) {
  V4 v;
  std::memcpy(&v, p + i, sizeof v);
  return v;
}
[[gnu::always_inline]] inline void store4(double* p, int i, V4 v) {
  std::memcpy(p + i, &v, sizeof v);
}
// bytes p[i] .. p[i + 3]: as one word, and as lane masks (byte != 0)
[[gnu::always_inline]] inline std::uint32_t bytes4(const std::uint8_t* p, int i) {
  std::uint32_t w;
  std::memcpy(&w, p + i, sizeof w);
  return w;
}
[[gnu::always_inline]] inline M4 mask4(const std::uint8_t* p, int i) {
  return M4{-static_cast<long long>(p[i] != 0), -static_cast<long long>(p[i + 1] != 0),
            -static_cast<long long>(p[i + 2] != 0), -static_cast<long long>(p[i + 3] != 0)};
}
[[gnu::always_inline]] inline Vec3<V4> load4(const Lanes3& p, int i) {
  return {load4(p.x, i), load4(p.y, i), load4(p.z, i)};
}
[[gnu::always_inline]] inline void store4(const Lanes3& p, int i, const Vec3<V4>& v) {
  store4(p.x, i, v.x);
  store4(p.y, i, v.y);
  store4(p.z, i, v.z);
}
[[gnu::always_inline]] inline Quat<V4> load4(const LanesQuat& p, int i) {
  return {load4(p.x, i), load4(p.y, i), load4(p.z, i), load4(p.w, i)};
}
[[gnu::always_inline]] inline void store4(const LanesQuat& p, int i, const Quat<V4>& v) {
  store4(p.x, i, v.x);
  store4(p.y, i, v.y);
  store4(p.z, i, v.z);
  store4(p.w, i, v.w);
}

}  // namespace maic::dem::detail

#pragma GCC diagnostic pop
