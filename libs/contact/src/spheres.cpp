#include "maic/contact/spheres.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>

namespace maic::contact {
namespace {

using std::numbers::pi;

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(what);
}

void require_contact(double w, double R_eff, double K) {
  require(w >= 0 && std::isfinite(w), "contact: work of adhesion w must be >= 0 and finite");
  require(R_eff > 0 && std::isfinite(R_eff), "contact: R_eff must be positive and finite");
  require(K > 0 && std::isfinite(K), "contact: K must be positive and finite");
}

// A load a few ulps below a pull-off still counts as the pull-off, so that a caller's
// -1.5*pi*w*R evaluated in another order is not rejected.
bool below(double P, double limit) {
  return P < limit - 1e-12 * std::abs(limit);
}

[[noreturn]] void load_out_of_range(const char* where, double P, double limit) {
  char msg[200];
  std::snprintf(msg, sizeof msg, "%s: load %.6g N is below the separation load %.6g N", where, P,
                limit);
  throw std::domain_error(msg);
}

// --- Maugis–Dugdale internals --------------------------------------------------------------
// Everything is written in s = sqrt(m^2 - 1) rather than m: near m = 1 (large A, Hertz-like)
// the bracket [s + (m^2-2) atan s] is a difference of nearly equal terms.

double s_minus_atan(double s) {
  if (s >= 0.1) return s - std::atan(s);
  double term = s * s * s, sum = 0;  // s^3/3 - s^5/5 + ...; 10 terms reach 1e-21 relative
  for (int k = 1; k <= 10; ++k, term *= -s * s) sum += term / (2 * k + 1);
  return sum;
}

struct MdTerms {
  double m, atan_s;
  double f1;  // s + (m^2 - 2) atan s
  double f2;  // s atan s - m + 1
};

MdTerms md_terms(double s) {
  const double m = std::sqrt(1 + s * s), t = std::atan(s);
  return {m, t, s * s * t + s_minus_atan(s), s * t - s * s / (1 + m)};
}

double md_eq1(double s, double A, double lambda) {
  const MdTerms T = md_terms(s);
  return 0.5 * lambda * A * A * T.f1 + (4.0 / 3.0) * lambda * lambda * A * T.f2 - 1;
}

double md_load(double s, double A, double lambda) {
  const MdTerms T = md_terms(s);
  return A * A * A - lambda * A * A * (s + T.m * T.m * T.atan_s);
}

struct MdPoint {
  double s, A, Pbar;
};

// At fixed m, eq (1) is a quadratic in A with one positive root, so the curve Pbar(A) is
// traced exactly by s; A(s) decreases from infinity (s -> 0) to 0 (s -> infinity).
MdPoint md_point(double s, double lambda) {
  const MdTerms T = md_terms(s);
  const double alpha = 0.5 * lambda * T.f1, beta = (4.0 / 3.0) * lambda * lambda * T.f2;
  const double A = 2 / (beta + std::sqrt(beta * beta + 4 * alpha));
  return {s, A, md_load(s, A, lambda)};
}

void require_lambda(double lambda) {
  require(lambda >= 1e-4 && lambda <= 1e4, "Maugis-Dugdale: lambda must be in [1e-4, 1e4]");
}

// Separation: the first minimum of Pbar met coming from large A. It lies at lambda*s ~ 1 (JKR)
// to ~0.54 lambda^{-1/2} (DMT), so a log scan over [1e-2, 1e3]/lambda brackets it; golden
// section then refines ln s.
MdPoint md_separation(double lambda) {
  require_lambda(lambda);
  const int n = 500;
  const double u0 = std::log(1e-2 / lambda), du = std::log(1e5) / n;
  auto P = [lambda](double u) { return md_point(std::exp(u), lambda).Pbar; };
  double prev = P(u0), cur = P(u0 + du);
  int i = 1;
  for (; i < n; ++i) {
    const double next = P(u0 + (i + 1) * du);
    if (cur <= prev && cur <= next) break;
    prev = cur;
    cur = next;
  }
  if (i == n) throw std::runtime_error("Maugis-Dugdale: no pull-off minimum in the scan");
  const double g = (std::sqrt(5.0) - 1) / 2;
  double a = u0 + (i - 1) * du, b = u0 + (i + 1) * du;
  double x1 = b - g * (b - a), x2 = a + g * (b - a), p1 = P(x1), p2 = P(x2);
  while (b - a > 1e-10) {
    if (p1 < p2) {
      b = x2;
      x2 = x1;
      p2 = p1;
      x1 = b - g * (b - a);
      p1 = P(x1);
    } else {
      a = x1;
      x1 = x2;
      p1 = p2;
      x2 = a + g * (b - a);
      p2 = P(x2);
    }
  }
  return md_point(std::exp(0.5 * (a + b)), lambda);
}

// s solving eq (1) at a given A: eq (1) minus 1 rises from -1 at s = 0, so bracket by doubling
// and halving, then bisect ln s.
double md_s_at(double A, double lambda) {
  require_lambda(lambda);
  require(A > 0 && std::isfinite(A), "Maugis-Dugdale: A must be positive and finite");
  double lo = 1, hi = 1;
  while (md_eq1(hi, A, lambda) < 0) hi *= 2;
  while (md_eq1(lo, A, lambda) >= 0) lo *= 0.5;
  for (int k = 0; k < 200 && hi > lo * (1 + 4e-16); ++k) {
    const double mid = std::sqrt(lo * hi);
    (md_eq1(mid, A, lambda) < 0 ? lo : hi) = mid;
  }
  return std::sqrt(lo * hi);
}

}  // namespace

// --- Hertz ----------------------------------------------------------------------------------

double hertz_contact_radius(double P, double R_eff, double K) {
  require_contact(0, R_eff, K);
  if (P < 0) load_out_of_range("hertz_contact_radius", P, 0);
  return std::cbrt(P * R_eff / K);
}

double hertz_contact_radius_identical_spheres(double F, double E, double nu, double D) {
  require(E > 0 && D > 0 && nu > -1 && nu <= 0.5, "hertz (eq 4.42): need E, D > 0, -1 < nu <= 0.5");
  if (F < 0) load_out_of_range("hertz_contact_radius_identical_spheres", F, 0);
  return std::cbrt(3.0 / 8.0 * (1 - nu * nu) / E * F * D);
}

double hertz_overlap(double a, double R_eff) {
  require(a >= 0 && R_eff > 0, "hertz_overlap: need a >= 0, R_eff > 0");
  return a * a / R_eff;
}

// --- DMT and JKR ----------------------------------------------------------------------------

double dmt_pull_off(double w, double R_eff) {
  return 2 * pi * w * R_eff;
}

double jkr_pull_off(double w, double R_eff) {
  return 1.5 * pi * w * R_eff;
}

double dmt_contact_radius(double P, double w, double R_eff, double K) {
  require_contact(w, R_eff, K);
  const double Pc = dmt_pull_off(w, R_eff);
  if (below(P, -Pc)) load_out_of_range("dmt_contact_radius", P, -Pc);
  return std::cbrt(R_eff * std::max(P + Pc, 0.0) / K);
}

double jkr_contact_radius(double P, double w, double R_eff, double K) {
  require_contact(w, R_eff, K);
  const double Pc = jkr_pull_off(w, R_eff);
  if (below(P, -Pc)) load_out_of_range("jkr_contact_radius", P, -Pc);
  // 3 pi w R = 2 Pc and 6 pi w R P + (3 pi w R)^2 = 4 Pc (P + Pc), which is exactly 0 at
  // separation instead of a rounding-error difference.
  const double excess = std::max(P + Pc, 0.0);
  return std::cbrt(R_eff / K * (P + 2 * Pc + 2 * std::sqrt(Pc * excess)));
}

double jkr_contact_radius_zero_load(double w, double R_eff, double K) {
  require_contact(w, R_eff, K);
  return std::cbrt(6 * pi * w * R_eff * R_eff / K);
}

// --- Fully plastic contact ------------------------------------------------------------------

double hardness_from_yield(double Y) {
  require(Y > 0, "hardness_from_yield: Y must be positive");
  return 3 * Y;
}

double maugis_pollock_contact_radius(double P, double w, double R_eff, double H) {
  require_contact(w, R_eff, 1);
  require(H > 0 && std::isfinite(H), "maugis_pollock_contact_radius: H must be positive");
  const double Pc = dmt_pull_off(w, R_eff);
  if (below(P, -Pc)) load_out_of_range("maugis_pollock_contact_radius", P, -Pc);
  return std::sqrt(std::max(P + Pc, 0.0) / (pi * H));
}

// --- Elastic-adhesive transition ------------------------------------------------------------

double tabor_parameter(double w, double R_eff, double E_star, double z0) {
  require(w > 0 && R_eff > 0 && E_star > 0 && z0 > 0, "tabor_parameter: arguments must be > 0");
  return std::cbrt(R_eff * w * w / (E_star * E_star * z0 * z0 * z0));
}

double dugdale_stress(double w, double z0) {
  require(w > 0 && z0 > 0, "dugdale_stress: w and z0 must be > 0");
  return 16 * w / (9 * std::sqrt(3.0) * z0);
}

double maugis_parameter(double sigma0, double w, double R_eff, double K) {
  require(sigma0 > 0 && w > 0, "maugis_parameter: sigma0 and w must be > 0");
  require_contact(w, R_eff, K);
  return 2 * sigma0 * std::cbrt(R_eff / (pi * w * K * K));
}

double maugis_parameter_from_tabor(double mu) {
  return 32 / (9 * std::sqrt(3.0)) * std::cbrt(9 / (16 * pi)) * mu;
}

AdhesionRegime classify_adhesion_regime(double mu) {
  require(mu >= 0, "classify_adhesion_regime: mu must be >= 0");
  if (mu < 0.1) return AdhesionRegime::kDMT;
  if (mu > 5) return AdhesionRegime::kJKR;
  return AdhesionRegime::kMaugisDugdale;
}

std::string_view adhesion_regime_name(AdhesionRegime regime) {
  switch (regime) {
    case AdhesionRegime::kDMT:
      return "DMT";
    case AdhesionRegime::kJKR:
      return "JKR";
    case AdhesionRegime::kMaugisDugdale:
      return "Maugis-Dugdale (transition)";
  }
  return "unknown";
}

// --- Maugis–Dugdale -------------------------------------------------------------------------

double maugis_dugdale_m(double A, double lambda) {
  const double s = md_s_at(A, lambda);
  return std::sqrt(1 + s * s);
}

double maugis_dugdale_load_coefficient(double A, double lambda) {
  return md_load(md_s_at(A, lambda), A, lambda);
}

double maugis_dugdale_pull_off_coefficient(double lambda) {
  return -md_separation(lambda).Pbar;
}

double maugis_dugdale_radius_coefficient(double Pbar, double lambda) {
  const MdPoint c = md_separation(lambda);
  if (below(Pbar, c.Pbar)) {
    throw std::domain_error("maugis_dugdale_radius_coefficient: Pbar " + std::to_string(Pbar) +
                            " is below the pull-off " + std::to_string(c.Pbar));
  }
  if (Pbar <= c.Pbar) return c.A;
  // The load-stable branch is s in (0, s_c], where Pbar falls monotonically to Pbar_c.
  double lo = c.s, hi = c.s;
  for (int k = 0; md_point(lo, lambda).Pbar < Pbar; ++k) {
    if (k > 1000) throw std::domain_error("maugis_dugdale_radius_coefficient: Pbar too large");
    lo *= 0.5;
  }
  for (int k = 0; k < 200 && hi > lo * (1 + 4e-16); ++k) {
    const double mid = std::sqrt(lo * hi);
    (md_point(mid, lambda).Pbar > Pbar ? lo : hi) = mid;
  }
  return md_point(std::sqrt(lo * hi), lambda).A;
}

MaugisDugdalePullOff maugis_dugdale_pull_off(double w, double R_eff, double lambda) {
  require_contact(w, R_eff, 1);
  const MdPoint c = md_separation(lambda);
  return {-c.Pbar * pi * w * R_eff, -c.Pbar, c.A};
}

double maugis_dugdale_contact_radius(double P, double w, double R_eff, double K, double lambda) {
  require_contact(w, R_eff, K);
  if (w == 0) return hertz_contact_radius(P, R_eff, K);
  const double A = maugis_dugdale_radius_coefficient(P / (pi * w * R_eff), lambda);
  return A * std::cbrt(pi * w * R_eff * R_eff / K);
}

}  // namespace maic::contact
