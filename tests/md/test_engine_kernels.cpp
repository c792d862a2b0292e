// The md engine's pair-force kernels (core.hpp "Kernel": atom list, cluster-pair list with the
// scalar tile kernel, and with the AVX2 kernel where this CPU has it), each against the O(N^2)
// reference of lj_reference.hpp: forces, energy and virial, open and periodic boxes, the cross
// interaction, tiny systems with filler slots, far-flung atoms, after many rebuilds and prunes
// (moved here from test_engine_core.cpp, now for every kernel); the pair
// visitor; determinism; and the kernel choice.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

#include "engine/core.hpp"
#include "lj_reference.hpp"

namespace maic::md {
namespace {

std::vector<Kernel> kernels_here() {
  std::vector<Kernel> k = {Kernel::Atom, Kernel::Cluster};
  if (cpu_has_avx2()) k.push_back(Kernel::Avx2);
  if (cpu_has_avx512()) k.push_back(Kernel::Avx512);
  return k;
}

class Kernels : public ::testing::TestWithParam<Kernel> {
 protected:
  MDParams params(int threads, double L = 0.0) const {
    MDParams p;
    p.threads = threads;
    p.kernel = GetParam();
    if (L > 0.0) p.box = {true, L};
    return p;
  }
};

// The virial W = sum_pairs r_ij . F_ij of the reference (its own loop).
double reference_virial(const std::vector<double>& p, double rc, double L) {
  const int n = static_cast<int>(p.size() / 3);
  double w = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      double r2 = 0.0;
      for (int k = 0; k < 3; ++k) {
        double d = p[3 * i + k] - p[3 * j + k];
        if (L > 0) d -= L * std::round(d / L);
        r2 += d * d;
      }
      if (r2 < rc * rc) w += 48.0 * std::pow(r2, -6) - 24.0 * std::pow(r2, -3);
    }
  return w;
}

void expect_matches_reference(const Simulation& s, const std::vector<double>& pos, double L) {
  const Brute b = brute_force(pos, 2.5, L);
  ASSERT_LT(b.e, -1.0);  // the configuration interacts
  EXPECT_NEAR(s.potential_energy(), b.e, 1e-10 * std::abs(b.e));
  const double w = reference_virial(pos, 2.5, L);
  EXPECT_NEAR(s.virial(), w, 1e-9 * (1.0 + std::abs(w)));
  for (std::size_t k = 0; k < pos.size(); ++k)
    ASSERT_NEAR(s.forces()[k], b.f[k], 1e-9 * (1.0 + std::abs(b.f[k]))) << "component " << k;
}

TEST_P(Kernels, OpenCloudWithFarAtomsMatchesReference) {
  for (int threads : {1, 2}) {
    // 401 atoms: the last cluster of some columns is padded; three atoms far away (evaporated),
    // two of them a pair.
    auto pos = random_config(401, 9.0, 0.9, 11);
    pos.insert(pos.end(), {500.0, -300.0, 2.0, 501.0, -300.0, 2.0, -1e4, 3.0, 4.0});
    Simulation s(pos, {}, params(threads));
    EXPECT_EQ(s.kernel(), GetParam());
    expect_matches_reference(s, pos, 0.0);
  }
}

TEST_P(Kernels, PeriodicBoxMatchesReferenceAcrossEveryFace) {
  const double L = 10.0;
  // a 3x3x3 grid (spacing 1.1 sigma) around the box corner: pairs across all faces; then
  // random atoms kept at least 0.9 sigma (minimum image) from the grid
  std::vector<double> pp;
  for (int a = 0; a < 27; ++a) {
    const int g[3] = {a % 3 - 1, (a / 3) % 3 - 1, a / 9 - 1};
    for (int d = 0; d < 3; ++d) pp.push_back(std::fmod(1.1 * g[d] + L, L));
  }
  const auto cloud = random_config(450, L, 0.9, 13, true);
  for (std::size_t k = 0; k < cloud.size(); k += 3) {
    bool ok = true;
    for (int a = 0; a < 27 && ok; ++a) {
      double r2 = 0.0;
      for (int d = 0; d < 3; ++d) {
        const double x = cloud[k + d] - pp[3 * a + d];
        r2 += std::pow(x - L * std::round(x / L), 2);
      }
      ok = r2 >= 0.81;
    }
    if (ok) pp.insert(pp.end(), cloud.begin() + k, cloud.begin() + k + 3);
  }
  for (int threads : {1, 2})
    expect_matches_reference(Simulation(pp, {}, params(threads, L)), pp, L);
}

TEST_P(Kernels, TinySystemsOfOneToSevenAtoms) {
  for (int n = 1; n <= 7; ++n) {
    const auto pos = random_config(n, 2.2, 0.95, 100 + n);
    const Brute b = brute_force(pos, 2.5, 0.0);
    Simulation s(pos, {}, params(1));
    EXPECT_NEAR(s.potential_energy(), b.e, 1e-10 * (1.0 + std::abs(b.e))) << n << " atoms";
    for (std::size_t k = 0; k < pos.size(); ++k)
      EXPECT_NEAR(s.forces()[k], b.f[k], 1e-9 * (1.0 + std::abs(b.f[k])));
  }
}

TEST_P(Kernels, CrossInteractionScalesExactlyThePairsAcrossTheSplit) {
  // E(e12) = E_same + e12 E_cross, so E(e12) = E(1) + (e12 - 1) E_cross, with E_cross from the
  // reference on the two halves.
  auto pos = random_config(300, 8.0, 0.9, 31);
  const int split = 137;  // not a multiple of 4: a cluster holds atoms of both sides
  const std::vector<double> p1(pos.begin(), pos.begin() + 3 * split),
      p2(pos.begin() + 3 * split, pos.end());
  const double e_cross =
      brute_force(pos, 2.5, 0).e - brute_force(p1, 2.5, 0).e - brute_force(p2, 2.5, 0).e;
  ASSERT_LT(e_cross, -1.0);
  MDParams p = params(1);
  p.split = split;
  p.epsilon_12 = 0.3;
  const Simulation s(pos, {}, p);
  const double e_all = brute_force(pos, 2.5, 0).e;
  EXPECT_NEAR(s.potential_energy(), e_all - 0.7 * e_cross, 1e-10 * std::abs(e_all));
  // The force on the half [0, split) from the other half scales by e12: compare the total.
  const Brute b1 = brute_force(p1, 2.5, 0), ball = brute_force(pos, 2.5, 0);
  for (int d = 0; d < 3; ++d) {
    double f_cross = 0.0, f_eng = 0.0;
    for (int i = 0; i < split; ++i) {
      f_cross += ball.f[3 * i + d] - b1.f[3 * i + d];
      f_eng += s.forces()[3 * i + d];
    }
    EXPECT_NEAR(f_eng, 0.3 * f_cross, 1e-9 * (1.0 + std::abs(f_cross)));
  }
}

TEST_P(Kernels, ListStaysExactOverManyRebuilds) {
  const double L = 9.0;
  auto pp = random_config(300, L, 1.0, 17, true);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> v(pp.size());
  for (auto& x : v) x = g(rng);
  Simulation sim(pp, v, params(2, L));
  sim.run(300);
  EXPECT_GT(sim.list_builds(), 5);
  if (GetParam() != Kernel::Atom) {
    EXPECT_GT(sim.list_prunes(), 10);  // the pruned list was exercised
  }
  const Brute bp = brute_force(sim.positions(), 2.5, L);
  EXPECT_NEAR(sim.potential_energy(), bp.e, 1e-9 * std::abs(bp.e));
  for (std::size_t k = 0; k < pp.size(); ++k)
    ASSERT_NEAR(sim.forces()[k], bp.f[k], 1e-8 * (1.0 + std::abs(bp.f[k])));
}

TEST_P(Kernels, PairVisitorGivesEveryPairWithinTheCutoffOnce) {
  const double L = 9.5;
  const auto pp = random_config(350, L, 0.9, 41, true);
  const Simulation s(pp, {}, params(2, L));
  std::multiset<std::pair<int, int>> seen;
  s.for_each_pair([&](int i, int j, const double* sh) {
    double r2 = 0.0;
    for (int d = 0; d < 3; ++d) r2 += std::pow(pp[3 * i + d] - pp[3 * j + d] - sh[d], 2);
    if (r2 < 6.25) seen.insert({std::min(i, j), std::max(i, j)});
  });
  std::multiset<std::pair<int, int>> want;
  for (int i = 0; i < 350; ++i)
    for (int j = i + 1; j < 350; ++j) {
      double r2 = 0.0;
      for (int d = 0; d < 3; ++d) {
        double x = pp[3 * i + d] - pp[3 * j + d];
        r2 += std::pow(x - L * std::round(x / L), 2);
      }
      if (r2 < 6.25) want.insert({i, j});
    }
  EXPECT_EQ(seen, want);
}

TEST_P(Kernels, BitwiseForOneThreadCountAndCloseAcrossCounts) {
  const double L = 10.0;
  auto pp = random_config(600, L, 0.95, 23, true);
  std::vector<double> v(pp.size());
  std::mt19937_64 rng(9);
  std::normal_distribution<double> g(0.0, 1.0);
  for (auto& x : v) x = g(rng);
  const auto run = [&](int threads) {
    Simulation s(pp, v, params(threads, L));
    s.run(200);
    return s.positions();
  };
  const auto a = run(2), b = run(2), c = run(1);
  EXPECT_EQ(a, b);
  double worst = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::abs(a[k] - c[k]));
  EXPECT_LT(worst, 1e-6);
}

// run(n) fuses each step's closing half kick with the next step's first and the drift with the
// list's displacement test (core.cpp kick_drift): it must give the bits of n calls of step(),
// through searches and prunes, for one thread and for two.
TEST_P(Kernels, RunGivesTheBitsOfSingleSteps) {
  const double L = 9.0;
  const auto pp = random_config(300, L, 1.0, 71, true);
  std::vector<double> v(pp.size());
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0.0, 1.5);
  for (auto& x : v) x = g(rng);
  for (const int threads : {1, 2}) {
    Simulation fused(pp, v, params(threads, L)), single(pp, v, params(threads, L));
    fused.run(150);
    for (int k = 0; k < 150; ++k) single.step(single.params().dt);
    EXPECT_GT(fused.list_builds(), 3);
    EXPECT_EQ(fused.list_builds(), single.list_builds());
    EXPECT_EQ(fused.positions(), single.positions()) << threads << " threads";
    EXPECT_EQ(fused.velocities(), single.velocities()) << threads << " threads";
    EXPECT_EQ(fused.steps_done(), 150);
  }
}

INSTANTIATE_TEST_SUITE_P(Md, Kernels, ::testing::ValuesIn(kernels_here()),
                         [](const auto& info) { return std::string(kernel_name(info.param)); });

TEST(KernelChoice, AutoIsTheWidestSimdTheCpuHasElseTheAtomList) {
  MDParams p;
  EXPECT_EQ(resolve_kernel(p), cpu_has_avx512() ? Kernel::Avx512
                               : cpu_has_avx2() ? Kernel::Avx2
                                                : Kernel::Atom);
  p.kernel = Kernel::Avx512;
  if (cpu_has_avx512()) {
    EXPECT_EQ(resolve_kernel(p), Kernel::Avx512);
  } else {
    EXPECT_THROW(resolve_kernel(p), std::invalid_argument);
  }
  p.kernel = Kernel::Cluster;
  EXPECT_EQ(resolve_kernel(p), Kernel::Cluster);
  p.kernel = Kernel::Avx2;
  if (cpu_has_avx2()) {
    EXPECT_EQ(resolve_kernel(p), Kernel::Avx2);
  } else {
    EXPECT_THROW(resolve_kernel(p), std::invalid_argument);
  }
}

TEST_P(Kernels, RefusesAPeriodicBoxShorterThanThreeListRadii) {
  const auto pos = random_config(50, 8.0, 0.9, 5, true);
  try {
    Simulation s(pos, {}, params(1, 8.0));  // < 3 (2.5 + 0.3)
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("shorter than 3 (rc + skin)"), std::string::npos)
        << e.what();
  }
}

TEST(KernelChoice, NamesRoundTripAndUnknownNamesAreRefused) {
  for (Kernel k : {Kernel::Auto, Kernel::Atom, Kernel::Cluster, Kernel::Avx2, Kernel::Avx512})
    EXPECT_EQ(parse_kernel(kernel_name(k)), k);
  try {
    parse_kernel("sse2");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("allowed: auto, atom, cluster, avx2, avx512"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace maic::md
