#include "engine/rogers_reed.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace maic::impact {

namespace {

constexpr double kPi = std::numbers::pi;

// The thesis carries m = 1.66e-17 kg (3 digits) into the energy balance; with the exact
// 1.663e-17 its Q_pe would print as 2.70e-24, not 2.69e-24.
double round_to_3_digits(double x) {
  const double scale = std::pow(10.0, std::floor(std::log10(x)) - 2.0);
  return std::round(x / scale) * scale;
}

void check_input(const RogersReedInput& in) {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("rogers_reed: ") + what);
  };
  require(in.guest_density > 0.0 && std::isfinite(in.guest_density), "guest_density must be > 0");
  require(in.guest_E > 0.0 && in.host_E > 0.0, "Young's moduli must be > 0");
  require(in.guest_nu > -1.0 && in.guest_nu <= 0.5 && in.host_nu > -1.0 && in.host_nu <= 0.5,
          "Poisson ratios must lie in (-1, 0.5]");
  require(in.guest_radius > 0.0 && std::isfinite(in.guest_radius), "guest_radius must be > 0");
  require(in.host_radius > 0.0, "host_radius must be > 0 (infinity = plane)");
  require(in.yield_stress > 0.0, "yield_stress must be > 0");
  require(in.velocity >= 0.0 && std::isfinite(in.velocity), "velocity must be >= 0");
  require(in.work_of_adhesion >= 0.0, "work_of_adhesion must be >= 0");
  require(!in.load || std::isfinite(*in.load), "load must be finite");
}

}  // namespace

double rogers_reed_psi(double K, double density, double yield_stress) {
  const double c = 2.0 * kPi / (3.0 * K);
  return c * c * std::sqrt(2.0 / (5.0 * density)) * std::pow(yield_stress, 2.5);
}

double rogers_reed_h_e(double K, double yield_stress, double R) {
  const double c = 2.0 * kPi * yield_stress / (3.0 * K);
  return c * c * R;
}

double rogers_reed_P1(double P0, double w, double R_C) {
  const double s = P0 + 3.0 * kPi * w * R_C;
  return s + std::sqrt(s * s - P0 * P0);
}

double rogers_reed_U_M(double P0, double P1, double K, double R_C) {
  if (P0 == 0.0) return 0.0;  // P1 may be 0 too (w = 0), and 0 * P1^(-1/3) must not be NaN
  return P0 * (std::cbrt(P1 * P1) + 2.0 * P0 / std::cbrt(P1)) /
         (3.0 * std::cbrt(K * K) * std::cbrt(R_C));
}

double rogers_reed_U_S(double w, double P1, double K, double R_C) {
  const double a3 = R_C * P1 / K;  // JKR contact radius cubed
  return w * kPi * std::cbrt(a3 * a3);
}

RogersReedResult rogers_reed(const RogersReedInput& in) {
  check_input(in);
  const bool thesis = in.formulas == RogersReedInput::Formulas::thesis;
  const double R = in.guest_radius;
  const double y = in.yield_stress;
  const double v = in.velocity;

  RogersReedResult r;
  // Both modes use (1 - nu^2): the thesis's printed (1 - nu) K reproduces only k1, k2, K
  // themselves; every printed downstream number needs (1 - nu^2) (ERRATA headline 1).
  r.k1 = k_constant(in.guest_E, in.guest_nu);
  r.k2 = k_constant(in.host_E, in.host_nu);
  r.K = contact_modulus_K(r.k1, r.k2);
  r.k1_printed = k_constant_printed(in.guest_E, in.guest_nu);
  r.k2_printed = k_constant_printed(in.host_E, in.host_nu);
  r.K_printed = contact_modulus_K(r.k1_printed, r.k2_printed);
  r.R_C = effective_radius(R, in.host_radius);

  const double m_exact = 4.0 / 3.0 * kPi * R * R * R * in.guest_density;
  r.m = thesis ? round_to_3_digits(m_exact) : m_exact;
  r.psi = rogers_reed_psi(r.K, in.guest_density, y);
  r.h_e = rogers_reed_h_e(r.K, y, R);
  r.Q_e = r.m * r.psi * r.psi / 2.0;
  r.elastic = v < r.psi;

  // x = Q_p^(1/2) solves x^2 + b x + c = 0 (ERRATA M19), b x = Q_pe (M20).
  const double b = std::sqrt(15.0 * r.m * r.psi * r.psi / 8.0);
  const double c = r.m * (r.psi * r.psi - v * v) / 2.0;
  const double disc = b * b - 4.0 * c;  // = 2 m v^2 - m psi^2 / 8
  if (thesis && r.elastic && disc < 0.0) {
    r.notes.push_back(
        "v < psi/4: the thesis's closed form for Q_p is not real; the correct elastic zeros are "
        "returned");
  } else if (thesis && r.elastic) {
    // The thesis evaluates ((2mv^2 - m psi^2/8)^(1/2) - (15 m psi^2/8)^(1/2))/2 regardless of
    // sign, i.e. squares the negative root below psi, and takes Q_pe = (15 Q_e Q_p/4)^(1/2).
    const double x = (std::sqrt(disc) - b) / 2.0;
    r.Q_p = x * x;
    r.Q_pe = std::sqrt(15.0 * r.Q_e * r.Q_p / 4.0);
    r.notes.push_back(
        "v < psi: elastic impact, but the thesis squares the negative root of the energy "
        "quadratic; Q_p, Q_pe, r_p, H_p are unphysical (docs/errata.md I16) and violate the energy "
        "balance");
  } else if (!r.elastic) {
    // -2c/(b + sqrt(disc)) is the non-negative root without cancellation near v = psi.
    const double x = -2.0 * c / (b + std::sqrt(disc));
    r.Q_p = x * x;
    r.Q_pe = b * x;
  }
  if (r.Q_pe > 0.0) {
    r.r_p = std::sqrt(2.0 * r.Q_pe / (r.h_e * kPi * y));
    r.H_p = r.r_p * r.r_p / (2.0 * R);
  }
  r.H_p_over_R = r.H_p / R;
  r.valid = r.H_p_over_R < 1.0;

  // JKR energies of the adhered guest at rest under P0: no v enters (ERRATA I24). The thesis's
  // P0 = 1.631e-16 N is the exact m g (1.66e-17 g would give 1.628e-16).
  r.P0 = in.load.value_or(m_exact * RogersReedInput::kGravity);
  const double w = in.work_of_adhesion;
  if (r.P0 < -1.5 * kPi * w * r.R_C) {
    throw std::invalid_argument("rogers_reed: load below the JKR pull-off -3 pi w R_C / 2");
  }
  r.P1 = rogers_reed_P1(r.P0, w, r.R_C);
  r.U_M = rogers_reed_U_M(r.P0, r.P1, r.K, r.R_C);
  r.U_S = rogers_reed_U_S(w, r.P1, r.K, r.R_C);
  r.U_T = r.U_M + r.U_S;

  if (thesis) {
    r.not_reproducible = {"P1", "U_M", "U_S"};
    r.notes.push_back(
        "P1, U_M, U_S: the printed values (1.65e-8 N, 6.8625e-20/-26 J, 3.486e-18 J) follow from "
        "no combination of the thesis's inputs; correct JKR values returned (docs/errata.md I21-I23)");
    r.notes.push_back(
        "k1, k2, K: the printed (1 - nu) values are in *_printed; the numbers the thesis derives "
        "from them need the (1 - nu^2) K used here (docs/errata.md headline 1)");
    r.notes.push_back(
        "h_e: the printed 2.96e-12 m (section 3.2) is a slip for 2.936e-12 m, which the thesis's "
        "own r_p requires (docs/errata.md I15)");
    r.notes.push_back("m rounded to 3 digits as the thesis does; P0 uses the exact m");
  }
  return r;
}

CoverageEstimate rogers_reed_coverage(double r_p, double host_radius, double fraction) {
  CoverageEstimate e;
  e.two_alpha = 2.0 * std::asin(r_p / host_radius);
  e.impacts_arc = fraction * 2.0 * kPi / e.two_alpha;
  e.impacts_area = fraction * 4.0 * host_radius * host_radius / (r_p * r_p);
  return e;
}

}  // namespace maic::impact
