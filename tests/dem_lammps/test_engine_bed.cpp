// A settling bed on LAMMPS and on dem.device from the same placement (the same seed): chaotic,
// so compared in distribution (issue 19 part 4, on a small bed): per pair type the collision
// counts within 3 sigma of Poisson noise, and the two-sample Kolmogorov-Smirnov statistic of
// the impact speeds and peak forces below its 0.1 % critical value, 1.95 sqrt((n1 + n2) /
// (n1 n2)) (Smirnov's asymptotic table). Also on two ranks (dem_lammps.two_ranks). The larger
// run, the thesis mixture with its magnets, is scripts/dem_backends_ks.py on
// workflows/dem_lammps_mixture.yaml (docs/dem_lammps.md).
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "engine/device.hpp"

using namespace maic;

namespace {

// sup |F_a - F_b| of the two samples' empirical distributions
double ks_statistic(std::vector<double> a, std::vector<double> b) {
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  std::size_t i = 0, j = 0;
  double d = 0.0;
  while (i < a.size() && j < b.size()) {
    const double x = std::min(a[i], b[j]);
    while (i < a.size() && a[i] <= x) ++i;
    while (j < b.size() && b[j] <= x) ++j;
    d = std::max(d, std::abs(double(i) / a.size() - double(j) / b.size()));
  }
  return d;
}

using Samples = std::map<std::string, std::pair<std::vector<double>, std::vector<double>>>;

Samples by_pair(const std::vector<dem::CollisionRecord>& log) {
  Samples s;
  for (const auto& r : log) {
    s[r.pair_type].first.push_back(r.normal_velocity);
    s[r.pair_type].second.push_back(r.max_normal_force);
  }
  return s;
}

}  // namespace

TEST(LammpsBed, SettlingBedMatchesDemDeviceInDistribution) {
  dem::Params p;
  dem::Species s;
  s.name = "glass";
  s.radius = 0.5e-3;
  s.density = 2500.0;
  s.material = {1e7, 0.3, 0.6, 0.4, 0.0};
  p.species = {s};
  p.wall = s.material;
  p.model = dem::NormalModel::HertzMindlin;
  p.box_lo = Eigen::Vector3d::Zero();
  p.box_hi = {0.01, 0.01, 0.02};
  p.dt = 1e-6;
  p.skin = 1e-4;
  const long steps = 30000;  // 30 ms: the beads fall and bounce on the floor and each other
  dem_lammps::Device d(p, MPI_COMM_WORLD);
  d.insert_random({300}, 7);
  dem::System o(p);
  o.insert_random({300}, 7);
  const auto x0 = d.positions();  // the same placement on both
  for (int i = 0; i < o.size(); ++i) ASSERT_EQ(x0[i], o.position(i)) << i;
  d.run(steps);
  o.run(steps);
  const Samples a = by_pair(d.collisions()), b = by_pair(o.collisions());
  ASSERT_EQ(a.size(), 2u);  // glass-glass, glass-wall
  for (const auto& [pair, xb] : b) {
    ASSERT_TRUE(a.count(pair)) << pair;
    const auto& xa = a.at(pair);
    const double na = double(xa.first.size()), nb = double(xb.first.size());
    ASSERT_GT(std::min(na, nb), 100) << pair;
    EXPECT_LT(std::abs(na - nb), 3.0 * std::sqrt(na + nb)) << pair << ": " << na << " vs " << nb;
    const double crit = 1.95 * std::sqrt((na + nb) / (na * nb));
    EXPECT_LT(ks_statistic(xa.first, xb.first), crit) << pair << " impact speed";
    EXPECT_LT(ks_statistic(xa.second, xb.second), crit) << pair << " peak force";
  }
}
