// The tabulated Maugis–Dugdale radius (engine/maugis_dugdale_table.hpp) against the direct solve
// of Maugis's equations (maugis_dugdale_contact_radius), which is the reference: the table must
// agree with it to better than 1e-6 relative everywhere in its range, be monotone in the load,
// and fall back to the direct solve outside its range.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "engine/contact_mechanics.hpp"
#include "engine/maugis_dugdale_table.hpp"

namespace maic::impact {
namespace {

using std::numbers::pi;

// Alumina guest (100 nm) on PMMA (100 um), Table 3.1, w from Table 3.1's surface energies.
constexpr double kW = 0.2162;
const double kReff = effective_radius(100e-9, 100e-6);
const double kK = contact_modulus_K(k_constant(345e9, 0.26), k_constant(3.3e9, 0.5));

double rel(double a, double b) {
  return std::abs(a - b) / std::abs(b);
}

struct Case {
  double lambda;
  double Pbar_lo, Pbar_hi;  // in units of pi w R_eff; the low end may sit at the pull-off
};

class MdTable : public ::testing::TestWithParam<Case> {};

TEST_P(MdTable, MatchesTheDirectSolveToOnePartPerMillion) {
  const Case c = GetParam();
  const double scale = pi * kW * kReff;
  const double Pc = maugis_dugdale_pull_off_coefficient(c.lambda);
  const double lo = std::max(c.Pbar_lo, -Pc) * scale, hi = c.Pbar_hi * scale;
  const MaugisDugdaleRadiusTable table(kW, kReff, kK, c.lambda, lo, hi);
  EXPECT_TRUE(table.converged()) << table.midpoint_error();
  EXPECT_LT(table.nodes(), 5000u);
  // Random loads, uniform in log(P - P_lo) so both ends of a wide range are sampled, plus the
  // ends themselves.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(std::log(1e-9), std::log(hi - lo));
  double worst = 0;
  std::vector<double> loads = {lo, hi};
  for (int i = 0; i < 400; ++i) loads.push_back(lo + std::exp(u(rng)));
  for (double P : loads) {
    if (P > hi) continue;
    const double direct = maugis_dugdale_contact_radius(P, kW, kReff, kK, c.lambda);
    worst = std::max(worst, rel(table.radius(P), direct));
  }
  EXPECT_LT(worst, 1e-6) << "lambda " << c.lambda;
}

TEST_P(MdTable, IsMonotoneInTheLoad) {
  const Case c = GetParam();
  const double scale = pi * kW * kReff;
  const double Pc = maugis_dugdale_pull_off_coefficient(c.lambda);
  const double lo = std::max(c.Pbar_lo, -Pc) * scale, hi = c.Pbar_hi * scale;
  const MaugisDugdaleRadiusTable table(kW, kReff, kK, c.lambda, lo, hi);
  double prev = 0;
  for (int i = 0; i <= 20000; ++i) {
    // Dense near the low end (where the curve bends most) and across the range.
    const double f = std::pow(i / 20000.0, 3);
    const double a = table.radius(lo + f * (hi - lo));
    EXPECT_GE(a, prev) << i;
    prev = a;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Lambdas, MdTable,
    ::testing::Values(Case{1.8, 0, 7e5},         // the thesis pair at mN forces (lambda ~ 1.8)
                      Case{1.8, -10, 10},        // from the pull-off, small loads
                      Case{0.1, -10, 1e3},       // DMT side of the transition
                      Case{0.3, 0, 1e6},         //
                      Case{5, -10, 1e4},         // JKR side
                      Case{50, -10, 1e5},        // deep JKR
                      Case{1, 1e3, 1.0001e3}));  // a narrow range

TEST(MdTableEdges, OutsideTheRangeIsTheDirectSolve) {
  const double lambda = 1.5, scale = pi * kW * kReff;
  const MaugisDugdaleRadiusTable table(kW, kReff, kK, lambda, 0, 100 * scale);
  for (double Pbar : {-1.0, 150.0, 1e4}) {
    const double P = Pbar * scale;
    EXPECT_DOUBLE_EQ(table.radius(P), maugis_dugdale_contact_radius(P, kW, kReff, kK, lambda));
  }
  EXPECT_THROW(table.radius(-3 * scale), std::domain_error);
}

TEST(MdTableEdges, ASingleLoadIsExact) {
  const double lambda = 2, P = 1e-3;
  const MaugisDugdaleRadiusTable table(kW, kReff, kK, lambda, P, P);
  EXPECT_EQ(table.nodes(), 1u);
  EXPECT_NEAR(table.radius(P), maugis_dugdale_contact_radius(P, kW, kReff, kK, lambda),
              1e-14 * table.radius(P));
}

TEST(MdTableEdges, PullOffAndScalesAreMaugisOnes) {
  const double lambda = 0.7;
  const MaugisDugdaleRadiusTable table(kW, kReff, kK, lambda, 0, 1e-3);
  const MaugisDugdalePullOff direct = maugis_dugdale_pull_off(kW, kReff, lambda);
  EXPECT_DOUBLE_EQ(table.pull_off().force, direct.force);
  EXPECT_DOUBLE_EQ(table.load_scale(), pi * kW * kReff);
  EXPECT_NEAR(table.radius_scale(), std::cbrt(pi * kW * kReff * kReff / kK),
              1e-15 * table.radius_scale());
}

TEST(MdTableEdges, RejectsInvalidArguments) {
  EXPECT_THROW(MaugisDugdaleRadiusTable(0, kReff, kK, 1, 0, 1), std::invalid_argument);
  EXPECT_THROW(MaugisDugdaleRadiusTable(kW, -1, kK, 1, 0, 1), std::invalid_argument);
  EXPECT_THROW(MaugisDugdaleRadiusTable(kW, kReff, 0, 1, 0, 1), std::invalid_argument);
  EXPECT_THROW(MaugisDugdaleRadiusTable(kW, kReff, kK, 1e5, 0, 1), std::invalid_argument);
  EXPECT_THROW(MaugisDugdaleRadiusTable(kW, kReff, kK, 1, 1, 0), std::invalid_argument);
  EXPECT_THROW(MaugisDugdaleRadiusTable(kW, kReff, kK, 1, 0, 1, 0), std::invalid_argument);
  // Below the pull-off: no contact exists there.
  EXPECT_THROW(MaugisDugdaleRadiusTable(kW, kReff, kK, 1, -3 * pi * kW * kReff, 1),
               std::domain_error);
}

TEST(MdTableEdges, LookupsAreMuchCheaperThanTheDirectSolve) {
  const double lambda = 1.8, scale = pi * kW * kReff;
  const MaugisDugdaleRadiusTable table(kW, kReff, kK, lambda, 0, 7e5 * scale);
  const int n = 200000;
  double sum = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < n; ++i) sum += table.radius((i + 0.5) / n * 7e5 * scale);
  const double per_lookup =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / n;
  EXPECT_GT(sum, 0);
  // Generous: the direct solve is ~1e-5 s; a lookup must stay well under a microsecond even on a
  // loaded machine or in a debug build.
  EXPECT_LT(per_lookup, 1e-6);
}

}  // namespace
}  // namespace maic::impact
