// System-level behaviour: neighbour search, determinism (seed, threads), checkpoint/restart,
// guards (time step, packing, NaN), diagnostics and collision counts.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <sstream>

#include "engine/system.hpp"

using namespace maic::dem;
using Eigen::Vector3d;

namespace {

constexpr double kPi = 3.14159265358979323846;

// thesis-like mixture, scaled down: magnets (2.36 mm, 4700) + hosts (200 um -> 400 um here)
Params mixture(NormalModel model, int threads = 1) {
  Species mg, h;
  mg.name = "magnet";
  mg.radius = 1.18e-3;
  mg.density = 4700;
  mg.dipole = 2.6e-4;
  mg.material.kn = 200.0;
  h.name = "host";
  h.radius = 2e-4;
  h.density = 1190;
  h.material.kn = 50.0;
  Params p;
  p.species = {mg, h};
  p.wall = h.material;
  p.wall.kn = 200.0;
  p.model = model;
  p.box_lo = Vector3d::Zero();
  p.box_hi = Vector3d(0.01, 0.01, 0.015);
  p.dt = model == NormalModel::WaltonBraun ? 2e-6 : 1e-6;
  p.skin = 1e-4;
  p.threads = threads;
  p.field.mode = FieldMode::Solenoid;
  p.field.turns_per_m = 28000;
  p.field.current = 5;
  p.field.frequency = 60;
  p.hamaker = 1e-19;
  p.vdw_cutoff = 5e-6;
  return p;
}

bool same_state(const System& a, const System& b) {
  if (a.size() != b.size()) return false;
  for (int i = 0; i < a.size(); ++i) {
    if (std::memcmp(a.position(i).data(), b.position(i).data(), 3 * sizeof(double)) ||
        std::memcmp(a.velocity(i).data(), b.velocity(i).data(), 3 * sizeof(double)) ||
        std::memcmp(a.omega(i).data(), b.omega(i).data(), 3 * sizeof(double)) ||
        std::memcmp(a.orientation(i).coeffs().data(), b.orientation(i).coeffs().data(),
                    4 * sizeof(double)))
      return false;
  }
  if (a.collisions().size() != b.collisions().size()) return false;
  for (std::size_t k = 0; k < a.collisions().size(); ++k) {
    const auto &ra = a.collisions()[k], &rb = b.collisions()[k];
    if (ra.i != rb.i || ra.j != rb.j || ra.t_start != rb.t_start ||
        ra.max_normal_force != rb.max_normal_force)
      return false;
  }
  return true;
}

void kick(System& s) {  // deterministic random velocities: collisions from the first steps
  for (int i = 0; i < s.size(); ++i)
    s.set_velocity(i, 0.5 * Vector3d(std::sin(1.3 * i), std::cos(2.1 * i), std::sin(0.7 * i + 1)));
}

}  // namespace

TEST(DemSystem, CellListContactsEqualBruteForce) {
  for (NormalModel m : {NormalModel::WaltonBraun, NormalModel::HertzMindlin}) {
    // random overlapping placement (explicit), random velocities, no gravity: many contacts,
    // particles fly apart so the list is rebuilt several times
    Params p = mixture(m);
    p.gravity = Vector3d::Zero();
    System sys(p);
    std::vector<ParticleInit> init;
    std::uint64_t s = 12345;
    auto u = [&s] {
      s = s * 6364136223846793005ull + 1442695040888963407ull;
      return static_cast<double>(s >> 11) * 0x1.0p-53;
    };
    for (int k = 0; k < 1500; ++k) {
      ParticleInit pi;
      pi.species = k < 5 ? 0 : 1;
      const double r = pi.species == 0 ? 1.18e-3 : 2e-4;
      pi.x =
          Vector3d(r + u() * (0.01 - 2 * r), r + u() * (0.01 - 2 * r), r + u() * (0.015 - 2 * r));
      pi.v = Vector3d(u() - 0.5, u() - 0.5, u() - 0.5);
      init.push_back(pi);
    }
    sys.insert(init);
    int checked = 0;
    for (int k = 0; k < 10; ++k) {
      sys.run(k == 0 ? 1 : 40);
      const auto a = sys.contact_pairs(), b = sys.contact_pairs_brute_force();
      EXPECT_EQ(a, b) << "at step " << sys.steps();
      checked += static_cast<int>(b.size());
    }
    EXPECT_GT(checked, 20);  // the comparison saw contacts
    EXPECT_GT(sys.neighbour_builds(), 2);
  }
}

TEST(DemSystem, SameSeedIsBitwiseIdentical) {
  System a(mixture(NormalModel::WaltonBraun)), b(mixture(NormalModel::WaltonBraun));
  a.insert_random({10, 600}, 5);
  b.insert_random({10, 600}, 5);
  a.run(1500);
  b.run(1500);
  EXPECT_TRUE(same_state(a, b));
  System c(mixture(NormalModel::WaltonBraun));
  c.insert_random({10, 600}, 6);
  EXPECT_NE(c.position(0).x(), a.position(0).x());
}

TEST(DemSystem, OneAndTwoThreadsBitwiseIdentical) {
  // every particle sums its pair forces in the order of a serial pass over the pairs, whatever
  // the thread count (pairs across thread ranges are evaluated apart): identical bits for 1, 2
  // and 3 threads
  for (NormalModel m : {NormalModel::WaltonBraun, NormalModel::HertzMindlin}) {
    System a(mixture(m, 1)), b(mixture(m, 2)), c(mixture(m, 3));
    for (System* s : {&a, &b, &c}) {
      s->insert_random({10, 600}, 9);
      kick(*s);
      s->run(1500);
    }
    EXPECT_TRUE(same_state(a, b));
    EXPECT_TRUE(same_state(a, c));
    EXPECT_GT(a.collisions().size(), 0u);
  }
}

TEST(DemSystem, ThreadSplitMadeAgainAtEveryStepKeepsTheBits) {
  // the split among the threads follows their measured times (Params::balance_*) and so differs
  // from run to run; it must only decide who computes what. A tolerance below zero splits again
  // at every step of the interval: the state stays that of one thread.
  for (NormalModel m : {NormalModel::WaltonBraun, NormalModel::HertzMindlin}) {
    Params p2 = mixture(m, 2);
    p2.balance_interval = 1;
    p2.balance_tolerance = -1.0;
    System a(mixture(m, 1)), b(p2), c(mixture(m, 2));
    for (System* s : {&a, &b, &c}) {
      s->insert_random({10, 600}, 9);
      kick(*s);
      s->run(1500);
    }
    EXPECT_TRUE(same_state(a, b));
    EXPECT_GT(b.thread_splits(), 1400);  // nearly every step (not those of a neighbour build)
    EXPECT_LT(c.thread_splits(), 200);   // builds, and splits where the times were unbalanced
    EXPECT_GT(a.collisions().size(), 0u);
  }
}

TEST(DemSystem, RefusesABalanceIntervalBelowZeroAndANanTolerance) {
  Params p = mixture(NormalModel::HertzMindlin, 2);
  p.balance_interval = -1;
  EXPECT_THROW(System{p}, std::invalid_argument);
  p.balance_interval = 50;
  p.balance_tolerance = std::nan("");
  EXPECT_THROW(System{p}, std::invalid_argument);
  p.balance_tolerance = 0.04;
  EXPECT_NO_THROW(System{p});
}

TEST(DemSystem, CheckpointRestartIsBitwiseIdentical) {
  for (NormalModel m : {NormalModel::WaltonBraun, NormalModel::HertzMindlin}) {
    const Params p = mixture(m, m == NormalModel::WaltonBraun ? 1 : 2);
    System full(p);
    full.insert_random({10, 600}, 21);
    System half(p);
    half.insert_random({10, 600}, 21);
    kick(full);
    kick(half);
    full.run(2000);
    half.run(1000);
    std::stringstream ss;
    half.save(ss);
    System restarted(p);
    restarted.load(ss);
    restarted.run(1000);
    EXPECT_TRUE(same_state(full, restarted));
    EXPECT_EQ(full.neighbour_builds(), restarted.neighbour_builds());
  }
}

// A checkpoint of an older format (3 and before: durations to the end of overlap) is refused
// with the reason, not read as the current layout; a file that is no checkpoint is refused too.
TEST(DemSystem, CheckpointOfAnOlderFormatIsRefused) {
  const Params p = mixture(NormalModel::WaltonBraun, 1);
  System sys(p);
  sys.insert_random({2, 20}, 3);
  std::stringstream ss;
  sys.save(ss);
  std::string bytes = ss.str();
  ASSERT_EQ(bytes.substr(0, 8), "MAICDEM4");
  bytes[7] = '3';
  std::stringstream old(bytes);
  System restarted(p);
  try {
    restarted.load(old);
    FAIL() << "read a format-3 checkpoint";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("checkpoint format 3 is from an older maic"),
              std::string::npos)
        << e.what();
  }
  std::stringstream junk("not a checkpoint at all");
  EXPECT_THROW(restarted.load(junk), std::runtime_error);
}

TEST(DemSystem, TimeStepGuardNamesThePair) {
  Params p = mixture(NormalModel::WaltonBraun);
  // stiffest pair: host-host, m* = m_h/2, K1 = 50 N/m: t_c = pi sqrt(m*/K1)
  const double mh = 4.0 / 3.0 * kPi * std::pow(2e-4, 3) * 1190;
  const double tc = kPi * std::sqrt(0.5 * mh / 50.0);
  p.dt = tc / 10;
  try {
    System sys(p);
    FAIL() << "accepted an unstable step";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("'host-host'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("use dt <="), std::string::npos) << msg;
    std::ostringstream safe;
    safe.precision(4);
    safe << tc / 20;
    EXPECT_NE(msg.find(safe.str()), std::string::npos) << msg;
  }
  p.dt = tc / 21;
  EXPECT_NO_THROW(System{p});
  p.model = NormalModel::HertzMindlin;
  p.dt = 1e-4;
  EXPECT_THROW(System{p}, std::invalid_argument);
}

TEST(DemSystem, InsertionRefusesOverfull) {
  System sys(mixture(NormalModel::WaltonBraun));
  try {
    sys.insert_random({10, 20000}, 1);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("packing limit"), std::string::npos);
  }
  // below the fraction limit but jammed in few attempts
  System s2(mixture(NormalModel::WaltonBraun));
  EXPECT_THROW(s2.insert_random({60, 0}, 1, 0.9, 50), std::runtime_error);
  // placement is non-overlapping and inside the box
  System s3(mixture(NormalModel::WaltonBraun));
  s3.insert_random({10, 600}, 2);
  EXPECT_EQ(s3.size(), 610);
  EXPECT_TRUE(s3.contact_pairs_brute_force().empty());
}

TEST(DemSystem, NonFiniteStateStopsWithParticleAndStep) {
  System sys(mixture(NormalModel::WaltonBraun));
  sys.insert_random({2, 20}, 3);
  sys.run(5);
  sys.set_velocity(7, Vector3d(std::nan(""), 0, 0));
  try {
    sys.step();
    FAIL();
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("particle 7"), std::string::npos) << msg;
    EXPECT_NE(msg.find("step 6"), std::string::npos) << msg;
  }
}

TEST(DemSystem, DiagnosticsAndCollisionCounts) {
  System sys(mixture(NormalModel::WaltonBraun));
  sys.insert_random({10, 600}, 4);
  const auto before = sys.number_density(5);
  sys.run(10000);  // 0.02 s of fall and first impacts
  const auto after = sys.number_density(5);
  for (const auto* nds : {&before, &after}) {
    ASSERT_EQ(nds->size(), 2u);
    for (const auto& nd : *nds) {
      double sum = 0;
      for (double v : nd) sum += v;
      EXPECT_NEAR(sum, 1.0, 1e-12);
    }
  }
  // particles fell: the lowest cell gains hosts
  EXPECT_GT(after[1][0], before[1][0]);
  const auto ms = sys.mean_speed();
  EXPECT_GT(ms[1], 0.0);
  const auto counts = sys.collision_counts(0, 1);
  long n = 0;
  for (const auto& [k, v] : counts) {
    n += v;
    EXPECT_TRUE(k == "host-wall" || k == "magnet-wall" || k == "magnet-host" || k == "host-host" ||
                k == "magnet-magnet")
        << k;
  }
  EXPECT_EQ(n, static_cast<long>(sys.collisions().size()));
  EXPECT_GT(counts.count("host-wall"), 0u);
  for (const auto& r : sys.collisions()) {
    EXPECT_GT(r.duration, 0.0);
    EXPECT_GE(r.max_overlap, 0.0);
    if (r.j < 0) {
      EXPECT_GE(r.wall, 0);
    }
  }
}

// A finite dipole cutoff takes the magnet pairs from a list rebuilt with the neighbour list
// (engine/dipole_pairs.hpp). The list must hold every pair that comes within the cutoff before
// the next rebuild: runs with a small and a large skin (rebuilds at different steps), with 1 and
// 2 threads, and from a checkpoint (a list built between two rebuilds) give the same bits; a
// cutoff beyond the box diagonal gives the bits of the all-pairs loop, and a short one differs.
TEST(DemSystem, DipoleCutoffListIsExactAcrossRebuilds) {
  auto params = [](double cutoff, double skin, int threads) {
    Params p = mixture(NormalModel::WaltonBraun, threads);
    p.dipole_cutoff = cutoff;
    p.skin = skin;
    return p;
  };
  auto run = [](const Params& p, long steps) {
    auto s = std::make_unique<System>(p);
    s->insert_random({40, 100}, 3);
    kick(*s);
    s->run(steps);
    return s;
  };
  const double rc = 4e-3;  // 1.7 magnet diameters: pairs enter and leave the cutoff
  const auto a = run(params(rc, 1e-4, 1), 3000);
  EXPECT_TRUE(same_state(*a, *run(params(rc, 4e-4, 1), 3000)));
  EXPECT_TRUE(same_state(*a, *run(params(rc, 1e-4, 2), 3000)));
  EXPECT_GT(a->neighbour_builds(), 3);
  {
    const Params p = params(rc, 1e-4, 1);
    auto half = run(p, 1500);
    std::stringstream ss;
    half->save(ss);
    System restarted(p);
    restarted.load(ss);
    restarted.run(1500);
    EXPECT_TRUE(same_state(*a, restarted));
  }
  const double diag = 0.02;  // > the 1 x 1 x 1.5 cm box's diagonal
  EXPECT_TRUE(same_state(*run(params(diag, 1e-4, 1), 3000),
                         *run(params(std::numeric_limits<double>::infinity(), 1e-4, 1), 3000)));
  EXPECT_FALSE(
      same_state(*a, *run(params(std::numeric_limits<double>::infinity(), 1e-4, 1), 3000)));
}
