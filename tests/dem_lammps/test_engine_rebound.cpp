// A head-on pair and a sphere on a wall on LAMMPS (dem_lammps::Device): the rebound, the
// duration, the peak force and overlap against Hertz's analytic collision and the damped
// dimensionless one (dem::hertz_restitution_from_c), and the collision log read at every step.
// Run on one rank and, by the test dem_lammps.two_ranks, on two: there LAMMPS splits the box at
// z = 0.01 m (a 1 x 1 x 2 grid), across which the pairs collide; the test checks the split.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>

#include "engine/contact_hertz_mindlin.hpp"
#include "engine/device.hpp"
#include "lammps_test_device.hpp"

using namespace maic;

namespace {

constexpr double kR = 1e-3, kRho = 2500.0, kE = 1e7, kNu = 0.3;

dem::Params device(double e) {
  dem::Species s;
  s.name = "glass";
  s.radius = kR;
  s.density = kRho;
  s.material = {kE, kNu, e, 0.5, 0.0};
  return dem_lammps_test::one_species(s, 1e-6);
}

// Hertz's head-on collision of reduced mass m and radius r at approach speed v, damped with
// coefficient c: the time scale t0 = d0 / v of x'' = -x^{3/2} - c x^{1/4} x', d0 =
// (m v^2 / k)^{2/5}, k = 4/3 E* sqrt(r) (Tsuji et al. 1992; contact_hertz_mindlin.hpp).
struct Hertz {
  double e_eff, m, r, v;
  double k() const { return 4.0 / 3.0 * e_eff * std::sqrt(r); }
  double d0() const { return std::pow(m * v * v / k(), 0.4); }
  double t0() const { return d0() / v; }
  // undamped: the largest overlap (15 m v^2 / (16 E* sqrt r))^{2/5} and its force
  double max_overlap() const {
    return std::pow(15.0 * m * v * v / (16.0 * e_eff * std::sqrt(r)), 0.4);
  }
  double max_force() const { return k() * std::pow(max_overlap(), 1.5); }
};

const double kMass = 4.0 / 3.0 * M_PI * kR * kR * kR * kRho;
const double kEeff = 1.0 / (2.0 * (1.0 - kNu * kNu) / kE);  // two of the same material

// The one collision of a run, on every rank
dem::CollisionRecord only_collision(const dem_lammps::Device& d) {
  EXPECT_EQ(d.collisions().size(), 1u);
  return d.collisions().empty() ? dem::CollisionRecord{} : d.collisions().front();
}

dem::CollisionRecord head_on(double e, double v) {
  dem_lammps::Device d(device(e), MPI_COMM_WORLD);
  const double gap = 5e-6;  // each sphere's distance from the touch
  d.insert({{0, {0.01, 0.01, 0.01 - kR - gap}, {0, 0, 0.5 * v}, {0, 0, 0}, {0, 0, 1}},
            {0, {0.01, 0.01, 0.01 + kR + gap}, {0, 0, -0.5 * v}, {0, 0, 0}, {0, 0, 1}}});
  d.run(500);
  if (d.ranks() == 2) {  // the two spheres started on different ranks
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    EXPECT_EQ(d.local_particles(), 1) << "rank " << rank;
  }
  return only_collision(d);
}

}  // namespace

TEST(LammpsRebound, ElasticPairMatchesHertzPeakExactly) {
  const double v = 1.0;
  const dem::CollisionRecord r = head_on(1.0, v);
  const Hertz h{kEeff, 0.5 * kMass, 0.5 * kR, v};
  EXPECT_EQ(r.pair_type, "glass-glass");
  EXPECT_EQ(r.i, 0);
  EXPECT_EQ(r.j, 1);
  // free flight before the touch: the logged approach speed is the one given
  EXPECT_NEAR(r.normal_velocity, v, 1e-12);
  // read at every step: the peak is within the discretisation of a ~140-step contact; a log read
  // every 10th step would miss it by up to ~0.3 %
  EXPECT_NEAR(r.max_overlap / h.max_overlap(), 1.0, 2e-4);
  EXPECT_NEAR(r.max_normal_force / h.max_force(), 1.0, 3e-4);
  EXPECT_NEAR(r.rebound_velocity / v, 1.0, 1e-3);
  double tau = 0.0;
  dem::hertz_restitution_from_c(0.0, &tau);
  EXPECT_NEAR(r.duration / (tau * h.t0()), 1.0, 2.0 * 1e-6 / r.duration);
  EXPECT_NEAR(r.max_tangential_force, 0.0, 1e-12);  // head-on: no shear
  EXPECT_DOUBLE_EQ(r.reduced_mass, 0.5 * kMass);
}

TEST(LammpsRebound, DampedPairReboundsAtTheRestitution) {
  for (double e : {0.5, 0.9}) {
    const double v = 1.0;
    const dem::CollisionRecord r = head_on(e, v);
    double tau = 0.0;
    EXPECT_NEAR(dem::hertz_restitution_from_c(dem::hertz_c_exact(e), &tau), e, 1e-9);
    const Hertz h{kEeff, 0.5 * kMass, 0.5 * kR, v};
    EXPECT_NEAR(r.normal_velocity, v, 1e-12);
    // LAMMPS's damping with the mapped coefficient gives our rebound (to the time step's error)
    EXPECT_NEAR(r.rebound_velocity / r.normal_velocity, e, 3e-3) << e;
    EXPECT_NEAR(r.duration / (tau * h.t0()), 1.0, 0.02) << e;
  }
}

TEST(LammpsRebound, SphereOnAWallReboundsAtTheWallsRestitution) {
  dem::Params p = device(0.7);
  p.wall.restitution = 0.5;  // the pair mixes the mean: 0.6
  p.wall.youngs = 2e7;
  dem_lammps::Device d(p, MPI_COMM_WORLD);
  const double v = 0.8;
  d.insert({{0, {0.01, 0.01, kR + 4e-6}, {0, 0, -v}, {0, 0, 0}, {0, 0, 1}}});
  d.run(400);
  const dem::CollisionRecord r = only_collision(d);
  EXPECT_EQ(r.pair_type, "glass-wall");
  EXPECT_EQ(r.j, -1);
  EXPECT_EQ(r.wall, 4);  // z-
  EXPECT_NEAR(r.normal_velocity, v, 1e-12);
  EXPECT_NEAR(r.rebound_velocity / v, 0.6, 3e-3);
  const double e_eff = 1.0 / ((1 - kNu * kNu) / kE + (1 - kNu * kNu) / 2e7);
  double tau = 0.0;
  dem::hertz_restitution_from_c(dem::hertz_c_exact(0.6), &tau);
  const Hertz h{e_eff, kMass, kR, v};
  EXPECT_NEAR(r.duration / (tau * h.t0()), 1.0, 0.02);
  // the state after the run: moving up at the rebound speed (no gravity)
  EXPECT_NEAR(d.velocities()[0].z(), r.rebound_velocity, 1e-3 * v);
}

// The same collisions on dem.device's engine: the two backends' records agree to the time
// step's error (LAMMPS damps with the half-step velocity, dem.device as its integrator does).
TEST(LammpsRebound, HeadOnPairAgreesWithDemDevice) {
  for (double e : {1.0, 0.5}) {
    const dem::CollisionRecord l = head_on(e, 1.0);
    dem::System s(device(e));
    const double gap = 5e-6;
    s.insert({{0, {0.01, 0.01, 0.01 - kR - gap}, {0, 0, 0.5}, {0, 0, 0}, {0, 0, 1}},
              {0, {0.01, 0.01, 0.01 + kR + gap}, {0, 0, -0.5}, {0, 0, 0}, {0, 0, 1}}});
    s.run(500);
    ASSERT_EQ(s.collisions().size(), 1u);
    const dem::CollisionRecord& o = s.collisions().front();
    EXPECT_NEAR(l.normal_velocity, o.normal_velocity, 1e-9);
    EXPECT_NEAR(l.rebound_velocity, o.rebound_velocity, 2e-3) << e;
    EXPECT_NEAR(l.max_normal_force / o.max_normal_force, 1.0, 1e-3) << e;
    EXPECT_NEAR(l.max_overlap / o.max_overlap, 1.0, 1e-3) << e;
    EXPECT_NEAR(l.duration, o.duration, 2.5e-6) << e;
    EXPECT_NEAR(l.t_start, o.t_start, 1.5e-6) << e;
  }
}

// An oblique collision: LAMMPS's tangential force, read from compute pair/local with the pair's
// shear history, against dem.device's. The two cap a sliding contact differently
// (contact_hertz_mindlin.hpp), so they agree to ~0.5 % here, not to the bit; a history read
// from the wrong pair would give an unrelated force.
TEST(LammpsRebound, ObliquePairsTangentialForceAgreesWithDemDevice) {
  for (double vt : {0.02, 0.5}) {
    dem::Params p = device(0.5);
    const std::vector<dem::ParticleInit> parts = {
        {0, {0.01, 0.01, 0.01 - kR - 5e-6}, {0.5 * vt, 0, 0.5}, {0, 0, 0}, {0, 0, 1}},
        {0, {0.01, 0.01, 0.01 + kR + 5e-6}, {-0.5 * vt, 0, -0.5}, {0, 0, 0}, {0, 0, 1}}};
    dem_lammps::Device d(p, MPI_COMM_WORLD);
    d.insert(parts);
    d.run(500);
    dem::System s(p);
    s.insert(parts);
    s.run(500);
    const dem::CollisionRecord l = only_collision(d);
    ASSERT_EQ(s.collisions().size(), 1u);
    const dem::CollisionRecord& o = s.collisions().front();
    EXPECT_GT(o.max_tangential_force, 0.01 * o.max_normal_force * vt);
    EXPECT_NEAR(l.max_tangential_force / o.max_tangential_force, 1.0, 0.01) << vt;
    EXPECT_NEAR(l.max_normal_force / o.max_normal_force, 1.0, 1e-3) << vt;
  }
}

// The log read over the pair style's list with the replica of its law (the default) against
// LAMMPS's own single() through compute pair/local: the same contacts and peaks, for sliding and
// sticking oblique impacts of spinning spheres (the cap's reset and the rolling term included).
TEST(LammpsRebound, ListReadingEqualsLammpsCompute) {
  for (double vt : {0.02, 0.5}) {
    const std::vector<dem::ParticleInit> parts = {
        {0, {0.01, 0.01, 0.01 - kR - 5e-6}, {0.5 * vt, 0, 0.5}, {0, 40, 10}, {0, 0, 1}},
        {0, {0.01, 0.01, 0.01 + kR + 5e-6}, {-0.5 * vt, 0.1 * vt, -0.5}, {5, 0, -20}, {0, 0, 1}}};
    dem::CollisionRecord r[2];
    int k = 0;
    for (auto reading :
         {dem_lammps::ContactReading::PairList, dem_lammps::ContactReading::Computes}) {
      dem_lammps::Device d(device(0.5), MPI_COMM_WORLD, "", reading);
      d.insert(parts);
      d.run(500);
      r[k++] = only_collision(d);
    }
    EXPECT_GT(r[1].max_tangential_force, 1e-4 * r[1].max_normal_force) << vt;
    EXPECT_EQ(r[0].t_start, r[1].t_start);
    EXPECT_EQ(r[0].duration, r[1].duration);
    EXPECT_NEAR(r[0].max_normal_force / r[1].max_normal_force, 1.0, 1e-12) << vt;
    EXPECT_NEAR(r[0].max_tangential_force / r[1].max_tangential_force, 1.0, 1e-9) << vt;
    EXPECT_NEAR(r[0].rebound_velocity, r[1].rebound_velocity, 1e-12) << vt;
  }
}
