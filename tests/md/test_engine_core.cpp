// MD engine core: forces, neighbour lists, integrator, determinism. Expected values are
// independent: finite differences of the energy, an O(N^2) double loop written here, the
// conservation laws of Newtonian mechanics.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "engine/builder.hpp"
#include "engine/core.hpp"
#include "engine/relax.hpp"
#include "lj_reference.hpp"

namespace maic::md {
namespace {

MDParams params(int threads) {
  MDParams p;
  p.threads = threads;
  return p;
}

TEST(EngineCore, ForcesAreMinusFiniteDifferenceGradient) {
  auto pos = random_config(40, 4.5, 0.95, 7);
  Simulation sim(pos, {}, params(1));
  const auto f = sim.forces();
  const double h = 1e-5;
  double worst = 0.0;
  for (std::size_t k = 0; k < pos.size(); ++k) {
    auto p = pos;
    p[k] += h;
    Simulation sp(p, {}, params(1));
    p[k] -= 2 * h;
    Simulation sm(p, {}, params(1));
    const double fd = -(sp.potential_energy() - sm.potential_energy()) / (2 * h);
    worst = std::max(worst, std::abs(fd - f[k]) / std::max(1.0, std::abs(f[k])));
  }
  EXPECT_LT(worst, 1e-6);
}

TEST(EngineCore, CrossInteractionScalesOnlyPairsAcrossTheSplit) {
  // Brute force written here: pairs (i < split <= j) with epsilon_12 phi, the others with phi.
  const int n = 120, split = 50;
  const double e12 = 0.3, rc = 2.5;
  const std::vector<double> p = random_config(n, 6.0, 0.9, 7);
  const double ec = 4.0 * (std::pow(rc, -12) - std::pow(rc, -6));
  double e = 0.0;
  std::vector<double> f(p.size(), 0.0);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      double d[3];
      for (int k = 0; k < 3; ++k) d[k] = p[3 * i + k] - p[3 * j + k];
      const double r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      if (r >= rc) continue;
      const double s = (i < split) != (j < split) ? e12 : 1.0;
      e += s * (4.0 * (std::pow(r, -12) - std::pow(r, -6)) - ec);
      const double fr = s * (48.0 * std::pow(r, -13) - 24.0 * std::pow(r, -7)) / r;
      for (int k = 0; k < 3; ++k) f[3 * i + k] += fr * d[k], f[3 * j + k] -= fr * d[k];
    }
  for (int threads : {1, 3}) {
    MDParams mp = params(threads);
    mp.split = split;
    mp.epsilon_12 = e12;
    Simulation sim(p, {}, mp);
    EXPECT_NEAR(sim.potential_energy(), e, 1e-10 * std::abs(e));
    for (std::size_t k = 0; k < p.size(); ++k) EXPECT_NEAR(sim.forces()[k], f[k], 1e-9);
  }
  // epsilon_12 = 1 with a split is the plain run, bit for bit
  MDParams plain = params(1), one = params(1);
  one.split = split;
  Simulation a(p, {}, plain), b(p, {}, one);
  a.run(50);
  b.run(50);
  EXPECT_EQ(a.positions(), b.positions());
  MDParams bad = params(1);
  bad.epsilon_12 = -0.1;
  EXPECT_THROW(Simulation(p, {}, bad), std::invalid_argument);
}

TEST(EngineCore, CellVerletListMatchesBruteForceOpenAndPeriodic) {
  for (int threads : {1, 2}) {
    // Open: a spread-out cloud including far-away "evaporated" atoms.
    auto pos = random_config(400, 9.0, 0.9, 11);
    pos.insert(pos.end(), {500.0, -300.0, 2.0, 501.0, -300.0, 2.0, -1e4, 3.0, 4.0});
    Simulation open(pos, {}, params(threads));
    const auto b = brute_force(pos, 2.5, 0.0);
    EXPECT_NEAR(open.potential_energy(), b.e, 1e-10 * std::abs(b.e));
    for (std::size_t k = 0; k < pos.size(); ++k)
      EXPECT_NEAR(open.forces()[k], b.f[k], 1e-9 * (1.0 + std::abs(b.f[k])));
    // Periodic cube.
    const double L = 9.0;
    auto pp = random_config(300, L, 0.9, 13, true);
    MDParams mp = params(threads);
    mp.box = {true, L};
    Simulation per(pp, {}, mp);
    const auto bp = brute_force(pp, 2.5, L);
    EXPECT_NEAR(per.potential_energy(), bp.e, 1e-10 * std::abs(bp.e));
    for (std::size_t k = 0; k < pp.size(); ++k)
      EXPECT_NEAR(per.forces()[k], bp.f[k], 1e-9 * (1.0 + std::abs(bp.f[k])));
  }
}

TEST(EngineCore, DilutePeriodicBoxUsesHashedBinsAndMatchesBruteForce) {
  // A dilute periodic gas (many more bins than atoms) takes the hashed-bin path with periodic
  // images instead of the dense bin grid.
  const double L = 40.0;
  auto pp = random_config(250, L, 0.9, 29, true);
  // a 3x3x3 grid (spacing 1.1 sigma) around the corner of the box: pairs across all faces
  for (int a = 0; a < 27; ++a) {
    const int g[3] = {a % 3 - 1, (a / 3) % 3 - 1, a / 9 - 1};
    for (int d = 0; d < 3; ++d) pp[3 * a + d] = std::fmod(1.1 * g[d] + L, L);
  }
  for (int threads : {1, 2}) {
    MDParams mp = params(threads);
    mp.box = {true, L};
    Simulation per(pp, {}, mp);
    const auto bp = brute_force(pp, 2.5, L);
    ASSERT_LT(bp.e, -10.0);  // the corner grid interacts
    EXPECT_NEAR(per.potential_energy(), bp.e, 1e-10 * std::abs(bp.e));
    for (std::size_t k = 0; k < pp.size(); ++k)
      EXPECT_NEAR(per.forces()[k], bp.f[k], 1e-9 * (1.0 + std::abs(bp.f[k])));
  }
}

TEST(EngineCore, EnergyMomentumAndAngularMomentumConservedNve) {
  // Equilibrated ~300-atom cluster (FIRE + KE 0.0125 eps/molecule rescaling), then 10^4 NVE
  // steps at dt = 0.005 tau.
  const LJ lj(2.5, true);
  const auto shape = build_fcc_sphere(312, fcc_equilibrium_lattice_constant(lj));
  EquilibrationParams eq;
  eq.rescale_steps = 1000;
  eq.free_steps = 200;
  eq.seed = 5;
  const Particle p = equilibrate_particle(shape, params(2), eq);
  auto vel = p.vel;
  // give it a spin and a drift so that the conservation checks are not trivially 0 = 0
  for (int i = 0; i < p.size(); ++i) {
    vel[3 * i] += 0.1 - 0.02 * p.pos[3 * i + 1];
    vel[3 * i + 1] += 0.02 * p.pos[3 * i];
  }
  Simulation sim(p.pos, vel, params(2));
  const auto mom = [&](double P[3], double Lz[3]) {
    double c[3];
    center_of_mass(sim.positions(), 0, sim.size(), c);
    P[0] = P[1] = P[2] = Lz[0] = Lz[1] = Lz[2] = 0.0;
    const auto& x = sim.positions();
    const auto& v = sim.velocities();
    for (int i = 0; i < sim.size(); ++i) {
      for (int d = 0; d < 3; ++d) P[d] += v[3 * i + d];
      const double r[3] = {x[3 * i] - c[0], x[3 * i + 1] - c[1], x[3 * i + 2] - c[2]};
      Lz[0] += r[1] * v[3 * i + 2] - r[2] * v[3 * i + 1];
      Lz[1] += r[2] * v[3 * i] - r[0] * v[3 * i + 2];
      Lz[2] += r[0] * v[3 * i + 1] - r[1] * v[3 * i];
    }
  };
  double P0[3], L0[3], P1[3], L1[3];
  mom(P0, L0);
  const double e0 = sim.potential_energy() + sim.kinetic_energy();
  sim.run(10000);
  mom(P1, L1);
  const double e1 = sim.potential_energy() + sim.kinetic_energy();
  EXPECT_LT(std::abs((e1 - e0) / e0), 1e-4) << "E0 " << e0 << " E1 " << e1;
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(P1[d], P0[d], 1e-10 * sim.size());
  const double Lmag = std::sqrt(L0[0] * L0[0] + L0[1] * L0[1] + L0[2] * L0[2]);
  ASSERT_GT(Lmag, 10.0);
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(L1[d], L0[d], 1e-6 * Lmag);
}

}  // namespace
}  // namespace maic::md
