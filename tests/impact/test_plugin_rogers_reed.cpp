// impact.rogers_reed through maic::invoke on the module as it ships. Expectations are written
// out by hand from the formulas (JKR 1971 constants, Bitter's psi, Rogers-Reed energy balance) or
// are the thesis's printed numbers (sec. 3.2), never the plugin's own output.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "test_plugin_support.hpp"

namespace impact_test {
namespace {

using std::numbers::pi;

// Table 3.1: alumina guest (1), PMMA host (2); sec. 3.2: R 100 nm / 100 um, y = 15 MPa, v 1 mm/s.
constexpr double kE1 = 345e9, kNu1 = 0.26, kRho1 = 3970, kE2 = 3.3e9, kNu2 = 0.5, kY = 15e6;
constexpr double kR1 = 100e-9, kR2 = 100e-6;

// Rogers-Reed's y is the peak Hertz pressure at first yield, p0 = Y / max_z |sigma_z - sigma_r|/p0
// on the axis (Huber 1904; Johnson 1985 sec. 6.2, 1.6 Y at nu = 0.3), here for PMMA's nu = 0.5,
// by a fine scan of the axis stresses written out.
double first_yield_ratio(double nu = kNu2) {
  double shear = 0;
  for (double t = 0.01; t < 3; t += 1e-5) {
    const double q = 1 / (1 + t * t);
    shear = std::max(shear, std::abs(-q + ((1 + nu) * (1 - t * std::atan(1 / t)) - 0.5 * q)));
  }
  return 1 / shear;
}
// (The scan agrees with the plugin's golden-section maximum to ~4e-12: psi and h_e to 1e-9.)
const double kYield = first_yield_ratio() * kY;  // y of the default PMMA, Pa

double K_by_hand() {
  const double k1 = (1 - kNu1 * kNu1) / (pi * kE1), k2 = (1 - kNu2 * kNu2) / (pi * kE2);
  return 4 / (3 * pi * (k1 + k2));
}
double w_by_hand() {
  return 2 * std::sqrt(100e-3 * 35.9e-3) + 2 * std::sqrt(540e-3 * 4.3e-3);
}
double psi_by_hand(double y = kYield) {
  const double c = 2 * pi / (3 * K_by_hand());
  return c * c * std::sqrt(2 / (5 * kRho1)) * std::pow(y, 2.5);
}
double mass_by_hand(double R = kR1) {
  return 4.0 / 3.0 * pi * R * R * R * kRho1;
}

Table impacts(const Value::Map& params) {
  auto out = maic::invoke(component("impact.rogers_reed"), params);
  return std::get<Table>(out.at("impacts"));
}

double at(const Table& t, const char* column) {
  EXPECT_EQ(t.rows(), 1u);
  return t.f64(column).at(0);
}

double rel(double a, double b) {
  return std::abs(a - b) / std::abs(b);
}

TEST(RogersReedPlugin, OutputColumnsAndUnitsAreSI) {
  const Table t = impacts({{"guest", "alumina"}, {"host", "pmma"}});
  ASSERT_EQ(t.rows(), 1u);
  const std::vector<std::pair<const char*, const char*>> expected = {
      {"velocity", "m/s"}, {"psi", "m/s"}, {"h_e", "m"}, {"Q_e", "J"}, {"Q_p", "J"}, {"Q_pe", "J"},
      {"r_p", "m"},        {"H_p", "m"},   {"P1", "N"},  {"U_M", "J"}, {"U_S", "J"}, {"U_T", "J"}};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    SCOPED_TRACE(expected[i].first);
    ASSERT_TRUE(t.has(expected[i].first));
    EXPECT_EQ(t.column(expected[i].first).unit(), expected[i].second);
    // The interface columns come first, in the order.
    EXPECT_EQ(t.columns()[i].name(), expected[i].first);
  }
  EXPECT_EQ(t.meta.at("formulas"), "corrected");
  EXPECT_EQ(t.meta.at("not_reproducible"), "");
}

TEST(RogersReedPlugin, SampleImpactIsElasticInCorrectedMode) {
  // Default velocity 1 mm/s, radii 100 nm / 100 um, yield: the softer (PMMA, 15 MPa).
  const Table t = impacts({{"guest", "alumina"}, {"host", "pmma"}});
  EXPECT_DOUBLE_EQ(at(t, "velocity"), 1e-3);
  EXPECT_LT(rel(at(t, "K"), K_by_hand()), 1e-12);
  EXPECT_LT(rel(at(t, "psi"), psi_by_hand()), 1e-9);
  // ERRATA §3 (c) takes 15 MPa itself as y: a Y of 15 MPa / 1.6 reproduces it
  EXPECT_NEAR(at(impacts({{"yield_stress", Value(kY / first_yield_ratio())}}), "psi"), 1.1415e-3,
              0.00005e-3);
  const double c = 2 * pi * kYield / (3 * K_by_hand());
  EXPECT_LT(rel(at(t, "h_e"), c * c * kR1), 1e-9);
  EXPECT_LT(rel(at(t, "Q_e"), mass_by_hand() * std::pow(psi_by_hand(), 2) / 2), 1e-9);
  // v < psi: no plastic deformation at all.
  EXPECT_EQ(t.i64("elastic").at(0), 1);
  EXPECT_EQ(at(t, "Q_p"), 0.0);
  EXPECT_EQ(at(t, "Q_pe"), 0.0);
  EXPECT_EQ(at(t, "r_p"), 0.0);
  EXPECT_EQ(at(t, "H_p"), 0.0);
  // JKR energies: P0 = m g, P1 = P0 + 3 pi w R_C + [(P0 + 3 pi w R_C)^2 - P0^2]^(1/2).
  const double R_C = kR1 * kR2 / (kR1 + kR2), P0 = mass_by_hand() * 9.81;
  const double s = P0 + 3 * pi * w_by_hand() * R_C;
  EXPECT_LT(rel(at(t, "P0"), P0), 1e-12);
  EXPECT_LT(rel(at(t, "work_of_adhesion"), w_by_hand()), 1e-12);
  EXPECT_LT(rel(at(t, "P1"), s + std::sqrt(s * s - P0 * P0)), 1e-12);
  EXPECT_NEAR(at(t, "P1"), 4.071e-7, 0.0005e-7);  // ERRATA §3 (c)
  const double a2 = std::pow(R_C * at(t, "P1") / K_by_hand(), 2.0 / 3.0);
  EXPECT_LT(rel(at(t, "U_S"), w_by_hand() * pi * a2), 1e-12);
  EXPECT_DOUBLE_EQ(at(t, "U_T"), at(t, "U_M") + at(t, "U_S"));
}

TEST(RogersReedPlugin, ThesisModeReproducesThePrintedSampleAndFlagsTheRest) {
  const Table t = impacts({{"guest", "alumina"}, {"host", "pmma"}, {"formulas", "thesis"}});
  // Printed in sec. 3.2 (3 significant digits): psi 1.14e-3, Q_p 1.79e-25, Q_pe 2.69e-24,
  // r_p 1.97e-10, H_p 1.95e-13, m 1.66e-17, P0 1.631e-16.
  EXPECT_NEAR(at(t, "psi"), 1.14e-3, 0.005e-3);
  EXPECT_NEAR(at(t, "Q_p"), 1.79e-25, 0.005e-25);
  EXPECT_NEAR(at(t, "Q_pe"), 2.69e-24, 0.005e-24);
  EXPECT_NEAR(at(t, "r_p"), 1.97e-10, 0.005e-10);
  EXPECT_NEAR(at(t, "H_p"), 1.95e-13, 0.005e-13);
  EXPECT_DOUBLE_EQ(at(t, "m"), 1.66e-17);
  EXPECT_NEAR(at(t, "P0"), 1.631e-16, 0.0005e-16);
  // The printed (1 - nu) constants are reported: k1 6.827e-13, k2 4.822e-11, K 8.6771e9 (the
  // thesis truncates: 6.8275e-13, 4.8229e-11, 8.67716e9).
  EXPECT_NEAR(at(t, "k1_printed"), 6.827e-13, 0.001e-13);
  EXPECT_NEAR(at(t, "k2_printed"), 4.822e-11, 0.001e-11);
  EXPECT_NEAR(at(t, "K_printed"), 8.6771e9, 0.0001e9);
  // 40 % coverage, thesis arc count: 2 alpha = 2 asin(r_p/R_h) = 3.94e-6, 0.4 2 pi / 2 alpha.
  EXPECT_NEAR(at(t, "two_alpha"), 3.94e-6, 0.01e-6);
  EXPECT_LT(rel(at(t, "coverage_impacts_arc"), 0.4 * 2 * pi / at(t, "two_alpha")), 1e-12);
  EXPECT_LT(rel(at(t, "coverage_impacts_area"), 0.4 * 4 * kR2 * kR2 / std::pow(at(t, "r_p"), 2)),
            1e-12);
  EXPECT_EQ(t.meta.at("formulas"), "thesis");
  EXPECT_EQ(t.meta.at("not_reproducible"), "P1, U_M, U_S");
  EXPECT_TRUE(contains(t.meta.at("notes"), "docs/errata.md I16")) << t.meta.at("notes");
}

TEST(RogersReedPlugin, PlasticImpactFollowsTheEnergyBalance) {
  // v = 1 m/s >> psi: ERRATA §3 velocity sweep r_p 1.629e-8, H_p 1.327e-9, Q_p 8.296e-18 with
  // y = 15 MPa (so Y = 15 MPa / 1.6).
  const Table t =
      impacts({{"velocity", "1 m/s"}, {"yield_stress", Value(kY / first_yield_ratio())}});
  EXPECT_EQ(t.i64("elastic").at(0), 0);
  const double m = mass_by_hand();
  EXPECT_LT(rel(at(t, "Q_e") + at(t, "Q_pe") + at(t, "Q_p"), m * 1.0 / 2), 1e-12);
  EXPECT_LT(rel(at(t, "Q_pe"), std::sqrt(15 * at(t, "Q_e") * at(t, "Q_p") / 4)), 1e-12);
  EXPECT_NEAR(at(t, "r_p"), 1.629e-8, 0.0005e-8);
  EXPECT_NEAR(at(t, "H_p"), 1.327e-9, 0.0005e-9);
  EXPECT_NEAR(at(t, "Q_p"), 8.296e-18, 0.0005e-18);
  // H_p = (Q_p/(pi y R))^(1/2) (ERRATA M21).
  EXPECT_LT(rel(at(t, "H_p"), std::sqrt(at(t, "Q_p") / (pi * kY * kR1))), 1e-9);
}

TEST(RogersReedPlugin, YieldStressDefaultsToTheSofterMaterial) {
  const Table soft = impacts({{"guest", "alumina"}, {"host", "pmma"}});
  const Table swapped = impacts({{"guest", "pmma"}, {"host", "alumina"}});
  EXPECT_TRUE(contains(soft.meta.at("yield_stress"), "softer material's (pmma)"));
  EXPECT_TRUE(contains(swapped.meta.at("yield_stress"), "softer material's (pmma)"));
  const Table given = impacts({{"yield_stress", "70 MPa"}});
  EXPECT_LT(rel(at(given, "psi"), psi_by_hand(70e6 * first_yield_ratio())), 1e-9);
  EXPECT_TRUE(contains(given.meta.at("yield_stress"), "given"));
}

TEST(RogersReedPlugin, LoadDefaultsToTheWeight) {
  const Table t = impacts({{"load", "1 nN"}});
  EXPECT_DOUBLE_EQ(at(t, "P0"), 1e-9);
  EXPECT_EQ(t.meta.at("load"), "given");
  // Zero given is zero, not the weight.
  EXPECT_EQ(at(impacts({{"load", 0.0}}), "P0"), 0.0);
  EXPECT_EQ(at(impacts({{"load", 0.0}}), "U_M"), 0.0);
}

TEST(RogersReedPlugin, GuestRadiusAndVelocityScale) {
  // For v >> psi, H_p -> v (m/(2 pi y R))^(1/2), linear in v and in R (ERRATA §3).
  const Table t = impacts({{"velocity", "10 m/s"}, {"guest_radius", "1 um"}});
  const double R = 1e-6, m = mass_by_hand(R);
  EXPECT_NEAR(at(t, "H_p") / (10 * std::sqrt(m / (2 * pi * kYield * R))), 1.0, 2e-3);
  EXPECT_EQ(t.i64("valid").at(0), 1);
  // At 200 m/s a 100 nm guest would sink deeper than its radius: flagged, not hidden.
  const Table deep = impacts({{"velocity", "200 m/s"}});
  EXPECT_EQ(deep.i64("valid").at(0), 0);
  EXPECT_GT(at(deep, "H_p_over_R"), 1.0);
}

TEST(RogersReedPlugin, BadParametersNameTheParameterAndTheRange) {
  auto msg = [](const Value::Map& p) { return error_of([&] { impacts(p); }); };
  EXPECT_TRUE(contains(msg({{"velocity", "-1 m/s"}}),
                       "velocity: '-1 m/s' (= -1 m/s) is outside the allowed range [0, inf) m/s"))
      << msg({{"velocity", "-1 m/s"}});
  EXPECT_TRUE(contains(msg({{"guest_radius", "0 nm"}}),
                       "guest_radius: '0 nm' (= 0 m) is outside the allowed range (0, inf) m"))
      << msg({{"guest_radius", "0 nm"}});
  EXPECT_TRUE(contains(msg({{"host_radius", "-1 um"}}), "host_radius:"));
  EXPECT_TRUE(contains(msg({{"yield_stress", "-1 MPa"}}), "yield_stress:"));
  // 0 is the placeholder of the default: given explicitly it is refused, with the way out.
  EXPECT_TRUE(contains(msg({{"yield_stress", "0 MPa"}}),
                       "yield_stress: must be > 0, allowed range (0, inf) Pa; leave it out to use "
                       "the softer material's"))
      << msg({{"yield_stress", "0 MPa"}});
  EXPECT_TRUE(contains(msg({{"formulas", "printed"}}), "formulas:"));
  EXPECT_TRUE(
      contains(msg({{"coverage", 1.5}}), "coverage: 1.5 is outside the allowed range (0, 1]"));
  // Below the JKR pull-off -1.5 pi w R_C there is no adhered state.
  const double R_C = kR1 * kR2 / (kR1 + kR2), pull_off = 1.5 * pi * w_by_hand() * R_C;
  const Value::Map below = {{"load", -2 * pull_off}};
  const std::string m = msg(below);
  EXPECT_TRUE(contains(m, "load: ")) << m;
  EXPECT_TRUE(contains(m, "is below the JKR pull-off; allowed range [-1.0178")) << m;
}

TEST(RogersReedPlugin, ErrorsPointAtTheValue) {
  const maic::Location at{"wf.yaml", 9, 17};
  const std::string m = error_of([&] { impacts({{"guest", Value("alumnia", at)}}); });
  EXPECT_EQ(m.substr(0, m.find(" (from")),
            "wf.yaml:9:17: error: guest: unknown material 'alumnia'; known (nearest first): "
            "alumina, argon, pmma, magnet");
}

}  // namespace
}  // namespace impact_test
