// The cube root of Walton's friction law (thesis eq 4.6, gamma = 1/3), inline and without a
// library call (std::cbrt's call, with its own calls inside, was ~9 % of a late mixture step,
// with the hosts resting on the floor). Our own scheme, the same operations in the scalar form
// here and in the four lanes of floor_kernel.cpp (so the two paths give the same bits):
//   x = m 2^e with m in [1, 2) taken from the bits, e = 3q + r with r in {0, 1, 2};
//   z = m 2^r in [1, 8) (exact), and x^(1/3) = z^(1/3) 2^q;
//   y0 = (a + b m) 2^(r/3): a line through m^(1/3) at the two Chebyshev points of [1, 2]
//        (relative error below 0.9 %);
//   two Halley steps for y^3 = z, y <- y + y (z - y^3) / (2y^3 + z), whose error falls cubically
//        (9e-3 -> 5e-7 -> rounding; Halley's third-order method, e.g. J. F. Traub, Iterative
//        Methods for the Solution of Equations, 1964);
//   the result times 2^q (exact: a change of the exponent).
// Not correctly rounded: within 2 ulp of the exact root (tests/dem:
// DemKernels.CubeRootIsWithinTwoUlpOfTheRoot); its last bit differs from libm's cbrt for some x,
// which is why the mixture's state hashes changed with it (docs/performance.md).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

namespace maic::dem::detail {

inline constexpr double kCbrtLineA = 0.751890372990226;  // m^(1/3) ~ a + b m on [1, 2]
inline constexpr double kCbrtLineB = 0.2570717008630394;
inline constexpr double kCbrtOf2 = 1.2599210498948731648;  // 2^(1/3)
inline constexpr double kCbrtOf4 = 1.5874010519681994748;  // 2^(2/3)

// y <- y (y^3 + 2z) / (2 y^3 + z), written as y + y (z - y^3) / (2 y^3 + z): the small
// correction carries the rounding, so the last step's error stays near half an ulp; T is double
// or a vector of doubles.
template <class T>
[[gnu::always_inline]] inline T halley_cube_root_step(T y, T z) {
  const T y3 = y * y * y;
  return y + y * (z - y3) / (2.0 * y3 + z);
}

// x^(1/3) for every x: a normal, finite x > 0 as above, anything else (0, subnormal, negative,
// inf, NaN) by std::cbrt.
[[gnu::always_inline]] inline double cube_root(double x) {
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  const int biased = static_cast<int>(bits >> 52);  // the sign bit is 0 for x > 0
  if (biased == 0 || biased >= 0x7ff) return std::cbrt(x);
  // e = biased - 1023 = 3q + r: with s = e + 1026 = biased + 3 > 0, q = s / 3 - 342, r = s % 3
  const int s = biased + 3;
  const int q = s / 3 - 342, r = s % 3;
  const std::uint64_t mbits = (bits & 0x000fffffffffffffULL) | (std::uint64_t{1023} << 52);
  double m;
  std::memcpy(&m, &mbits, sizeof m);
  const double z = m * (r == 0 ? 1.0 : r == 1 ? 2.0 : 4.0);
  double y = (kCbrtLineA + kCbrtLineB * m) * (r == 0 ? 1.0 : r == 1 ? kCbrtOf2 : kCbrtOf4);
  y = halley_cube_root_step(y, z);
  y = halley_cube_root_step(y, z);
  // 2^q: q is in [-340, 341] and y in [1, 2), so the scale and the product are normal and exact
  const std::uint64_t sbits = static_cast<std::uint64_t>(1023 + q) << 52;
  double scale;
  std::memcpy(&scale, &sbits, sizeof scale);
  return y * scale;
}

}  // namespace maic::dem::detail
