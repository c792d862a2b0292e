// Kinetic theory of the host gas (engine/kinetic.hpp): Carnahan-Starling against the virial
// coefficients of hard spheres, the Enskog frequency against its dilute mean-free-path form,
// and the Maxwellian mean patch against a Monte Carlo sampling of colliding pairs.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "engine/kinetic.hpp"
#include "maic/contact/hertz_impact.hpp"

namespace maic::coating {
namespace {

TEST(Kinetic, CarnahanStarlingLimits) {
  EXPECT_DOUBLE_EQ(carnahan_starling_g0(0), 1.0);
  // Low-density expansion g0 = 1 + (5/2) nu + ... (second virial coefficient of hard spheres).
  const double nu = 1e-4;
  EXPECT_NEAR((carnahan_starling_g0(nu) - 1) / nu, 2.5, 1e-3);
  // Hand value at nu = 0.3: 0.85 / 0.343.
  EXPECT_NEAR(carnahan_starling_g0(0.3), 0.85 / 0.343, 1e-12);
  EXPECT_THROW(carnahan_starling_g0(0.7), std::domain_error);
}

TEST(Kinetic, EnskogDiluteLimitIsMeanSpeedOverMeanFreePath) {
  // Dilute gas: omega = n pi d^2 <g>, with <g> = sqrt(16 T / pi) the mean relative speed of a
  // Maxwellian gas (component variance T each, 2T for the relative velocity).
  const double n = 1e9, d = 200e-6, T = 1e-3;
  const double mean_relative_speed = std::sqrt(16 * T / M_PI);
  EXPECT_NEAR(enskog_collision_frequency(n, d, T, 1.0), n * M_PI * d * d * mean_relative_speed,
              1e-9 * enskog_collision_frequency(n, d, T, 1.0));
  // Slabs add up, each with n omega / 2 collisions per unit volume.
  const std::vector<Slab> slabs = {{1e-6, n, T, 0.0}, {2e-6, n, T, 0.0}};
  EXPECT_NEAR(host_host_collision_rate(slabs, d),
              3e-6 * n * enskog_collision_frequency(n, d, T, 1.0) / 2, 1e-9);
}

TEST(Kinetic, MaxwellianMeanPatchMatchesMonteCarloCollisions) {
  // Pairs of Maxwellian velocities (variance T per component), a uniformly random contact
  // direction, kept with probability proportional to the approach speed g.n (the collision
  // flux); the mean Hertz patch pi a_max^2 over those collisions.
  const double T = 2e-3, m = 5e-9, R = 5e-5, E = 2e9;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> gauss(0, std::sqrt(T));
  std::uniform_real_distribution<double> u(0, 1);
  double sum = 0;
  int kept = 0;
  const double g_cap = 12 * std::sqrt(T);  // rejection bound on g.n (beyond 6 sigma of 2T)
  while (kept < 200000) {
    double g[3], nhat[3];
    for (double& c : g) c = gauss(rng) - gauss(rng);
    const double z = 2 * u(rng) - 1, phi = 2 * M_PI * u(rng), s = std::sqrt(1 - z * z);
    nhat[0] = s * std::cos(phi);
    nhat[1] = s * std::sin(phi);
    nhat[2] = z;
    const double gn = g[0] * nhat[0] + g[1] * nhat[1] + g[2] * nhat[2];
    if (gn <= 0 || u(rng) * g_cap > gn) continue;
    const double a = contact::hertz_impact(gn, m, R, E).contact_radius;
    sum += M_PI * a * a;
    ++kept;
  }
  EXPECT_NEAR(sum / kept / maxwellian_mean_patch_area(T, m, R, E), 1.0, 0.01);
}

}  // namespace
}  // namespace maic::coating
