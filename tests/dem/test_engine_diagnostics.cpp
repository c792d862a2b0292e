// Speed histograms (engine/diagnostics.hpp) and the field switch-on time (FieldParams::t_on).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "engine/diagnostics.hpp"
#include "engine/granular_state.hpp"
#include "engine/magnetics.hpp"

using namespace maic::dem;

namespace {

TEST(DemDiagnostics, HistogramEdgesAndCounts) {
  // values on the edges go to the bin that starts there; the top value to the last bin
  const Histogram h = histogram({0.0, 0.25, 0.5, 0.74, 1.0, 0.3}, 4, 1.0, false);
  ASSERT_EQ(h.edges.size(), 5u);
  EXPECT_DOUBLE_EQ(h.edges[1], 0.25);
  EXPECT_DOUBLE_EQ(h.edges[4], 1.0);
  EXPECT_EQ(h.counts, (std::vector<long>{1, 2, 2, 1}));
  EXPECT_THROW(histogram({1.5}, 4, 1.0, false), std::invalid_argument);
  // open top: overflow joins the last bin, whose edge is inf; counts sum to the input size
  const Histogram o = histogram({0.1, 7.0, 1e9}, 3, 0.3, true);
  EXPECT_TRUE(std::isinf(o.edges[3]));
  EXPECT_EQ(o.counts, (std::vector<long>{0, 1, 2}));
  // edges of 0.1 in 10 bins are not exact binary fractions: k/10 must land in bin k
  std::vector<double> v;
  for (int k = 0; k < 10; ++k) v.push_back(0.1 * k / 10);
  const Histogram e = histogram(v, 10, 0.1, false);
  for (long c : e.counts) EXPECT_EQ(c, 1);
  EXPECT_EQ(std::accumulate(e.counts.begin(), e.counts.end(), 0L), 10);
}

TEST(DemDiagnostics, FieldIsOffBeforeSwitchOnAndItsPhaseStartsThere) {
  FieldParams f;
  f.mode = FieldMode::Solenoid;
  f.turns_per_m = 5600;
  f.current = 5;
  f.frequency = 60;
  f.phase = 0.5;
  f.t_on = 0.2;
  const ExternalField b(f);
  const Eigen::Vector3d x(0.01, 0.01, 0.01);
  EXPECT_EQ(b.B(x, 0.1999).norm(), 0.0);
  // thesis eq 4.17 with t measured from the switch-on: mu0 N I0 sin(2 pi f (t - t_on) + phi)
  const double b0 = kMu0 * 5600 * 5;
  for (double dt : {0.0, 1e-3, 7.3e-3})
    EXPECT_NEAR(b.B(x, 0.2 + dt).z(), b0 * std::sin(2 * M_PI * 60 * dt + 0.5), 1e-12 * b0);
  f.mode = FieldMode::Rotating;
  const ExternalField r(f);
  EXPECT_EQ(r.B(x, 0.1).norm(), 0.0);
  EXPECT_NEAR(r.B(x, 0.2).x(), b0 * std::cos(0.5), 1e-12 * b0);
}

}  // namespace

namespace {

// One host species of 100 um in a 1 cm box without gravity (Walton-Braun springs, walls too).
Params host_box() {
  Params p;
  Species s;
  s.name = "host";
  s.radius = 1e-4;
  s.material.kn = 100;
  p.species = {s};
  p.wall.kn = 100;  // the walls' Walton-Braun spring
  p.box_lo = Eigen::Vector3d::Zero();
  p.box_hi = Eigen::Vector3d(0.01, 0.01, 0.01);
  p.gravity = Eigen::Vector3d::Zero();
  p.dt = 1e-7;
  return p;
}

// The granular temperature is the velocity variance about the slab's own mean, with the n - 1
// degrees of freedom that mean leaves: two spheres at +-u along x give T = 2 u^2 / 3 (not u^2/3),
// and a slab that holds one sphere has no temperature to give (0), though it has a density.
TEST(DemGranularState, UnbiasedTemperatureAndLoneSpheres) {
  const Params p = host_box();
  System sys(p);
  const double u = 0.3;
  std::vector<ParticleInit> init(3);
  init[0].x = {0.003, 0.005, 0.001};  // slab 0 of 2: the pair
  init[0].v = {u, 0, 0};
  init[1].x = {0.007, 0.005, 0.001};
  init[1].v = {-u, 0, 0};
  init[2].x = {0.005, 0.005, 0.008};  // slab 1: alone, moving
  init[2].v = {0, 0, 0.5};
  sys.insert(init);
  GranularStateAverage g(sys.params(), 2);
  g.sample(sys);
  const auto rows = g.rows();
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_NEAR(rows[0].granular_temperature, 2 * u * u / 3, 1e-15);
  EXPECT_EQ(rows[1].granular_temperature, 0.0);
  EXPECT_NEAR(rows[1].number_density * rows[1].volume, 1.0, 1e-12);
}

}  // namespace

namespace {

// A System holding another integrator's state (dem_lammps): its diagnostics read that state,
// its log holds the records handed to it, and it refuses to step (its histories are not the
// other integrator's).
TEST(DemAdoptState, DiagnosticsReadTheAdoptedStateAndTheSystemNoLongerSteps) {
  const Params p = host_box();
  System sys(p);
  std::vector<ParticleInit> init(2);
  init[0].x = {0.003, 0.005, 0.001};
  init[1].x = {0.007, 0.005, 0.001};
  sys.insert(init);
  const std::vector<Eigen::Vector3d> x = {{0.002, 0.005, 0.009}, {0.008, 0.005, 0.009}};
  const std::vector<Eigen::Vector3d> v = {{0.3, 0, 0}, {0, 0.4, 0}}, w = {{0, 0, 5}, {0, 0, 0}};
  CollisionRecord r;
  r.pair_type = "host-host";
  r.t_start = 1e-3;
  sys.adopt_state(x, v, w, 2e-3, 20000, {r});
  EXPECT_EQ(sys.position(1), x[1]);
  EXPECT_DOUBLE_EQ(sys.time(), 2e-3);
  EXPECT_EQ(sys.steps(), 20000);
  EXPECT_NEAR(sys.mean_speed()[0], 0.35, 1e-15);
  EXPECT_NEAR(sys.mean_omega()[0], 2.5, 1e-15);
  const auto rho = sys.number_density(2);  // both spheres now in the upper slab
  EXPECT_EQ(rho[0][0], 0.0);
  EXPECT_EQ(rho[0][1], 1.0);
  ASSERT_EQ(sys.collisions().size(), 1u);
  EXPECT_EQ(sys.collision_counts(0, 1)["host-host"], 1);
  EXPECT_THROW(sys.run(1), std::logic_error);
  EXPECT_THROW(sys.adopt_state({x[0]}, v, w, 0, 0, {}), std::invalid_argument);
}

}  // namespace
