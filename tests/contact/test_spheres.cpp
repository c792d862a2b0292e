// Contact theories (maic/contact/spheres.hpp). Expected values come from limits between theories,
// from the load-radius laws and energies of the original papers written out here, from hand
// evaluation, or from the numbers printed in the thesis/ERRATA, never from the code under test.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "maic/contact/elastic.hpp"
#include "maic/contact/spheres.hpp"

namespace maic::contact {
namespace {

using std::numbers::pi;

// Table 3.1 and ch. 3 / sec. 4.4.1 inputs.
constexpr double kEpmma = 3.3e9, kNuPmma = 0.5, kEalumina = 345e9, kNuAlumina = 0.26;
constexpr double kKthesis = 8.6771e9;  // Pa, printed K (from the (1 - nu) k: ERRATA M1)
constexpr double kWdelta = 0.2162;     // J/m^2, Table 3.1 Owens-Wendt (ch. 3)
constexpr double kWthesis = 0.5195;    // J/m^2, sec. 4.4.1's w_A (ERRATA I35)
constexpr double kFmean = 0.01617;     // N, mean host-host force behind the coating time
const double kRc = effective_radius(100e-9, 100e-6);  // 99.9 nm, thesis R_C

// A generic adhesive contact for the law-checking tests.
constexpr double kW = 0.2, kR = 1e-6, kK = 1e10;

double rel(double a, double b) {
  return std::abs(a - b) / std::abs(b);
}

// --- Hertz ----------------------------------------------------------------------------------

TEST(EngineContact, HertzEq442HostHostMatchesErrata) {
  // ERRATA §4 table: PMMA host-host, D = 200 µm.
  const double F[] = {1e-3, 1e-2, 5e-2}, a[] = {2.574e-6, 5.545e-6, 9.481e-6};
  const double delta[] = {1.325e-7, 6.148e-7, 1.798e-6}, half_digit[] = {5e-11, 5e-11, 5e-10};
  const double R_eff = effective_radius(100e-6, 100e-6);
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE(F[i]);
    const double ai = hertz_contact_radius_identical_spheres(F[i], kEpmma, kNuPmma, 200e-6);
    EXPECT_NEAR(ai, a[i], 0.0005e-6);
    EXPECT_NEAR(hertz_overlap(ai, R_eff), delta[i], half_digit[i]);
  }
}

TEST(EngineContact, HertzEq442IsTheTwoBodyFormForIdenticalSpheres) {
  for (double nu : {0.0, 0.26, 0.35, 0.5}) {
    for (double D : {2e-7, 2e-4}) {
      SCOPED_TRACE(nu);
      const double k = k_constant(kEpmma, nu);
      const double K = contact_modulus_K(k, k);
      const double R_eff = effective_radius(D / 2, D / 2);
      const double a = hertz_contact_radius_identical_spheres(1e-3, kEpmma, nu, D);
      EXPECT_NEAR(hertz_contact_radius(1e-3, R_eff, K), a, 1e-13 * a);
    }
  }
}

TEST(EngineContact, HertzOverlapIsThesisEq443) {
  // Eq 4.43, alpha = 3 pi theta F/(4a) with theta = k1 + k2, at the Hertz radius.
  const double k1 = k_constant(kEalumina, kNuAlumina), k2 = k_constant(kEpmma, kNuPmma);
  const double K = contact_modulus_K(k1, k2);
  for (double F : {1e-9, 1e-6, 1e-3}) {
    const double a = hertz_contact_radius(F, kRc, K);
    const double alpha = 3 * pi * (k1 + k2) * F / (4 * a);
    EXPECT_NEAR(hertz_overlap(a, kRc), alpha, 1e-12 * alpha);
  }
}

TEST(EngineContact, HertzPowerLaws) {
  const double a = hertz_contact_radius(1e-3, kR, kK);
  EXPECT_NEAR(hertz_contact_radius(8e-3, kR, kK), 2 * a, 1e-14 * a);       // a ∝ P^{1/3}
  EXPECT_NEAR(hertz_contact_radius(1e-3, 27 * kR, kK), 3 * a, 1e-14 * a);  // a ∝ R^{1/3}
  EXPECT_NEAR(hertz_contact_radius(1e-3, kR, 8 * kK), a / 2, 1e-14 * a);   // a ∝ K^{-1/3}
  EXPECT_EQ(hertz_contact_radius(0, kR, kK), 0.0);
  EXPECT_THROW(hertz_contact_radius(-1e-9, kR, kK), std::domain_error);
}

// --- DMT and JKR ----------------------------------------------------------------------------

TEST(EngineContact, DmtAndJkrWithoutAdhesionAreHertz) {
  for (double P : {0.0, 1e-9, 1e-5, 1.0}) {
    const double h = hertz_contact_radius(P, kR, kK);
    EXPECT_NEAR(dmt_contact_radius(P, 0, kR, kK), h, 1e-14 * h);
    EXPECT_NEAR(jkr_contact_radius(P, 0, kR, kK), h, 1e-14 * h);
  }
}

TEST(EngineContact, DmtIsHertzUnderLoadPlusAdhesion) {
  const double Pc = 2 * pi * kW * kR;  // DMT 1975
  for (double P : {-Pc, -0.5 * Pc, 0.0, 3 * Pc}) {
    const double expected = std::cbrt(kR * (P + Pc) / kK);
    EXPECT_NEAR(dmt_contact_radius(P, kW, kR, kK), expected, 1e-14 * kR);
  }
  EXPECT_EQ(dmt_contact_radius(-Pc, kW, kR, kK), 0.0);
  EXPECT_THROW(dmt_contact_radius(-1.001 * Pc, kW, kR, kK), std::domain_error);
}

TEST(EngineContact, JkrSatisfiesItsLoadRadiusLaw) {
  // JKR 1971 inverted: P = K a^3/R - sqrt(6 pi w K a^3).
  const double Pc = 1.5 * pi * kW * kR;
  for (double f : {-1.0, -0.9, -0.3, 0.0, 0.5, 2.0, 10.0, 1e4}) {
    SCOPED_TRACE(f);
    const double P = f * Pc;
    const double a = jkr_contact_radius(P, kW, kR, kK);
    const double law = kK * a * a * a / kR - std::sqrt(6 * pi * kW * kK * a * a * a);
    EXPECT_NEAR(law, P, 1e-10 * (std::abs(P) + Pc));
  }
}

// Load-controlled JKR total energy in terms of a (JKR 1971: elastic energy, potential energy of
// the load, surface energy; cf. ERRATA M22): U = K a^5/(15 R^2) - P^2/(3 K a) - P a^2/(3 R)
// - pi w a^2. Equilibrium is dU/da = 0, stability d2U/da2 > 0.
double jkr_energy(double a, double P, double w, double R, double K) {
  return K * std::pow(a, 5) / (15 * R * R) - P * P / (3 * K * a) - P * a * a / (3 * R) -
         pi * w * a * a;
}

TEST(EngineContact, JkrRadiusIsAStableEnergyMinimum) {
  const double Pc = 1.5 * pi * kW * kR;
  for (double f : {-0.8, 0.0, 1.0, 20.0}) {
    SCOPED_TRACE(f);
    const double P = f * Pc;
    const double a = jkr_contact_radius(P, kW, kR, kK), h = 1e-5 * a;
    const double dU =
        (jkr_energy(a + h, P, kW, kR, kK) - jkr_energy(a - h, P, kW, kR, kK)) / (2 * h);
    EXPECT_LT(std::abs(dU), 1e-7 * 2 * pi * kW * a);  // against the surface-energy slope
    const double U = jkr_energy(a, P, kW, kR, kK);
    EXPECT_GT(jkr_energy(1.01 * a, P, kW, kR, kK), U);
    EXPECT_GT(jkr_energy(0.99 * a, P, kW, kR, kK), U);
  }
}

TEST(EngineContact, JkrZeroLoadAndPullOffRadii) {
  const double a0 = std::cbrt(6 * pi * kW * kR * kR / kK);  // JKR 1971, thesis eq 2.6
  EXPECT_NEAR(jkr_contact_radius_zero_load(kW, kR, kK), a0, 1e-14 * a0);
  EXPECT_NEAR(jkr_contact_radius(0, kW, kR, kK), a0, 1e-14 * a0);
  // At P = -1.5 pi w R the square root vanishes: a_c^3 = (R/K) 1.5 pi w R = a0^3/4.
  const double ac = jkr_contact_radius(-1.5 * pi * kW * kR, kW, kR, kK);
  EXPECT_NEAR(std::pow(ac / a0, 3), 0.25, 1e-12);
  EXPECT_NEAR(jkr_contact_radius(-jkr_pull_off(kW, kR), kW, kR, kK), ac, 1e-12 * ac);
}

TEST(EngineContact, JkrBelowPullOffThrowsWithAMessage) {
  const double P = -1.01 * 1.5 * pi * kW * kR;
  try {
    jkr_contact_radius(P, kW, kR, kK);
    FAIL() << "no domain_error below the JKR pull-off";
  } catch (const std::domain_error& e) {
    EXPECT_NE(std::string(e.what()).find("below the separation load"), std::string::npos);
  }
}

TEST(EngineContact, RadiiGrowWithLoad) {
  const double Pc = jkr_pull_off(kW, kR);
  const double H = hardness_from_yield(70e6);
  double jkr = 0, dmt = 0, mp = 0, md = 0;
  for (double f = -1.0; f <= 10.0; f += 0.25) {
    SCOPED_TRACE(f);
    const double P = f * Pc;
    const double j = jkr_contact_radius(P, kW, kR, kK), d = dmt_contact_radius(P, kW, kR, kK);
    const double m = maugis_pollock_contact_radius(P, kW, kR, H);
    const double g = maugis_dugdale_contact_radius(P, kW, kR, kK, 3.0);
    EXPECT_GT(j, jkr);
    EXPECT_GT(d, dmt);
    EXPECT_GT(m, mp);
    EXPECT_GT(g, md);
    jkr = j;
    dmt = d;
    mp = m;
    md = g;
  }
}

TEST(EngineContact, SeparationForcesMatchErrata) {
  // ERRATA §4, R = R_C = 99.9 nm. DMT/JKR = 4/3 whatever w.
  EXPECT_NEAR(jkr_pull_off(kWdelta, kRc), 1.0178e-7, 0.00005e-7);
  EXPECT_NEAR(dmt_pull_off(kWdelta, kRc), 1.3571e-7, 0.00005e-7);
  EXPECT_NEAR(jkr_pull_off(kWthesis, kRc), 2.4456e-7, 0.00005e-7);
  EXPECT_NEAR(dmt_pull_off(kWthesis, kRc), 3.2609e-7, 0.00005e-7);
  EXPECT_NEAR(dmt_pull_off(kW, kR) / jkr_pull_off(kW, kR), 4.0 / 3.0, 1e-15);
}

TEST(EngineContact, GuestContactAtMeanHostForceMatchesErrata) {
  // ERRATA §4: F = 0.01617 N on the guest, printed K, R_C. Outside small strain (a > R_guest,
  // ERRATA I41), but the arithmetic must agree.
  const double a_h = hertz_contact_radius(kFmean, kRc, kKthesis);
  EXPECT_NEAR(a_h, 5.710e-7, 0.0005e-7);
  EXPECT_NEAR(dmt_contact_radius(kFmean, kWdelta, kRc, kKthesis), 5.710e-7, 0.0005e-7);
  EXPECT_NEAR(hertz_overlap(a_h, kRc), 3.264e-6, 0.0005e-6);
  EXPECT_NEAR(jkr_contact_radius(kFmean, kWdelta, kRc, kKthesis), 5.720e-7, 0.0005e-7);
  EXPECT_NEAR(jkr_contact_radius(kFmean, kWthesis, kRc, kKthesis), 5.725e-7, 0.0005e-7);
  // Maugis-Pollock with the thesis's alumina Y = 70 MPa (H = 210 MPa), both w.
  const double H = hardness_from_yield(70e6);
  EXPECT_DOUBLE_EQ(H, 210e6);
  EXPECT_NEAR(maugis_pollock_contact_radius(kFmean, kWdelta, kRc, H), 4.951e-6, 0.0005e-6);
  EXPECT_NEAR(maugis_pollock_contact_radius(kFmean, kWthesis, kRc, H), 4.951e-6, 0.0005e-6);
}

// --- Maugis-Pollock -------------------------------------------------------------------------

TEST(EngineContact, MaugisPollockIsThesisEq445AndScalesAsRootR) {
  const double Y = 15e6, H = hardness_from_yield(Y);
  for (double P : {0.0, 1e-8, 1e-3}) {
    const double eq445 = std::sqrt((P + 2 * pi * kW * kR) / (3 * pi * Y));  // as printed
    EXPECT_NEAR(maugis_pollock_contact_radius(P, kW, kR, H), eq445, 1e-14 * kR);
  }
  // Zero load: pi a^2 H = 2 pi w R, a ∝ R^{1/2} (not JKR's R^{2/3}).
  const double a1 = maugis_pollock_contact_radius(0, kW, kR, H);
  EXPECT_NEAR(maugis_pollock_contact_radius(0, kW, 4 * kR, H), 2 * a1, 1e-14 * a1);
  EXPECT_NEAR(a1 * a1 * pi * H, 2 * pi * kW * kR, 1e-14 * 2 * pi * kW * kR);
  EXPECT_EQ(maugis_pollock_contact_radius(-2 * pi * kW * kR, kW, kR, H), 0.0);
  EXPECT_THROW(maugis_pollock_contact_radius(-2.01 * pi * kW * kR, kW, kR, H), std::domain_error);
  // The softer yielding body (PMMA) gives the larger plastic contact (ERRATA I36).
  EXPECT_GT(maugis_pollock_contact_radius(kFmean, kWdelta, kRc, hardness_from_yield(15e6)),
            maugis_pollock_contact_radius(kFmean, kWdelta, kRc, hardness_from_yield(70e6)));
}

// --- Tabor and Maugis parameters, regime map ------------------------------------------------

TEST(EngineContact, TaborParameterByHand) {
  // R w^2/(E*^2 z0^3) = 1e-6 * 1e-2 / (1e18 * 1e-27) = 10.
  EXPECT_NEAR(tabor_parameter(0.1, 1e-6, 1e9, 1e-9), std::cbrt(10.0), 1e-14);
}

TEST(EngineContact, MaugisOverTaborRatio) {
  // lambda = 2 sigma0 (R/(pi w K^2))^{1/3}, K = 4E*/3, sigma0 = w/h:
  // lambda/mu = (2 z0/h) (9/(16 pi))^{1/3}. For the Lennard-Jones peak stress, h/z0 = 9 sqrt3/16
  // and the ratio is Johnson & Greenwood's 1.1570; h = 0.97 z0 exactly gives 1.1621.
  const double E_star = reduced_modulus(kEalumina, kNuAlumina, kEpmma, kNuPmma);
  const double K =
      contact_modulus_K(k_constant(kEalumina, kNuAlumina), k_constant(kEpmma, kNuPmma));
  ASSERT_NEAR(K, 4 * E_star / 3, 1e-12 * K);
  for (double z0 : {1.65e-10, 4e-10}) {
    for (double R : {1e-8, kRc, 1e-4}) {
      const double mu = tabor_parameter(kWdelta, R, E_star, z0);
      const double lam = maugis_parameter(dugdale_stress(kWdelta, z0), kWdelta, R, K);
      EXPECT_NEAR(lam / mu, 1.1570, 5e-5);
      EXPECT_NEAR(maugis_parameter_from_tabor(mu), lam, 1e-12 * lam);
      const double lam97 = maugis_parameter(kWdelta / (0.97 * z0), kWdelta, R, K);
      EXPECT_NEAR(lam97 / mu, 2 / 0.97 * std::cbrt(9 / (16 * pi)), 1e-12);
    }
  }
  EXPECT_NEAR(dugdale_stress(1, 1) * 0.97, 1.0, 0.01);  // h ≈ 0.97 z0 (Maugis 1992)
}

TEST(EngineContact, AdhesionRegimeMap) {
  EXPECT_EQ(classify_adhesion_regime(0.05), AdhesionRegime::kDMT);
  EXPECT_EQ(classify_adhesion_regime(0.1), AdhesionRegime::kMaugisDugdale);
  EXPECT_EQ(classify_adhesion_regime(1.0), AdhesionRegime::kMaugisDugdale);
  EXPECT_EQ(classify_adhesion_regime(5.0), AdhesionRegime::kMaugisDugdale);
  EXPECT_EQ(classify_adhesion_regime(5.01), AdhesionRegime::kJKR);
  EXPECT_EQ(adhesion_regime_name(AdhesionRegime::kDMT), "DMT");
  EXPECT_EQ(adhesion_regime_name(AdhesionRegime::kJKR), "JKR");
  EXPECT_EQ(adhesion_regime_name(AdhesionRegime::kMaugisDugdale), "Maugis-Dugdale (transition)");
}

TEST(EngineContact, ThesisGuestContactIsInTheTransitionRegime) {
  // Alumina guest on PMMA, w = 0.2162, R_C: by hand E* = 4.348e9 Pa, mu = 1.57 at z0 = 4 Å and
  // 3.80 at 1.65 Å. Neither DMT nor JKR, which the thesis applies, is strictly valid.
  const double E_star = reduced_modulus(kEalumina, kNuAlumina, kEpmma, kNuPmma);
  EXPECT_NEAR(E_star, 4.348e9, 0.001e9);
  const double mu4 = tabor_parameter(kWdelta, kRc, E_star, 4e-10);
  EXPECT_NEAR(mu4, 1.57, 0.01);
  EXPECT_NEAR(tabor_parameter(kWdelta, kRc, E_star, 1.65e-10), 3.80, 0.01);
  EXPECT_EQ(classify_adhesion_regime(mu4), AdhesionRegime::kMaugisDugdale);
}

// --- Maugis-Dugdale -------------------------------------------------------------------------

// Maugis 1992 eqs (1) and (2) written out in m, as in the header.
double md_eq1(double A, double m, double lam) {
  const double s = std::sqrt(m * m - 1), t = std::atan(s);
  return lam * A * A / 2 * (s + (m * m - 2) * t) + 4 * lam * lam * A / 3 * (s * t - m + 1);
}
double md_eq2(double A, double m, double lam) {
  const double s = std::sqrt(m * m - 1);
  return A * A * A - lam * A * A * (s + m * m * std::atan(s));
}

TEST(EngineContact, MaugisDugdaleSolvesMaugisEquations) {
  for (double lam : {0.05, 0.3, 1.0, 3.0, 30.0}) {
    for (double A : {0.2, 0.8, 1.5, 4.0}) {
      SCOPED_TRACE(lam);
      SCOPED_TRACE(A);
      const double m = maugis_dugdale_m(A, lam);
      EXPECT_GT(m, 1.0);
      EXPECT_NEAR(md_eq1(A, m, lam), 1.0, 1e-9);
      EXPECT_NEAR(maugis_dugdale_load_coefficient(A, lam), md_eq2(A, m, lam),
                  1e-8 * (1 + A * A * A));
    }
  }
}

TEST(EngineContact, MaugisDugdaleRadiusInvertsTheLoad) {
  // Two independent paths: radius_coefficient traces the curve by m, load_coefficient solves
  // eq (1) for m at the given A.
  for (double lam : {0.01, 0.2, 1.0, 10.0, 300.0}) {
    const double Pc = maugis_dugdale_pull_off_coefficient(lam);
    for (double Pbar : {-0.99 * Pc, -0.5, 0.0, 1.0, 100.0, 1e6}) {
      if (Pbar < -Pc) continue;
      SCOPED_TRACE(lam);
      SCOPED_TRACE(Pbar);
      const double A = maugis_dugdale_radius_coefficient(Pbar, lam);
      EXPECT_NEAR(maugis_dugdale_load_coefficient(A, lam), Pbar, 1e-8 * (1 + std::abs(Pbar)));
    }
  }
}

TEST(EngineContact, MaugisDugdalePullOffLimits) {
  // JKR (lambda -> infinity): 1.5, with A_c^3 = 1.5 (a_c^3 = 1.5 pi w R^2/K).
  for (double lam : {5.0, 10.0, 1e2, 1e4}) {
    SCOPED_TRACE(lam);
    const auto p = maugis_dugdale_pull_off(kW, kR, lam);
    EXPECT_LT(rel(p.coefficient, 1.5), 0.01);
    EXPECT_GE(p.coefficient, 1.5);
    EXPECT_LT(rel(p.A, std::cbrt(1.5)), 0.02);
    EXPECT_NEAR(p.force, p.coefficient * pi * kW * kR, 1e-14 * p.force);
  }
  EXPECT_LT(rel(maugis_dugdale_pull_off_coefficient(1e4), 1.5), 1e-4);
  // DMT (lambda -> 0): 2, contact shrinking to a point.
  const double dmt[][2] = {{0.05, 0.01}, {0.01, 0.002}, {1e-4, 1e-4}};
  for (const auto& [lam, tol] : dmt) {
    SCOPED_TRACE(lam);
    const auto p = maugis_dugdale_pull_off(kW, kR, lam);
    EXPECT_LT(rel(p.coefficient, 2.0), tol);
    EXPECT_LE(p.coefficient, 2.0);
    EXPECT_LT(p.A, 3 * lam);
  }
}

TEST(EngineContact, MaugisDugdalePullOffIsMonotonicBetweenLimits) {
  double prev = 2.0;
  for (double lam = 1e-3; lam <= 1e3; lam *= 1.5) {
    SCOPED_TRACE(lam);
    const double c = maugis_dugdale_pull_off_coefficient(lam);
    EXPECT_LT(c, prev);
    EXPECT_GT(c, 1.5);
    prev = c;
  }
}

TEST(EngineContact, MaugisDugdalePullOffMatchesPietrementTroyonFit) {
  // Fit of the MD pull-off (Pietrement & Troyon 2000, J. Colloid Interface Sci. 226:166),
  // good to ~1-2%: 7/4 - (1/4)(4.04 lambda^1.4 - 1)/(4.04 lambda^1.4 + 1). (Written with
  // lambda^{1/4} it would give 1.72 at lambda = 0.01 and 1.57 at lambda = 5, contradicting
  // both limits.)
  auto fit = [](double lam) {
    const double x = 4.04 * std::pow(lam, 1.4);
    return 1.75 - 0.25 * (x - 1) / (x + 1);
  };
  for (double lam : {0.01, 0.03, 0.1, 0.3, 1.0, 3.0, 10.0, 100.0}) {
    SCOPED_TRACE(lam);
    EXPECT_LT(rel(maugis_dugdale_pull_off_coefficient(lam), fit(lam)), 0.02);
  }
  EXPECT_NEAR(maugis_dugdale_pull_off_coefficient(1.0), 1.60, 0.01);
}

TEST(EngineContact, MaugisDugdaleContactRadiusLimits) {
  const double unit = pi * kW * kR;  // Pbar = P/unit
  for (double Pbar : {-1.0, 0.0, 1.0, 10.0}) {
    SCOPED_TRACE(Pbar);
    const double jkr = jkr_contact_radius(Pbar * unit, kW, kR, kK);
    EXPECT_LT(rel(maugis_dugdale_contact_radius(Pbar * unit, kW, kR, kK, 10.0), jkr), 0.01);
  }
  for (double Pbar : {0.0, 1.0, 10.0}) {
    SCOPED_TRACE(Pbar);
    const double dmt = dmt_contact_radius(Pbar * unit, kW, kR, kK);
    EXPECT_LT(rel(maugis_dugdale_contact_radius(Pbar * unit, kW, kR, kK, 0.01), dmt), 0.01);
  }
  // Far above the adhesive loads every theory is Hertz.
  const double P = 1e5 * unit, hertz = hertz_contact_radius(P, kR, kK);
  EXPECT_LT(rel(maugis_dugdale_contact_radius(P, kW, kR, kK, 1.0), hertz), 0.01);
  EXPECT_NEAR(maugis_dugdale_contact_radius(P, 0, kR, kK, 1.0), hertz, 1e-14 * hertz);
}

TEST(EngineContact, MaugisDugdaleAtAndBelowPullOff) {
  const double lam = 1.0;
  const auto p = maugis_dugdale_pull_off(kW, kR, lam);
  const double a_c = maugis_dugdale_contact_radius(-p.force, kW, kR, kK, lam);
  // Pbar is quadratic in A at its minimum, so A_c is only determined to ~sqrt(eps).
  EXPECT_NEAR(a_c, p.A * std::cbrt(pi * kW * kR * kR / kK), 1e-6 * a_c);
  EXPECT_THROW(maugis_dugdale_contact_radius(-1.001 * p.force, kW, kR, kK, lam), std::domain_error);
  // Between JKR's and DMT's separation forces.
  EXPECT_GT(p.force, jkr_pull_off(kW, kR));
  EXPECT_LT(p.force, dmt_pull_off(kW, kR));
  EXPECT_THROW(maugis_dugdale_pull_off_coefficient(0), std::invalid_argument);
  EXPECT_THROW(maugis_dugdale_pull_off_coefficient(1e5), std::invalid_argument);
}

// --- Dimensional sanity ---------------------------------------------------------------------

TEST(EngineContact, ScalesWithLengthAtFixedStress) {
  // Scale every length by s with stresses (K, H, sigma0) fixed: w (J/m^2) goes as s, loads as
  // s^2. Radii must go as s, separation forces as s^2, mu and lambda stay put.
  const double P = 0.7 * pi * kW * kR, H = 2e8, E_star = 0.75 * kK, z0 = 4e-10, sigma0 = 3e8;
  const double lam = maugis_parameter(sigma0, kW, kR, kK);
  for (double s : {1e-2, 3.0, 1e3}) {
    SCOPED_TRACE(s);
    const double Ps = s * s * P, ws = s * kW, Rs = s * kR;
    auto same = [s](double scaled, double base, int power) {
      const double want = std::pow(s, power) * base;
      EXPECT_NEAR(scaled, want, 1e-12 * std::abs(want));
    };
    same(hertz_contact_radius(Ps, Rs, kK), hertz_contact_radius(P, kR, kK), 1);
    same(dmt_contact_radius(Ps, ws, Rs, kK), dmt_contact_radius(P, kW, kR, kK), 1);
    same(jkr_contact_radius(Ps, ws, Rs, kK), jkr_contact_radius(P, kW, kR, kK), 1);
    same(jkr_contact_radius_zero_load(ws, Rs, kK), jkr_contact_radius_zero_load(kW, kR, kK), 1);
    same(maugis_pollock_contact_radius(Ps, ws, Rs, H), maugis_pollock_contact_radius(P, kW, kR, H),
         1);
    same(maugis_parameter(sigma0, ws, Rs, kK), lam, 0);
    same(tabor_parameter(ws, Rs, E_star, s * z0), tabor_parameter(kW, kR, E_star, z0), 0);
    same(maugis_dugdale_contact_radius(Ps, ws, Rs, kK, lam),
         maugis_dugdale_contact_radius(P, kW, kR, kK, lam), 1);
    same(jkr_pull_off(ws, Rs), jkr_pull_off(kW, kR), 2);
    same(dmt_pull_off(ws, Rs), dmt_pull_off(kW, kR), 2);
    same(maugis_dugdale_pull_off(ws, Rs, lam).force, maugis_dugdale_pull_off(kW, kR, lam).force, 2);
    same(hertz_overlap(s * 1e-7, Rs), hertz_overlap(1e-7, kR), 1);
  }
}

TEST(EngineContact, RejectsUnphysicalParameters) {
  EXPECT_THROW(jkr_contact_radius(0, -0.1, kR, kK), std::invalid_argument);
  EXPECT_THROW(dmt_contact_radius(0, kW, 0, kK), std::invalid_argument);
  EXPECT_THROW(hertz_contact_radius(1, kR, -1), std::invalid_argument);
  EXPECT_THROW(jkr_contact_radius(1, kW, kFlat, kK), std::invalid_argument);
  EXPECT_THROW(hardness_from_yield(0), std::invalid_argument);
  EXPECT_THROW(tabor_parameter(0, kR, kK, 4e-10), std::invalid_argument);
}

}  // namespace
}  // namespace maic::contact
