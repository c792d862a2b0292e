// Collisions: equilibration determinism, placement, inter-particle force, outcome on
// unambiguous cases. Expected values: a brute-force inter-particle force sum written here;
// kinematics (a pair that barely interacts keeps its relative velocity; a very slow head-on
// pair is captured by the attraction).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/builder.hpp"
#include "engine/collision.hpp"
#include "engine/relax.hpp"

namespace maic::md {
namespace {

Particle particle(int n, double angle, std::uint64_t seed) {
  const double a = fcc_equilibrium_lattice_constant(LJ(2.5, true));
  EquilibrationParams eq;
  eq.rescale_steps = 500;
  eq.free_steps = 200;
  eq.seed = seed;
  MDParams md;
  md.threads = 1;
  return equilibrate_particle(build_fcc_sphere(n, a, angle), md, eq);
}

TEST(EngineCollision, EquilibrationIsSeededDeterministicAndCold) {
  const Particle p = particle(152, 0.2, 3), q = particle(152, 0.2, 3), r = particle(152, 0.2, 4);
  EXPECT_TRUE(p.fire.converged);
  EXPECT_LT(p.fire.max_force, 1e-6);
  EXPECT_EQ(p.pos, q.pos);
  EXPECT_EQ(p.vel, q.vel);
  EXPECT_NE(p.pos, r.pos);
  // KE 0.0125 eps per molecule -> T = 2 KE/(3 - 3/N) ~ 0.0083; after free NVE roughly half of it
  // goes into potential energy (equipartition in a harmonic solid).
  EXPECT_GT(p.temperature, 0.002);
  EXPECT_LT(p.temperature, 0.012);
}

TEST(EngineCollision, PlacementRefusesOverlapAndReportsInterParticleForce) {
  // Section 2.2: two 336-molecule particles at rest, 4 Angstrom apart, read as the distance
  // between the closest atoms (the faceted surfaces lie inside the D/2 spheres).
  const Units u;
  const Particle p1 = particle(336, 0.0, 1), p2 = particle(336, 0.0, 2);
  EXPECT_THROW(place_pair(p1, p2, {-4.0, 0.0, 0.0}), std::invalid_argument);
  const auto closest = [](const PairSystem& s) {
    double d2 = 1e300;
    for (int i = 0; i < s.n1; ++i)
      for (int j = s.n1; j < s.size(); ++j) {
        double q = 0.0;
        for (int k = 0; k < 3; ++k) q += std::pow(s.pos[3 * i + k] - s.pos[3 * j + k], 2);
        d2 = std::min(d2, q);
      }
    return std::sqrt(d2);
  };
  PairPlacement pl;
  for (int it = 0; it < 30; ++it)  // closest distance is monotone in the gap: fixed point
    pl.gap += u.to_reduced(4e-10, Units::Kind::Length) - closest(place_pair(p1, p2, pl));
  const PairSystem sys = place_pair(p1, p2, pl);
  EXPECT_NEAR(closest(sys), 4e-10 / u.sigma, 1e-9);
  MDParams md;
  md.threads = 2;
  Simulation sim(sys.pos, sys.vel, md);
  const Observation o = observe(sim, sys.n1);
  // brute force: sum of LJ forces on particle-1 atoms from particle-2 atoms
  double fx = 0.0;
  for (int i = 0; i < sys.n1; ++i)
    for (int j = sys.n1; j < sys.size(); ++j) {
      double d[3];
      for (int k = 0; k < 3; ++k) d[k] = sys.pos[3 * i + k] - sys.pos[3 * j + k];
      const double r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      if (r < 2.5) fx += (48 * std::pow(r, -13) - 24 * std::pow(r, -7)) * d[0] / r;
    }
  EXPECT_NEAR(o.force12[0], fx, 1e-9 * std::abs(fx));
  EXPECT_GT(o.force12[0], 0.0);  // attraction: particle 1 (left) is pulled to +x
  EXPECT_TRUE(o.connected);      // 1.16 sigma < the 1.5 sigma bond criterion
  EXPECT_EQ(o.exchanged, 0);
  // mean attraction during the approach, and the particles do approach
  CollisionParams cp;
  cp.steps = 1000;
  cp.observe_interval = 10;
  cp.max_extensions = 0;
  const auto res = run_collision(sys, md, cp);
  double mean = 0.0;
  int approach = 0;  // the thesis's window: steps 1 to 200
  for (const auto& ob : res.observations) {
    if (ob.step > 200) break;
    mean += ob.force12[0];
    ++approach;
  }
  ASSERT_GT(approach, 0);
  EXPECT_GT(mean / approach, 0.0);
  EXPECT_LT(res.observations.back().distance, res.observations.front().distance);
  EXPECT_GT(to_si(res.observations.front(), u).force12[0], 0.0);
}

TEST(EngineCollision, SlowHeadOnSticks) {
  const Particle p1 = particle(152, 0.3, 11), p2 = particle(152, -0.3, 12);
  const PairSystem sys = place_pair(p1, p2, {1.0, 0.0, 0.01});
  MDParams md;
  md.threads = 2;
  CollisionParams cp;
  cp.steps = 8000;
  cp.window_steps = 3000;
  cp.extension_steps = 4000;
  cp.max_extensions = 2;
  const auto res = run_collision(sys, md, cp);
  EXPECT_EQ(res.outcome, Outcome::Stick) << res.reason;
  const auto& last = res.observations.back();
  EXPECT_TRUE(last.connected);
  EXPECT_GT(last.neck_diameter, 2.0);  // a real contact, several atoms wide
  EXPECT_LT(last.neck_diameter, p1.diameter);
}

// The pruned scans of closest_distance and first_contact_time skip only pairs that cannot change
// their result: the same bits as trying every pair, on particles apart, offset, overlapping and
// in random clouds.
TEST(EngineCollision, PrunedScansEqualEveryPairBitForBit) {
  auto brute_closest = [](const PairSystem& s) {
    double d2 = 1e300;
    const double* x = s.pos.data();
    for (int i = 0; i < s.n1; ++i)
      for (int j = s.n1; j < s.size(); ++j) {
        const double a = x[3 * i] - x[3 * j], b = x[3 * i + 1] - x[3 * j + 1],
                     c = x[3 * i + 2] - x[3 * j + 2];
        d2 = std::min(d2, a * a + b * b + c * c);
      }
    return std::sqrt(d2);
  };
  auto brute_contact = [](const PairSystem& s, double d) {
    const double v = s.impact_velocity, d2 = d * d;
    const double* x = s.pos.data();
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < s.n1; ++i)
      for (int j = s.n1; j < s.size(); ++j) {
        const double X = x[3 * j] - x[3 * i], Y = x[3 * j + 1] - x[3 * i + 1],
                     Z = x[3 * j + 2] - x[3 * i + 2];
        const double rho2 = Y * Y + Z * Z;
        if (X * X + rho2 <= d2) return 0.0;
        if (!(v > 0.0) || rho2 > d2 || X <= 0.0) continue;
        best = std::min(best, (X - std::sqrt(d2 - rho2)) / v);
      }
    return best;
  };
  std::vector<PairSystem> cases;
  const Particle p1 = particle(201, 0.0, 61), p2 = particle(135, 0.3, 62);
  for (const auto& pl : {PairPlacement{2.0, 0.0, 0.02}, PairPlacement{1.2, 0.4, 0.05},
                         PairPlacement{-0.6, 0.0, 0.02}, PairPlacement{3.0, 0.9, 0.0}})
    cases.push_back(place_pair(p1, p2, pl));
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int c = 0; c < 20; ++c) {  // two random clouds, sometimes interpenetrating
    PairSystem s;
    s.n1 = 40 + c;
    for (int k = 0; k < 3 * (s.n1 + 50); ++k)
      s.pos.push_back(u(rng) + (k % 3 == 0 && k >= 3 * s.n1 ? c * 0.4 : 0.0));
    s.impact_velocity = c % 4 == 0 ? 0.0 : 0.01 * c;
    cases.push_back(s);
  }
  for (std::size_t k = 0; k < cases.size(); ++k) {
    EXPECT_EQ(closest_distance(cases[k]), brute_closest(cases[k])) << k;
    for (const double d : {0.5, 1.5, 4.0})
      EXPECT_EQ(first_contact_time(cases[k], d), brute_contact(cases[k], d)) << k << " " << d;
  }
}

TEST(EngineCollision, FirstContactTimeIsWhenRigidFreeFlightFirstTouches) {
  // Checked by moving particle 2 rigidly and measuring the closest distance by brute force.
  const Particle p1 = particle(55, 0.0, 51), p2 = particle(55, 0.4, 52);
  for (const double offset : {0.0, 0.5}) {
    const PairSystem sys = place_pair(p1, p2, {2.0, offset, 0.02});
    const double t = first_contact_time(sys, 1.5);
    ASSERT_TRUE(std::isfinite(t));
    const auto closest_at = [&](double time) {
      PairSystem q = sys;
      for (int j = q.n1; j < q.size(); ++j) q.pos[3 * j] -= 0.02 * time;
      return closest_distance(q);
    };
    EXPECT_NEAR(closest_at(t), 1.5, 1e-9) << offset;
    EXPECT_GT(closest_at(0.999 * t), 1.5) << offset;
  }
  // Already in contact: 0. Never (at rest, or an offset beyond every pair): infinity.
  const PairSystem touching = place_pair(p1, p2, {-0.6, 0.0, 0.02});
  ASSERT_LT(closest_distance(touching), 1.5);
  EXPECT_EQ(first_contact_time(touching, 1.5), 0.0);
  EXPECT_TRUE(std::isinf(first_contact_time(place_pair(p1, p2, {2.0, 0.0, 0.0}), 1.5)));
  EXPECT_TRUE(std::isinf(first_contact_time(place_pair(p1, p2, {2.0, 1.3, 0.02}), 1.5)));
}

TEST(EngineCollision, SlowHeadOnIsJudgedAfterItTouchesAndSticks) {
  // v = 0.01 sqrt(epsilon/m) (1.6 m/s for argon) from a 2 sigma gap (closest atoms >= 3 sigma,
  // beyond the cutoff): free flight to contact takes ~150 tau = 30000 steps. A fixed 2000-step
  // window (the old run length) ends long before: no_contact, not a verdict on sticking.
  const Particle p1 = particle(55, 0.0, 61), p2 = particle(55, 0.0, 62);
  const PairSystem sys = place_pair(p1, p2, {2.0, 0.0, 0.01});
  MDParams md;
  md.threads = 1;
  CollisionParams cp;
  cp.steps = 4000;
  cp.window_steps = 2000;
  cp.observe_interval = 50;
  cp.max_extensions = 0;
  cp.max_approach_steps = 0;  // the old fixed window
  const auto old = run_collision(sys, md, cp);
  EXPECT_EQ(old.outcome, Outcome::NoContact) << old.reason;
  EXPECT_TRUE(old.approach_capped);
  cp.max_approach_steps = 1000000;
  // The stuck pair still breathes (|s| 2.6-3.2 sigma) when the first window ends, and whether
  // its d|s|/dt is then small enough for a verdict depends on the kernel's round-off (the
  // AVX-512 kernel's trajectory needs more windows): extensions let the judge wait, as in a run.
  cp.max_extensions = 4;
  const auto res = run_collision(sys, md, cp);
  EXPECT_FALSE(res.approach_capped);
  EXPECT_EQ(res.approach_steps, static_cast<long>(std::ceil(first_contact_time(sys, 1.5) / md.dt)));
  EXPECT_GT(res.approach_steps, 20000);
  EXPECT_EQ(res.outcome, Outcome::Stick) << res.reason;
  const long judged = res.steps - res.approach_steps - cp.steps;  // steps of the extensions
  EXPECT_GE(judged, 0);
  EXPECT_EQ(judged % cp.extension_steps, 0);
  EXPECT_LE(judged, cp.max_extensions * cp.extension_steps);
}

TEST(EngineCollision, FastGrazingAtOffset12DPasses) {
  const Particle p1 = particle(152, 0.0, 21), p2 = particle(152, 0.0, 22);
  const double v = 2.0;
  const PairSystem sys = place_pair(p1, p2, {2.0, 1.2, v});
  MDParams md;
  md.threads = 2;
  CollisionParams cp;
  cp.steps = 5000;
  cp.window_steps = 1000;
  cp.max_extensions = 1;
  const auto res = run_collision(sys, md, cp);
  EXPECT_EQ(res.outcome, Outcome::Pass) << res.reason;
  // barely interacting: the relative velocity is almost unchanged
  EXPECT_NEAR(res.observations.back().vrel[0], -v, 0.05 * v);
  EXPECT_EQ(res.observations.back().lost[0] + res.observations.back().lost[1], 0);
}

TEST(EngineCollision, DriftMonitorStopsATooLargeStep) {
  const Particle p1 = particle(152, 0.0, 31), p2 = particle(152, 0.0, 32);
  const PairSystem sys = place_pair(p1, p2, {1.0, 0.0, 1.0});
  MDParams md;
  md.threads = 2;
  md.dt = 0.03;  // six times the default
  CollisionParams cp;
  cp.steps = 3000;
  cp.drift_limit = 1e-4;
  try {
    run_collision(sys, md, cp);
    FAIL() << "no drift detected";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("half as large"), std::string::npos) << e.what();
  }
}

TEST(EngineCollision, FastHeadOnFragmentsAndCountsEvaporatedAtoms) {
  // v = 8 sqrt(epsilon/m): 8 epsilon of kinetic energy per atom in the COM frame, more than the
  // cohesive energy per atom of the particle (|E_pot|/N < 6 epsilon), so the pair cannot stay one
  // drop. Evaporated atoms (no atom within rc) and lost atoms are recounted here by brute force.
  const Particle p1 = particle(79, 0.0, 41), p2 = particle(79, 0.0, 42);
  ASSERT_LT(-p1.potential_energy / p1.size(), 8.0);
  const PairSystem sys = place_pair(p1, p2, {1.0, 0.0, 8.0});
  MDParams md;
  md.threads = 1;  // small: robust on a loaded machine
  Simulation sim(sys.pos, sys.vel, md);
  sim.run(2500);
  const Observation o = observe(sim, sys.n1);
  const auto& x = sim.positions();
  const int n = sim.size();
  const auto d2 = [&](int i, int j) {
    double q = 0.0;
    for (int k = 0; k < 3; ++k) q += std::pow(x[3 * i + k] - x[3 * j + k], 2);
    return q;
  };
  int evaporated = 0;
  std::vector<int> comp(n, -1);
  int ncomp = 0;
  for (int i = 0; i < n; ++i) {
    bool alone = true;
    for (int j = 0; j < n && alone; ++j) alone = j == i || d2(i, j) >= 2.5 * 2.5;
    evaporated += alone;
    if (comp[i] >= 0) continue;
    std::vector<int> stack{i};  // 1.5 sigma clusters
    comp[i] = ncomp;
    while (!stack.empty()) {
      const int a = stack.back();
      stack.pop_back();
      for (int j = 0; j < n; ++j)
        if (comp[j] < 0 && d2(a, j) < 1.5 * 1.5) comp[j] = ncomp, stack.push_back(j);
    }
    ++ncomp;
  }
  EXPECT_GT(evaporated, 0);
  EXPECT_EQ(o.evaporated, evaporated);
  // main cluster of each particle = the cluster holding most of its atoms
  std::vector<int> c1(ncomp, 0), c2(ncomp, 0);
  for (int i = 0; i < n; ++i) ++(i < sys.n1 ? c1 : c2)[comp[i]];
  const int m1 = static_cast<int>(std::max_element(c1.begin(), c1.end()) - c1.begin());
  const int m2 = static_cast<int>(std::max_element(c2.begin(), c2.end()) - c2.begin());
  int lost1 = 0;
  for (int i = 0; i < sys.n1; ++i) {
    bool alone = true;
    for (int j = 0; j < n && alone; ++j) alone = j == i || d2(i, j) >= 2.5 * 2.5;
    lost1 += comp[i] != m1 && comp[i] != m2 && !alone;
  }
  EXPECT_EQ(o.lost[0], lost1);
  CollisionParams cp;
  cp.steps = 2500;
  cp.window_steps = 500;
  cp.max_extensions = 0;
  const auto res = run_collision(sys, md, cp);
  EXPECT_EQ(res.outcome, Outcome::Fragment) << res.reason;
  EXPECT_GT(res.observations.back().evaporated, 0);
}

}  // namespace
}  // namespace maic::md
