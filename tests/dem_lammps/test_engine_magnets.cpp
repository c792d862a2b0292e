// Magnets on LAMMPS (dem_lammps::Device): two point dipoles pulling each other into a
// collision, and a magnet spun up by a uniform field, against dem.device's engine on the same
// parameters and against the analytic torque. Also run on two ranks (dem_lammps.two_ranks):
// there the two magnets start on different ranks.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>

#include "engine/device.hpp"
#include "engine/magnetics.hpp"
#include "lammps_test_device.hpp"

using namespace maic;

namespace {

constexpr double kR = 1.18e-3, kRho = 4700.0, kM = 2.6e-4;  // the thesis's magnets, 0.26 emu

dem::Params magnets() {
  dem::Species s;
  s.name = "magnet";
  s.radius = kR;
  s.density = kRho;
  s.dipole = kM;
  s.material = {1e7, 0.3, 0.8, 0.5, 0.0};
  return dem_lammps_test::one_species(s, 2e-6);
}

}  // namespace

// Head to tail along z, 6 mm apart, at rest: they attract (F = 3 mu0 m^2 / (2 pi r^4) at the
// start) and collide; the first touch's time and speed on LAMMPS equal dem.device's.
TEST(LammpsMagnets, TwoDipolesPullEachOtherIntoACollisionAsOnDemDevice) {
  const std::vector<dem::ParticleInit> parts = {
      {0, {0.01, 0.01, 0.007}, {0, 0, 0}, {0, 0, 0}, {0, 0, 1}},
      {0, {0.01, 0.01, 0.013}, {0, 0, 0}, {0, 0, 0}, {0, 0, 1}}};
  dem_lammps::Device d(magnets(), MPI_COMM_WORLD);
  d.insert(parts);
  if (d.ranks() == 2) EXPECT_EQ(d.local_particles(), 1);
  const long steps = 40000;  // 80 ms
  d.run(steps);
  dem::System s(magnets());
  s.insert(parts);
  s.run(steps);
  ASSERT_FALSE(s.collisions().empty());
  ASSERT_FALSE(d.collisions().empty());
  const dem::CollisionRecord &l = d.collisions().front(), &o = s.collisions().front();
  EXPECT_EQ(l.pair_type, "magnet-magnet");
  EXPECT_NEAR(l.t_start, o.t_start, 2.5e-6);  // the same step, or the next
  EXPECT_GT(o.normal_velocity, 0.01);
  EXPECT_NEAR(l.normal_velocity / o.normal_velocity, 1.0, 2e-3);
  // the attraction at the start, from the first step's velocity change of either code
  const double r = 0.006, m = 4.0 / 3.0 * M_PI * kR * kR * kR * kRho;
  const double f = 3.0 * dem::kMu0 * kM * kM / (2.0 * M_PI * std::pow(r, 4));
  dem_lammps::Device one(magnets(), MPI_COMM_WORLD);
  one.insert(parts);
  one.run(1);
  EXPECT_NEAR(one.velocities()[0].z() / (f / m * magnets().dt), 1.0, 1e-3);
}

// A magnet along x in a steady field B along z: the torque m x B = -m B y spins it up at
// m B / I (I = 2/5 m R^2) while the angle is small.
TEST(LammpsMagnets, UniformFieldTorqueSpinsTheMagnetUp) {
  dem::Params p = magnets();
  p.field.mode = dem::FieldMode::Solenoid;
  p.field.turns_per_m = 5600;
  p.field.current = 1.0;
  p.field.frequency = 0.0;
  p.field.phase = M_PI / 2;  // sin = 1: steady
  const std::vector<dem::ParticleInit> parts = {
      {0, {0.01, 0.01, 0.01}, {0, 0, 0}, {0, 0, 0}, {1, 0, 0}}};
  dem_lammps::Device d(p, MPI_COMM_WORLD);
  d.insert(parts);
  const long steps = 100;
  d.run(steps);
  const double B = dem::kMu0 * 5600, m = 4.0 / 3.0 * M_PI * kR * kR * kR * kRho;
  const double I = 0.4 * m * kR * kR;
  const double t = steps * p.dt;
  EXPECT_NEAR(d.omegas()[0].y() / (-kM * B * t / I), 1.0, 1e-3);
  EXPECT_NEAR(d.omegas()[0].x(), 0.0, 1e-9);
  dem::System s(p);
  s.insert(parts);
  s.run(steps);
  EXPECT_NEAR(d.omegas()[0].y() / s.omega(0).y(), 1.0, 1e-6);
}

// Two magnets held in contact by their own attraction (at the overlap where Hertz balances
// 3 mu0 m^2 / (2 pi d^4)) drift together along z through the ranks' split at z = 0.01 m: on two
// ranks the pair's contact passes from one rank's list to the other's (LAMMPS re-neighbours as
// they move), which the tracker must hand over, not end: no collision ends in the run. Without
// the hand-over, the contact would end on one rank and open on the other.
TEST(LammpsMagnets, AContactCrossingTheRanksSplitIsHandedOverNotEnded) {
  dem::Params p = magnets();
  const double d = 2.0 * kR;
  const double f = 3.0 * dem::kMu0 * kM * kM / (2.0 * M_PI * std::pow(d, 4));
  const double e_eff = 1.0 / (2.0 * (1.0 - 0.09) / 1e7);
  const double k = 4.0 / 3.0 * e_eff * std::sqrt(0.5 * kR);
  const double overlap = std::pow(f / k, 2.0 / 3.0);  // k delta^1.5 = F
  const double z0 = 0.006, v = 0.1;
  const std::vector<dem::ParticleInit> parts = {
      {0, {0.01, 0.01, z0}, {0, 0, v}, {0, 0, 0}, {0, 0, 1}},
      {0, {0.01, 0.01, z0 + d - overlap}, {0, 0, v}, {0, 0, 0}, {0, 0, 1}}};
  dem_lammps::Device dev(p, MPI_COMM_WORLD);
  dev.insert(parts);
  dev.run(20000);  // 40 ms: 4 mm up, both centres across z = 0.01
  const auto x = dev.positions();
  EXPECT_GT(x[0].z(), 0.0095);
  EXPECT_GT(x[1].z(), 0.012);
  EXPECT_NEAR(x[1].z() - x[0].z(), d - overlap, 0.5 * overlap);  // still in contact
  EXPECT_TRUE(dev.collisions().empty())
      << dev.collisions().size() << " ended, the first at t = "
      << (dev.collisions().empty() ? 0.0 : dev.collisions().front().t_start);
}
