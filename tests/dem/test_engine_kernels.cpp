// The engine's hot-loop kernels against slow references: the two-level hashed neighbour search
// against all pairs, the vectorised dipole pair sums against magnetics.hpp's per-pair formulas
// (and Newton's third law, angular momentum), the quaternion drift against exact rotation, and
// the vectorised particle loop against the scalar path.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>
#include <utility>
#include <vector>

#include "engine/contact_touch.hpp"
#include "engine/cube_root.hpp"
#include "engine/dipole_pairs.hpp"
#include "engine/neighbour_search.hpp"
#include "engine/pair_kernel.hpp"
#include "engine/system.hpp"

using namespace maic::dem;
using Eigen::Vector3d;

namespace {

struct Lcg {  // portable uniform [0, 1)
  std::uint64_t s;
  double operator()() {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(s >> 11) * 0x1.0p-53;
  }
};

std::vector<std::pair<int, int>> brute_pairs(const std::vector<Vector3d>& x,
                                             const std::vector<double>& r, double extra) {
  std::vector<std::pair<int, int>> out;
  for (int i = 0; i < static_cast<int>(x.size()); ++i)
    for (int j = i + 1; j < static_cast<int>(x.size()); ++j) {
      const double rc = r[i] + r[j] + extra;
      if ((x[j] - x[i]).squaredNorm() < rc * rc) out.emplace_back(i, j);
    }
  return out;
}

std::vector<std::pair<int, int>> search_pairs(NeighbourSearch& ns, const std::vector<Vector3d>& x,
                                              const std::vector<double>& r, double extra,
                                              int threads) {
  std::vector<std::int32_t> pi, pj;
  std::vector<int> begin;
  ns.find(x, r, extra, pi, pj, begin, threads);
  std::vector<std::pair<int, int>> out;
  EXPECT_EQ(begin.size(), x.size() + 1);
  for (std::size_t i = 0; i + 1 < begin.size(); ++i)
    for (int k = begin[i]; k < begin[i + 1]; ++k) {
      EXPECT_EQ(pi[k], static_cast<int>(i));
      out.emplace_back(pi[k], pj[k]);
    }
  return out;
}

}  // namespace

TEST(DemKernels, NeighbourSearchEqualsAllPairs) {
  // thesis mixture sizes (R 1.18 mm, 100 um) plus a 150 um class (same level as 100 um), in a
  // dilute box, a dense settled layer (many small spheres per big cell), and a single size
  for (int layout = 0; layout < 3; ++layout) {
    Lcg u{77u + static_cast<unsigned>(layout)};
    std::vector<Vector3d> x;
    std::vector<double> r;
    const int n = layout == 1 ? 6000 : 2500;
    for (int k = 0; k < n; ++k) {
      const double rad = layout == 2 ? 1e-4 : (k % 50 == 0 ? 1.18e-3 : (k % 3 ? 1e-4 : 1.5e-4));
      const double h = layout == 1 ? 1.5e-3 : 0.06;  // the dense layer is 1.5 mm thick
      x.emplace_back(0.025 * u(), 0.025 * u(), h * u());
      r.push_back(rad);
    }
    x.emplace_back(-1e-3, 0.0125, 1e-3);  // a sphere pushed through a wall
    r.push_back(1e-4);
    const double extra = 1e-4;
    const auto ref = brute_pairs(x, r, extra);
    NeighbourSearch ns;
    const auto one = search_pairs(ns, x, r, extra, 1);
    const auto two = search_pairs(ns, x, r, extra, 2);
    EXPECT_EQ(one, ref) << "layout " << layout;
    EXPECT_EQ(two, ref) << "layout " << layout;
    EXPECT_GT(ref.size(), 10u);
    EXPECT_EQ(ns.big_count(), layout == 2 ? 0 : n / 50);
    // the two levels test far fewer candidates than all pairs
    EXPECT_LT(ns.candidates(), x.size() * x.size() / 20);
  }
}

TEST(DemKernels, DipolePairsMatchPerPairFormulas) {
  Lcg u{5};
  std::vector<Vector3d> x, m;
  for (int k = 0; k < 13; ++k) {
    x.emplace_back(0.02 * u(), 0.02 * u(), 0.03 * u());
    m.push_back(2.6e-4 * Vector3d(u() - 0.5, u() - 0.5, u() - 0.5).normalized());
  }
  DipolePairs dp;
  for (double cutoff : {std::numeric_limits<double>::infinity(), 0.012}) {
    std::vector<Vector3d> f, t;
    dp.compute(x, m, cutoff, f, t);
    Vector3d fsum = Vector3d::Zero(), lsum = Vector3d::Zero();
    double fscale = 0.0, lscale = 0.0;
    int skipped = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      Vector3d fr = Vector3d::Zero(), tr = Vector3d::Zero();
      for (std::size_t j = 0; j < x.size(); ++j) {
        if (j == i) continue;
        const Vector3d r = x[i] - x[j];
        if (r.norm() >= cutoff) {
          ++skipped;
          continue;
        }
        fr += dipole_force(m[i], m[j], r);
        tr += dipole_torque(m[i], m[j], r);
      }
      EXPECT_LT((f[i] - fr).norm(), 1e-12 * fr.norm()) << i;
      EXPECT_LT((t[i] - tr).norm(), 1e-12 * tr.norm()) << i;
      fsum += f[i];
      lsum += t[i] + x[i].cross(f[i]);
      fscale += f[i].norm();
      lscale += t[i].norm() + x[i].cross(f[i]).norm();
    }
    // Newton's third law and conservation of angular momentum (spin + orbital)
    EXPECT_LT(fsum.norm(), 1e-13 * fscale);
    EXPECT_LT(lsum.norm(), 1e-12 * lscale);
    if (std::isfinite(cutoff)) {
      EXPECT_GT(skipped, 10);
    }
  }
}

TEST(DemKernels, FreeRotationIsExact) {
  // a torque-free sphere (isotropic inertia) spins at constant w: after time t its body, and the
  // dipole fixed in it, are turned by |w| t about w. Two regimes of the integrator's rotation:
  // |w| dt / 2 = 0.005 (series) and 0.1 (libm sin/cos).
  for (double half : {0.005, 0.1}) {
    Species mg;
    mg.name = "magnet";
    mg.radius = 1e-3;
    mg.density = 4700;
    mg.dipole = 2.6e-4;
    mg.material.kn = 10.0;
    Params p;
    p.species = {mg};
    p.wall.kn = 10.0;
    p.gravity = Vector3d::Zero();
    p.dt = 2e-6;
    System sys(p);
    ParticleInit pi;
    pi.x = Vector3d(0.01, 0.01, 0.02);
    const Vector3d axis = Vector3d(0.3, -0.4, 0.87).normalized();
    const double wn = 2.0 * half / p.dt;
    pi.omega = wn * axis;
    pi.dipole_dir = Vector3d(1.0, 0.2, -0.1).normalized();
    sys.insert({pi});
    const long steps = 2000;
    sys.run(steps);
    const Vector3d expect =
        Eigen::AngleAxisd(wn * p.dt * steps, axis) * (mg.dipole * pi.dipole_dir);
    EXPECT_LT((sys.dipole(0) - expect).norm(), 1e-11 * mg.dipole) << half;
    EXPECT_NEAR(sys.orientation(0).norm(), 1.0, 1e-14);
    EXPECT_LT((sys.omega(0) - pi.omega).norm(), 1e-12 * wn);
  }
}

namespace {

// Magnets (2.36 mm, 4700 kg/m^3, 2.6e-4 A m^2) and 200 um PMMA-like hosts in a 1 x 1 x 1.5 cm
// box with van der Waals at the walls' reach: the system of the bit-for-bit kernel checks.
Params magnets_and_hosts() {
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
  p.wall.kn = 200.0;
  p.box_hi = Vector3d(0.01, 0.01, 0.015);
  p.dt = 2e-6;
  p.threads = 1;
  p.hamaker = 1e-19;
  p.vdw_cutoff = 5e-6;
  return p;
}

// The alternating solenoid of the kernel checks: a field with a gradient on the magnets.
void with_solenoid(Params& p) {
  p.field.mode = FieldMode::Solenoid;
  p.field.turns_per_m = 5600.0;
  p.field.current = 5.0;
  p.field.frequency = 60.0;
}

// Two runs that must agree bit for bit: every particle's state and last forces, and (whole)
// the checkpoint, so the contact histories and open records, and the largest friction ratio.
void expect_same_bits(const System& a, const System& b) {
  for (int i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.position(i), b.position(i)) << i;
    EXPECT_EQ(a.velocity(i), b.velocity(i)) << i;
    EXPECT_EQ(a.omega(i), b.omega(i)) << i;
    EXPECT_EQ(a.force(i), b.force(i)) << i;
    EXPECT_EQ(a.torque(i), b.torque(i)) << i;
  }
  std::ostringstream sa, sb;
  a.save(sa);
  b.save(sb);
  EXPECT_TRUE(sa.str() == sb.str());
  EXPECT_EQ(a.max_friction_ratio(), b.max_friction_ratio());
}

}  // namespace

TEST(DemKernels, SkinDoesNotChangeTheTrajectory) {
  // The skin only decides how often the list is rebuilt: far pairs add exact zeros, and contact
  // histories are carried across rebuilds. A 2 um skin (a rebuild every few steps) and a 200 um
  // skin must give the same collisions and the same state, bit for bit.
  auto make = [](double skin) {
    Params p = magnets_and_hosts();
    p.skin = skin;
    System s(p);
    s.insert_random({10, 600}, 9);
    for (int i = 0; i < s.size(); ++i)
      s.set_velocity(i, 0.5 * Vector3d(std::sin(1.3 * i), std::cos(2.1 * i), std::sin(0.7 * i)));
    s.run(1500);
    return s;
  };
  const System a = make(2e-6), b = make(2e-4);
  EXPECT_GT(a.neighbour_builds(), 10 * b.neighbour_builds());
  ASSERT_GT(a.collisions().size(), 50u);
  ASSERT_EQ(a.collisions().size(), b.collisions().size());
  for (std::size_t k = 0; k < a.collisions().size(); ++k) {
    EXPECT_EQ(a.collisions()[k].i, b.collisions()[k].i);
    EXPECT_EQ(a.collisions()[k].max_normal_force, b.collisions()[k].max_normal_force);
  }
  for (int i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.position(i), b.position(i)) << i;
    EXPECT_EQ(a.omega(i), b.omega(i)) << i;
  }
}

TEST(DemKernels, RunInsideAParallelRegionUsesTheTeamItGets) {
  // Inside another parallel region OpenMP gives the engine's region one thread (nesting off):
  // the engine must notice and still compute every particle, with the same bits as 1 thread.
  auto make = [](int threads) {
    Params p = magnets_and_hosts();
    p.hamaker = 0.0;  // contacts and dipoles only, as this check was written
    p.threads = threads;
    System s(p);
    s.insert_random({10, 400}, 3);
    for (int i = 0; i < s.size(); ++i)
      s.set_velocity(i, 0.5 * Vector3d(std::sin(1.3 * i), std::cos(2.1 * i), std::sin(0.7 * i)));
    return s;
  };
  System a = make(1), b = make(2);
  a.run(800);
#pragma omp parallel num_threads(2)
  {
#pragma omp single
    b.run(800);
  }
  ASSERT_GT(a.collisions().size(), 10u);
  EXPECT_EQ(a.collisions().size(), b.collisions().size());
  for (int i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.position(i), b.position(i)) << i;
    EXPECT_EQ(a.velocity(i), b.velocity(i)) << i;
  }
}

TEST(DemKernels, VectorisedParticleLoopEqualsScalarPath) {
  // Inside a run, the non-magnets' part of a step (gravity, kicks, drift, rotation) is the
  // vectorised loop of particle_kernel.hpp; the first and the last step of a run take the scalar
  // path (System::finish_particle, drift). n runs of one step therefore take the scalar path
  // alone, one run of n steps the vector loop: the same bits. With walls, van der Waals (wall
  // reach), magnets in a gradient field, and spins in all three rotation regimes (|w| dt / 2
  // below 1e-3, up to 0.05, and above: libm).
  for (bool rotate_all : {true, false}) {
    auto make = [&]() {
      Params p = magnets_and_hosts();
      with_solenoid(p);
      p.rotate_all = rotate_all;
      System s(p);
      s.insert_random({10, 403}, 4);  // 413: blocks of four and a remainder
      for (int i = 0; i < s.size(); ++i) {
        s.set_velocity(i, 0.5 * Vector3d(std::sin(1.3 * i), std::cos(2.1 * i), std::sin(0.7 * i)));
        const double spin = i % 3 == 0 ? 100.0 : i % 3 == 1 ? 5e3 : 6e4;  // rad/s
        s.set_omega(i, spin * Vector3d(std::cos(0.9 * i), std::sin(1.7 * i), 0.5));
      }
      return s;
    };
    System one = make(), steps = make();
    one.run(600);
    for (int k = 0; k < 600; ++k) steps.run(1);
    ASSERT_GT(one.collisions().size(), 10u);
    ASSERT_EQ(one.collisions().size(), steps.collisions().size());
    for (std::size_t k = 0; k < one.collisions().size(); ++k)
      EXPECT_EQ(one.collisions()[k].max_normal_force, steps.collisions()[k].max_normal_force);
    for (int i = 0; i < one.size(); ++i) {
      EXPECT_EQ(one.position(i), steps.position(i)) << i;
      EXPECT_EQ(one.velocity(i), steps.velocity(i)) << i;
      EXPECT_EQ(one.omega(i), steps.omega(i)) << i;
      EXPECT_EQ(one.orientation(i).coeffs(), steps.orientation(i).coeffs()) << i;
      EXPECT_EQ(one.force(i), steps.force(i)) << i;
      EXPECT_EQ(one.torque(i), steps.torque(i)) << i;
    }
  }
}

TEST(DemKernels, FloorKernelEqualsScalarWalls) {
  // Inside a run, the Walton–Braun contacts of particles resting on the floor alone go four at
  // a time through floor_kernel.hpp; a run's first and last steps take the scalar wall loop
  // (system_walls.hpp). n runs of one step against one run of n steps: the same bits, in the
  // whole checkpoint (histories, collision records) as in the state. Hosts on the floor with
  // slides, spins and bounces (friction at its cap, reversals, turning points, contacts that
  // close and open), some in the corners (two walls: the scalar path), and magnets in the field.
  auto make = [] {
    Params p = magnets_and_hosts();
    p.model = NormalModel::WaltonBraun;
    p.hamaker = 0.0;  // the kernel's case: no vdW
    p.collision_log = true;
    with_solenoid(p);
    System s(p);
    std::vector<ParticleInit> init;
    for (int k = 0; k < 4; ++k)
      init.push_back({0, Vector3d(0.002 + 0.002 * k, 0.005, 0.0017), Vector3d::Zero(),
                      Vector3d::Zero(), Vector3d(std::sin(k), std::cos(k), 0.3).normalized()});
    const double R = 2e-4;
    for (int a = 0; a < 20; ++a)
      for (int b = 0; b < 20; ++b) {
        const int k = 20 * a + b;
        const double x = a == 0 ? R : 0.5 * R + 2.4 * R * (a + 0.5);  // a = 0: on the x- wall
        const double z = R - 1e-7 * (1 + k % 5) + (k % 7 == 0 ? 2e-6 : 0.0);  // some above
        init.push_back(
            {1, Vector3d(x, 0.5 * R + 2.4 * R * (b + 0.5), z),
             Vector3d(0.02 * std::sin(1.3 * k), 0.02 * std::cos(2.1 * k), k % 3 == 0 ? -0.01 : 0.0),
             (k % 4 == 0 ? 300.0 : 20.0) * Vector3d(std::cos(0.9 * k), std::sin(1.7 * k), 0.5)});
      }
    init.push_back(
        {1, Vector3d(0.01 - R, 0.01 - R, R - 1e-7), Vector3d(0.01, 0.0, 0.0)});  // a corner
    s.insert(init);
    return s;
  };
  System one = make(), steps = make();
  one.run(1500);
  for (int k = 0; k < 1500; ++k) steps.run(1);
  ASSERT_GT(one.collisions().size(), 20u);
  ASSERT_EQ(one.collisions().size(), steps.collisions().size());
  expect_same_bits(one, steps);
}

TEST(DemKernels, PairKernelEqualsScalarPairs) {
  // Hertz–Mindlin pair contacts go four at a time through pair_kernel.hpp; Params::scalar_pairs
  // sends every pair through the scalar System::pair_force. Both must give the same bits: the
  // state, the histories and open records (the checkpoint), the closed records and the largest
  // friction ratio. Magnets and hosts of two materials (three pair types) thrown at each other in
  // a gradient field, with van der Waals in reach, so that contacts open, stick, slide and close
  // in every lane position; on 1 thread and on 2 (cross pairs, two ranges).
  for (int threads : {1, 2}) {
    auto make = [&](bool scalar, bool dense) {
      Params p = magnets_and_hosts();
      p.model = NormalModel::HertzMindlin;
      p.species[0].material.youngs = 2e7;
      p.species[1].material.poisson = 0.25;
      p.species[1].material.friction = 0.3;
      p.wall.youngs = 1e7;
      p.dt = 1e-6;
      with_solenoid(p);
      p.threads = threads;
      p.scalar_pairs = scalar;
      if (dense) {  // hosts alone, packed: the pruned lists of the kernel, re-pruned as they move
        p.species = {p.species[1]};
        p.box_hi = Vector3d(0.004, 0.004, 0.012);
      }
      System s(p);
      if (dense)
        s.insert_random({1800}, 5, 0.4);
      else
        s.insert_random({10, 601}, 5);
      for (int i = 0; i < s.size(); ++i) {
        s.set_velocity(i, 0.6 * Vector3d(std::sin(1.3 * i), std::cos(2.1 * i), std::sin(0.7 * i)));
        s.set_omega(i, 300.0 * Vector3d(std::cos(0.9 * i), std::sin(1.7 * i), 0.5));
      }
      s.run(1200);
      s.run(1300);  // a second run: its lists made again
      return s;
    };
    for (bool dense : {false, true}) {
      const System lanes = make(false, dense), scalar = make(true, dense);
      if (dense) {
        EXPECT_GT(lanes.neighbour_pairs(), 2u * lanes.size());
        EXPECT_GT(lanes.pair_prunes(), lanes.neighbour_builds() + 2);
        EXPECT_EQ(scalar.pair_prunes(), 0);
      }
      ASSERT_GT(lanes.collisions().size(), 100u);
      ASSERT_EQ(lanes.collisions().size(), scalar.collisions().size());
      for (std::size_t k = 0; k < lanes.collisions().size(); ++k) {
        const CollisionRecord &a = lanes.collisions()[k], &b = scalar.collisions()[k];
        EXPECT_EQ(a.i, b.i);
        EXPECT_EQ(a.j, b.j);
        EXPECT_EQ(a.t_start, b.t_start);
        EXPECT_EQ(a.normal_velocity, b.normal_velocity);
        EXPECT_EQ(a.rebound_velocity, b.rebound_velocity);
        EXPECT_EQ(a.max_normal_force, b.max_normal_force);
        EXPECT_EQ(a.max_tangential_force, b.max_tangential_force);
        EXPECT_EQ(a.max_overlap, b.max_overlap);
        EXPECT_EQ(a.duration, b.duration);
      }
      expect_same_bits(lanes, scalar);
      EXPECT_GT(lanes.max_friction_ratio(), 0.99);  // some contacts slid
    }
  }
}

TEST(DemKernels, PairKernelRaisesTheFrictionRatioAsTheScalarTouch) {
  // The largest |F_t| / (mu F_N) saturates at 1 once any contact slides, so the system tests
  // cannot see whether the lanes raise it. Here eight pairs (two blocks) touch for the first time
  // with small tangential speeds, so nothing slides: the kernel, from ratios below, between and
  // above the pairs' own, must end at the ratio contact_touch.hpp's touch reaches pair by pair
  // (the kernel tests a whole block against its first ratio before looking at any lane).
  using namespace maic::dem::detail;
  Params p;
  p.model = NormalModel::HertzMindlin;
  p.dt = 1e-6;
  const double R = 1e-4, m = 4.0 / 3.0 * 3.141592653589793 * R * R * R * 1190.0;
  std::vector<PairCoeffs> table(4, make_pair_coeffs(p, Material{}, Material{}, 0.5 * m, 0.5 * R));
  constexpr int kPairs = 8, n = 2 * kPairs;
  std::vector<double> x(n), y(n), z(n), vx(n), vy(n), vz(n), w(n, 0.0), rad(n, R);
  std::vector<int> species(n, 0), pi(kPairs), pj(kPairs), ks(kPairs);
  for (int k = 0; k < kPairs; ++k) {  // i at (k, 0, 0) mm, j touching it along a tilted normal
    const int i = 2 * k, j = i + 1;
    const Eigen::Vector3d nrm =
        Eigen::Vector3d(std::cos(0.7 * k), std::sin(0.7 * k), 0.3 + 0.1 * k).normalized();
    const Eigen::Vector3d xj = Eigen::Vector3d(1e-3 * k, 0, 0) + (2 * R - 1e-7 * (1 + k)) * nrm;
    const Eigen::Vector3d vt = nrm.cross(Eigen::Vector3d(0.3, -0.2, 0.5)) * (1e-4 * (1 + k));
    x[i] = 1e-3 * k, y[i] = 0, z[i] = 0, x[j] = xj.x(), y[j] = xj.y(), z[j] = xj.z();
    vx[i] = vy[i] = vz[i] = 0, vx[j] = vt.x(), vy[j] = vt.y(), vz[j] = vt.z();
    pi[k] = i, pj[k] = j, ks[k] = k;
  }
  // the scalar path's ratio after each pair, from r0 (System::pair_force's kinematics)
  auto scalar_ratio = [&](double r0) {
    double ratio = r0;
    for (int k = 0; k < kPairs; ++k) {
      const int i = pi[k], j = pj[k];
      const Eigen::Vector3d d(x[j] - x[i], y[j] - y[i], z[j] - z[i]);
      const double r = std::sqrt(d.squaredNorm());
      const Eigen::Vector3d nrm = d * (1.0 / r);
      const Eigen::Vector3d vc =
          Eigen::Vector3d(vx[j], vy[j], vz[j]) - Eigen::Vector3d(vx[i], vy[i], vz[i]);
      ContactHistory h;
      touch<HertzMindlin>(p, table[0], h, nullptr, nrm, (rad[i] + rad[j]) - r, vc, 0.0, ratio);
    }
    return ratio;
  };
  auto kernel_ratio = [&](double r0) {
    std::vector<ContactHistory> hist(kPairs);
    std::vector<std::uint8_t> open(kPairs, 0), scalar(kPairs, 0);
    std::vector<double> f[6];
    for (auto& a : f) a.assign(kPairs, 0.0);
    const PairContacts a{ks.data(),
                         kPairs,
                         pi.data(),
                         pj.data(),
                         {x.data(), y.data(), z.data()},
                         {vx.data(), vy.data(), vz.data()},
                         {w.data(), w.data(), w.data()},
                         rad.data(),
                         species.data(),
                         table.data(),
                         1,
                         hist.data(),
                         open.data(),
                         nullptr,
                         p.dt,
                         0.0,
                         0.0,
                         0.0,
                         0.0,
                         {f[0].data(), f[1].data(), f[2].data()},
                         {f[3].data(), f[4].data(), f[5].data()},
                         scalar.data()};
    double ratio = r0;
    EXPECT_EQ(pair_contacts(a, ratio), kPairs);
    for (int k = 0; k < kPairs; ++k) EXPECT_EQ(scalar[k], 0) << k;  // all in lanes
    return ratio;
  };
  const double top = scalar_ratio(0.0);
  ASSERT_GT(top, 0.0);
  ASSERT_LT(top, 0.5);  // nothing slid
  // from below every pair's ratio, between them, at the largest and above it
  for (double r0 : {0.0, 0.5 * top, 0.999 * top, top, 0.9})
    EXPECT_EQ(kernel_ratio(r0), scalar_ratio(r0)) << "from " << r0;
}

namespace {

// The contact laws skip a square root by comparing squares first (engine/contact.hpp): the
// shortcut must decide exactly as sqrt(b) > a, including at the rounding boundary, where a^2
// and b differ in the last bits (b = a^2 rounded, its neighbours, and b = fl(sqrt(b))^2).
TEST(DemKernels, SquareRootShortcutDecidesExactlyAsTheRoot) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mant(0.5, 1.0);
  std::uniform_int_distribution<int> expo(-80, 20);
  long cases = 0;
  for (int k = 0; k < 200000; ++k) {
    const double a = std::ldexp(mant(rng), expo(rng));
    const double a2 = a * a;
    for (double b : {a2, std::nextafter(a2, 0.0), std::nextafter(a2, 1e300),
                     std::nextafter(std::nextafter(a2, 0.0), 0.0), 4 * a2, 0.25 * a2}) {
      ASSERT_EQ(sqrt_exceeds(b, a), std::sqrt(b) > a) << a << " " << b;
      const double r = std::sqrt(b);
      ASSERT_EQ(sqrt_exceeds(b, r), std::sqrt(b) > r);
      ASSERT_EQ(sqrt_exceeds(b, std::nextafter(r, 0.0)), std::sqrt(b) > std::nextafter(r, 0.0));
      ++cases;
    }
  }
  EXPECT_EQ(cases, 1200000);
  EXPECT_FALSE(sqrt_exceeds(0.0, 0.0));
  EXPECT_TRUE(sqrt_exceeds(1e-300, 0.0));
  EXPECT_FALSE(sqrt_exceeds(std::nan(""), 1.0));
}

// Walton's friction law takes its x^(1/3) from cube_root (engine/cube_root.hpp, our scheme: a
// line and two Halley steps): within 2 ulp of the root (the long double root as the reference)
// on 2 M values over the whole normal range, the friction law's range [0, 1), and mantissas at
// both ends; exact where the root is exact (cubes of small integers and of powers of two); and
// std::cbrt's answer for what it leaves to std::cbrt (0, subnormals, negatives, inf, NaN).
TEST(DemKernels, CubeRootIsWithinTwoUlpOfTheRoot) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> mant(0.5, 1.0);
  std::uniform_int_distribution<int> expo(-1021, 1024);
  std::vector<double> xs = {1.0,
                            0.5,
                            0x1p-1022,
                            0x1.fffffffffffffp1023,
                            0.99999999999999989,
                            1.0000000000000002,
                            7.999999999999999,
                            1e-300,
                            1e300};
  for (int k = 0; k < 2000000; ++k) xs.push_back(std::ldexp(mant(rng), expo(rng)));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int k = 0; k < 200000; ++k) xs.push_back(unit(rng));
  for (const double x : xs) {
    const double r = detail::cube_root(x);
    const long double e = std::cbrt(static_cast<long double>(x));
    ASSERT_LE(std::fabs(static_cast<long double>(r) - e),
              2.0L * std::ldexp(1.0L, std::ilogb(r) - 52))
        << std::hexfloat << x;
  }
  for (int k = 1; k <= 100; ++k)
    EXPECT_EQ(detail::cube_root(static_cast<double>(k * k * k)), k) << k;
  for (int e = -340; e <= 340; ++e)
    EXPECT_EQ(detail::cube_root(std::ldexp(1.0, 3 * e)), std::ldexp(1.0, e)) << e;
  for (const double x : {0.0, -0.0, 1e-310, 0x1p-1074, -8.0, HUGE_VAL, std::nan("")}) {
    const double want = std::cbrt(x), got = detail::cube_root(x);
    EXPECT_TRUE(got == want || (std::isnan(got) && std::isnan(want))) << x;
  }
}

}  // namespace
