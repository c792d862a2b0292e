// Alonso's coating quality (engine/alonso.hpp) and the transfer probability
// (engine/transfer.hpp) on the thesis's numbers (sec. 4.4.2, ERRATA M25, M26, I38, I39).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "engine/alonso.hpp"
#include "engine/transfer.hpp"

namespace maic::coating {
namespace {

TEST(Alonso, SitesOfTheThesis) {
  // Host D = 200 um, guest d = 200 nm: N_hex = 3,634,858, N_rnd = 2,044,607 (lambda = 4/3),
  // N = their mean = 2,839,733.
  const double hex = sites_hexagonal(200e-6, 200e-9);
  const double rnd = sites_random(hex, 4.0 / 3.0);
  EXPECT_NEAR(hex, 3634858, 1);
  EXPECT_NEAR(rnd, 2044607, 1);
  EXPECT_NEAR((hex + rnd) / 2, 2839733, 1);
  // The geometric meaning: sphere area pi (D + d)^2 over the hexagonal cell (sqrt 3 / 2) d^2.
  EXPECT_NEAR(hex, M_PI * std::pow(200.2e-6, 2) / (std::sqrt(3.0) / 2 * std::pow(200e-9, 2)),
              1e-6 * hex);
}

TEST(Alonso, QualityAtTheThesisCollisionRate) {
  // ERRATA I39: 968 host-host collisions in 0.1 s among 1000 hosts is 19.36 /s per host;
  // with P_t = 0.5 and N = 2,839,733, Q = 1.2 % after 30 min.
  const double gamma = per_host_collision_rate(968, 1000, 0.1);
  EXPECT_NEAR(gamma, 19.36, 1e-12);
  const double Q = alonso_quality(0.5, gamma, 1800, 2839733);
  EXPECT_NEAR(Q, 1 - std::exp(-2 * 0.5 * 19.36 * 1800 / 2839733.0), 1e-15);
  EXPECT_NEAR(Q, 0.0122, 0.0001);
}

TEST(Alonso, QualityObeysTheSiteBalance) {
  // dQ/dt = (2 P_t gamma / N)(1 - Q), checked by central differences; Q monotone in t and P_t,
  // Q(0) = 0, Q -> 1.
  const double P = 0.3, g = 20, N = 1e4;
  double prev = 0;
  for (double t = 250; t < 5e3; t += 250) {
    const double Q = alonso_quality(P, g, t, N);
    EXPECT_GT(Q, prev);
    prev = Q;
    const double h = 1e-2;
    const double dQ = (alonso_quality(P, g, t + h, N) - alonso_quality(P, g, t - h, N)) / (2 * h);
    EXPECT_NEAR(dQ, 2 * P * g / N * (1 - Q), 1e-6 * 2 * P * g / N);
  }
  EXPECT_EQ(alonso_quality(P, g, 0, N), 0.0);
  EXPECT_NEAR(alonso_quality(P, g, 1e7, N), 1.0, 1e-12);
  double prevP = -1;
  for (double p = 0; p <= 1.0; p += 0.1) {
    const double Q = alonso_quality(p, g, 100, N);
    EXPECT_GT(Q, prevP);
    prevP = Q;
  }
}

TEST(Alonso, BadInput) {
  EXPECT_THROW(sites_random(1e6, 1.0), std::invalid_argument);           // lambda must exceed 1
  EXPECT_THROW(sites_random(1e6, 1.34), std::invalid_argument);          // and be at most 4/3
  EXPECT_THROW(sites_hexagonal(100e-9, 200e-6), std::invalid_argument);  // guest > host
  EXPECT_THROW(per_host_collision_rate(10, 1000, 0), std::invalid_argument);
  EXPECT_THROW(alonso_quality(1.5, 1, 1, 1), std::invalid_argument);
}

TEST(Transfer, BondedAndNotFasterThanTheCriticalVelocity) {
  const std::vector<std::int64_t> bonded = {1, 1, 0, 1, 0, 1};
  const std::vector<double> v = {0.1, 2.0, 0.1, 0.5, 3.0, 1.0};
  const Transfer t = transfer_probability(bonded, v, {1.0});
  EXPECT_EQ(t.collisions, 6u);
  EXPECT_EQ(t.bonded, 4u);
  EXPECT_DOUBLE_EQ(t.too_fast, 1.0);     // 2.0 m/s
  EXPECT_DOUBLE_EQ(t.transferred, 3.0);  // 0.1, 0.5 and 1.0 (at v_crit: not faster)
  EXPECT_DOUBLE_EQ(t.probability, 0.5);
  // No sticking criterion: the bonded fraction.
  EXPECT_DOUBLE_EQ(transfer_probability(bonded, v, {}).probability, 4.0 / 6.0);
  EXPECT_THROW(transfer_probability({}, {}, {1.0}), std::domain_error);
}

TEST(Transfer, SeveralGeometriesGiveAStickingFraction) {
  // v_crit of four sampled geometries: 0.2, 0.4, 0.8, 1.6 m/s. An impact at 0.5 m/s sticks in
  // two of them, at 0.1 m/s in all, at 2 m/s in none.
  const Transfer t = transfer_probability({1, 1, 1}, {0.5, 0.1, 2.0}, {0.8, 0.2, 1.6, 0.4});
  EXPECT_DOUBLE_EQ(t.transferred, 0.5 + 1.0 + 0.0);
  EXPECT_DOUBLE_EQ(t.too_fast, 1.5);
  EXPECT_DOUBLE_EQ(t.probability, 0.5);
}

}  // namespace
}  // namespace maic::coating
