// Hertz impact (maic/contact/hertz_impact.hpp) against a direct integration of the Hertz
// equation of motion m* d2(delta)/dt2 = -(4/3) E* sqrt(R) delta^{3/2}, which the closed forms
// are derived from but do not share code with.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "maic/contact/elastic.hpp"
#include "maic/contact/hertz_impact.hpp"

namespace maic::contact {
namespace {

struct Integrated {
  double max_overlap = 0, max_force = 0, duration = 0;
};

// Velocity Verlet from first touch (delta = 0, d(delta)/dt = v) to separation (delta < 0).
Integrated integrate(double v, double m, double R, double E) {
  const double k = 4.0 / 3.0 * E * std::sqrt(R);
  auto force = [&](double d) { return d > 0 ? k * std::pow(d, 1.5) : 0.0; };
  // A step of 1e-5 of the closed-form duration's scale (delta/v) keeps the error near 1e-6.
  const double scale = std::pow(15 * m * v * v / (16 * E * std::sqrt(R)), 0.4) / v;
  const double dt = scale * 1e-5;
  double d = 0, u = v, t = 0, f = 0;
  Integrated out;
  do {
    u -= 0.5 * dt * f / m;
    d += dt * u;
    f = force(d);
    u -= 0.5 * dt * f / m;
    t += dt;
    out.max_overlap = std::max(out.max_overlap, d);
    out.max_force = std::max(out.max_force, f);
  } while (d > 0);
  out.duration = t;
  return out;
}

TEST(HertzImpact, MatchesIntegratedEquationOfMotion) {
  // Two 200 um PMMA hosts (thesis Table 3.1: E = 3.3 GPa, nu = 0.5) meeting at 0.1 m/s.
  const double R = 100e-6, rho = 1190, m = rho * 4.0 / 3.0 * M_PI * R * R * R;
  const double E_star = reduced_modulus(3.3e9, 0.5, 3.3e9, 0.5);
  const double m_star = m / 2, R_eff = R / 2, v = 0.1;
  const HertzImpact h = hertz_impact(v, m_star, R_eff, E_star);
  const Integrated n = integrate(v, m_star, R_eff, E_star);
  EXPECT_NEAR(h.overlap / n.max_overlap, 1.0, 1e-5);
  EXPECT_NEAR(h.force / n.max_force, 1.0, 1e-5);
  EXPECT_NEAR(h.duration / n.duration, 1.0, 1e-4);
  EXPECT_NEAR(h.contact_radius, std::sqrt(R_eff * h.overlap), 1e-15);
}

TEST(HertzImpact, EnergyBalanceAndScaling) {
  const double m = 1e-9, R = 5e-5, E = 1e9;
  const HertzImpact a = hertz_impact(0.2, m, R, E);
  // Elastic energy stored at the peak equals the kinetic energy of the approach.
  const double stored = 8.0 / 15.0 * E * std::sqrt(R) * std::pow(a.overlap, 2.5);
  EXPECT_NEAR(stored / (0.5 * m * 0.2 * 0.2), 1.0, 1e-12);
  // F_max grows as v^{6/5} and t_c falls as v^{-1/5} (Johnson 1985, eqs 11.23-11.24).
  const HertzImpact b = hertz_impact(0.4, m, R, E);
  EXPECT_NEAR(b.force / a.force, std::pow(2.0, 1.2), 1e-12);
  EXPECT_NEAR(b.duration / a.duration, std::pow(2.0, -0.2), 1e-12);
  // Johnson's printed constant: t_c = 2.94 delta_max / v.
  EXPECT_NEAR(a.duration * 0.2 / a.overlap, 2.94, 0.005);
}

TEST(HertzImpact, RejectsBadInput) {
  EXPECT_THROW(hertz_impact(-1, 1, 1, 1), std::invalid_argument);
  EXPECT_THROW(hertz_impact(1, 0, 1, 1), std::invalid_argument);
  EXPECT_THROW(hertz_impact(NAN, 1, 1, 1), std::invalid_argument);
  const HertzImpact z = hertz_impact(0, 1, 1, 1);
  EXPECT_EQ(z.force, 0.0);
  EXPECT_EQ(z.duration, 0.0);
}

}  // namespace
}  // namespace maic::contact
