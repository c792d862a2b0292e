// Coating time by contact-area accumulation (engine/contact_area.hpp) on the thesis's numbers
// (sec. 4.4.1, ERRATA M27, I39, I40) and the random-overlap coverage against a Monte Carlo
// deposition of discs.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "engine/contact_area.hpp"

namespace maic::coating {
namespace {

TEST(ContactAreaTime, ThesisSection441) {
  // 968 host-host collisions in 0.1 s with a total patch area of 1.288e-7 m^2 among 1000 hosts of
  // 200 um: "approximately 97.5 seconds" (the thesis rounds A_hosts to 1.256e-4 m^2).
  const double t_once = area_coating_time(1.288e-7, 0.1, 1000, 200e-6, PatchCount::kOnce);
  EXPECT_NEAR(t_once, 1.256e-4 / 1.288e-7 * 0.1, 0.1);
  EXPECT_NEAR(t_once, 97.5, 0.1);
  // Both host surfaces carry the patch: half the time (ERRATA I39: 48.8 s).
  EXPECT_NEAR(area_coating_time(1.288e-7, 0.1, 1000, 200e-6, PatchCount::kBoth), 48.8, 0.05);
}

TEST(ContactAreaTime, HertzPatchOfTheThesisMeanForce) {
  // ERRATA I40: the thesis's mean patch a = 6.5 um corresponds to F ~ 16 mN on PMMA
  // (E = 3.3 GPa, nu = 0.5, D = 200 um): a^3 = (3/8)(0.75/3.3e9) F D.
  const double F = 0.016;
  const double a = std::cbrt(3.0 / 8.0 * 0.75 / 3.3e9 * F * 200e-6);
  EXPECT_NEAR(a, 6.5e-6, 0.05e-6);
  EXPECT_NEAR(host_host_patch_area(F, 3.3e9, 0.5, 200e-6), M_PI * a * a, 1e-20);
  // Mean patch of the thesis's 968 collisions: 1.288e-7 / 968 = 1.33e-10 m^2, a = 6.5 um.
  EXPECT_NEAR(std::sqrt(1.288e-7 / 968 / M_PI), 6.5e-6, 0.05e-6);
}

TEST(ContactAreaTime, RejectsWhatWouldBeAnInfiniteOrNaNTime) {
  EXPECT_THROW(area_coating_time(0, 0.1, 1000, 200e-6, PatchCount::kBoth), std::domain_error);
  EXPECT_THROW(area_coating_time(1e-7, 0, 1000, 200e-6, PatchCount::kBoth), std::invalid_argument);
  EXPECT_THROW(area_coating_time(1e-7, 0.1, 0, 200e-6, PatchCount::kBoth), std::invalid_argument);
}

TEST(RandomOverlap, CoverageMatchesMonteCarloDeposition) {
  // Discs of radius r dropped uniformly on a periodic unit square; the covered fraction on a
  // grid against 1 - exp(-deposited area).
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  const double r = 0.01, disc = M_PI * r * r;
  const int grid = 400;
  std::vector<char> covered(grid * grid, 0);
  int discs = 0;
  for (double target : {0.5, 1.0, 2.0}) {
    while (discs * disc < target) {
      const double cx = u(rng), cy = u(rng);
      const int lo_x = static_cast<int>(std::floor((cx - r) * grid));
      const int lo_y = static_cast<int>(std::floor((cy - r) * grid));
      for (int i = lo_x; i <= lo_x + static_cast<int>(2 * r * grid) + 1; ++i)
        for (int j = lo_y; j <= lo_y + static_cast<int>(2 * r * grid) + 1; ++j) {
          const double x = (i + 0.5) / grid, y = (j + 0.5) / grid;
          if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r)
            covered[((i % grid + grid) % grid) * grid + (j % grid + grid) % grid] = 1;
        }
      ++discs;
    }
    double frac = 0;
    for (char c : covered) frac += c;
    frac /= grid * grid;
    EXPECT_NEAR(frac, random_overlap_coverage(discs * disc), 0.015) << "deposited " << target;
  }
}

TEST(RandomOverlap, TimeToCoverage) {
  EXPECT_NEAR(random_overlap_coverage(1.0), 1 - std::exp(-1.0), 1e-15);
  EXPECT_NEAR(time_to_coverage(0.95, 48.8), 48.8 * std::log(20.0), 1e-9);
  EXPECT_NEAR(random_overlap_coverage(time_to_coverage(0.9, 1.0)), 0.9, 1e-12);
  EXPECT_THROW(time_to_coverage(1.0, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace maic::coating
