// dem.device's per-pair contact values (`pairs`) and its CSV placement (`particles_file`):
// a pair's own restitution and stiffness set its rebound and contact duration while the other
// pairs keep the mixed values; a placement read from a CSV gives the same run as the same
// placement in the YAML list; bad rows and bad pair names are errors at their location.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "dem_plugin_support.hpp"
#include "plugin_test_support.hpp"

namespace {

using dem_test::device;
using dem_test::kPi;
using dem_test::param;
using dem_test::vec;
using maic::Table;
using maic::Value;
using maic_test::contains;
using maic_test::TempDir;

constexpr double kR = 100e-6, kRho = 1190, kK1 = 100, kE = 0.8, kV = 0.5, kGap = 20e-6;
constexpr double kL = 8 * kR + 2 * kGap;

Value species(const std::string& name) {
  return Value(Value::Map{{"name", Value(name)},
                          {"count", Value(0)},
                          {"radius", Value(kR)},
                          {"density", Value(kRho)},
                          {"restitution", Value(kE)},
                          {"friction", Value(0.0)},
                          {"stiffness", Value(kK1)}});
}

// Two spheres of species a and b (a, b in {"a", "b"}) head-on along x at +-v/2, no gravity.
Value::Map head_on(const std::string& a, const std::string& b) {
  const double c = 0.5 * kL, dx = kR + 0.5 * kGap;
  auto placed = [&](const std::string& s, double x, double vx) {
    return Value(
        Value::Map{{"species", Value(s)}, {"position", vec(x, c, c)}, {"velocity", vec(vx, 0, 0)}});
  };
  return {
      {"box", Value(Value::Map{{"x", Value(kL)}, {"y", Value(kL)}, {"z", Value(kL)}})},
      {"species", Value(Value::List{species("a"), species("b")})},
      {"particles", Value(Value::List{placed(a, c - dx, 0.5 * kV), placed(b, c + dx, -0.5 * kV)})},
      {"gravity", Value(0.0)},
      {"settle", Value(0.0)},
      {"time_step", Value("0.25 us")},  // t_c/20 of the 400 N/m pair below
      {"duration", Value(0.2e-3)},
      {"sample_every", Value(0.2e-3)}};
}

Table collisions(const Value::Map& p) {
  auto out = maic::invoke(device(), p);
  return std::get<Table>(out.at("collisions"));
}

// Walton-Braun contact duration of non-zero force (see test_plugin_dem_physics.cpp):
// (pi/2) (1 + e) sqrt(m*/K1).
double wb_duration(double k1, double e) {
  const double m_eff = 0.5 * 4.0 / 3.0 * kPi * kR * kR * kR * kRho;
  return 0.5 * kPi * (1 + e) * std::sqrt(m_eff / k1);
}

TEST(DemDevicePairs, APairsOwnRestitutionAndStiffnessSetItsReboundAndDuration) {
  const Value pairs = maic::parse_yaml_text(
      "b-a: {restitution: 0.5, stiffness: 400 N/m}\nb-wall: {friction: 0.1}\n", "pairs.yaml");
  for (const char* other : {"a", "b"}) {
    Value::Map p = head_on("a", other);
    param(p, "pairs") = pairs;
    const Table c = collisions(p);
    ASSERT_EQ(c.rows(), 1u) << other;
    const bool overridden = std::string(other) == "b";
    const double e = overridden ? 0.5 : kE, k1 = overridden ? 400 : kK1;
    EXPECT_EQ(c.str("pair")[0], overridden ? "a-b" : "a-a");
    EXPECT_NEAR(c.f64("rebound_velocity")[0] / c.f64("normal_velocity")[0], e, 0.01 * e) << other;
    EXPECT_NEAR(c.f64("duration")[0], wb_duration(k1, e), 1.5 * 0.25e-6) << other;
    // the values used are in the table's metadata, the wall's friction override included
    EXPECT_TRUE(contains(c.meta.at("contact_a-b"), "restitution 0.5, friction 0, K1 400 N/m"))
        << c.meta.at("contact_a-b");
    EXPECT_TRUE(contains(c.meta.at("contact_b-wall"), "friction 0.1,"))
        << c.meta.at("contact_b-wall");
    EXPECT_TRUE(contains(c.meta.at("contact_a-wall"), "friction 0.25,"))  // (0 + 0.5) / 2
        << c.meta.at("contact_a-wall");
  }
}

maic::InputError input_error(const Value::Map& p) {
  try {
    maic::invoke(device(), p);
  } catch (const maic::InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return maic::InputError({}, "none");
}

TEST(DemDevicePairs, UnknownPairsAndOutOfRangeValuesNameTheirLocation) {
  Value::Map p = head_on("a", "b");
  param(p, "pairs") = maic::parse_yaml_text("a-c: {restitution: 0.5}\n", "pairs.yaml");
  maic::InputError e = input_error(p);
  EXPECT_TRUE(contains(e.message, "'a-c' is not a pair of the species list (a-a, a-b, a-wall"))
      << e.message;
  EXPECT_EQ(e.where.line, 1);
  param(p, "pairs") = maic::parse_yaml_text("a-b: {restitution: 0.5}\nb-a: {friction: 0}\n", "x");
  EXPECT_TRUE(contains(input_error(p).message, "'b-a' is given twice"));
  param(p, "pairs") = maic::parse_yaml_text("a-b:\n  restitution: 1.5\n", "pairs.yaml");
  e = input_error(p);
  EXPECT_TRUE(contains(e.message, "pairs.a-b.restitution: 1.5 is outside the allowed range (0, 1]"))
      << e.message;
  EXPECT_EQ(e.where.line, 2);
  param(p, "pairs") = maic::parse_yaml_text("a-a: {stiffness: 1 N/m}\n", "pairs.yaml");
  param(p, "contact_model") = Value("hertz_mindlin");
  param(p, "species") = maic::parse_yaml_text(
      "- {name: a, count: 0, radius: 0.1 mm, density: 1190, youngs_modulus: 5 MPa}\n", "sp.yaml");
  e = input_error(p);
  EXPECT_TRUE(contains(e.message, "stiffness: the Walton-Braun K1")) << e.message;
}

// A run without particles (every count 0, nothing placed) is an input error at `species`
// before anything runs (it used to pass validation and crash in run: issue 16).
TEST(DemDevicePairs, ARunWithoutParticlesIsAnInputError) {
  Value::Map p = head_on("a", "b");
  param(p, "particles") = Value(Value::List{});
  const maic::InputError e = input_error(p);
  EXPECT_TRUE(contains(e.message, "species: the run has no particles")) << e.message;
}

// The CSV of the head-on pair: the same two particles as head_on("a", "b").
std::string head_on_csv() {
  const double c = 0.5 * kL, dx = kR + 0.5 * kGap;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "# two spheres head-on\nspecies, x, y, z, vx, vy, vz\n"
                "a,%.17g,%.17g,%.17g,%.17g,0,0\n\nb,%.17g,%.17g,%.17g,%.17g,0,0\n",
                c - dx, c, c, 0.5 * kV, c + dx, c, c, -0.5 * kV);
  return buf;
}

TEST(DemDeviceParticlesFile, ACsvPlacementRunsAsTheSameYamlList) {
  TempDir dir("dem_csv");
  const auto csv = dir.write("placed.csv", head_on_csv());
  const Table from_list = collisions(head_on("a", "b"));
  Value::Map p = head_on("a", "b");
  param(p, "particles") = Value(Value::List{});
  param(p, "particles_file") = Value(csv.string());
  const Table from_csv = collisions(p);
  ASSERT_EQ(from_list.rows(), 1u);
  ASSERT_EQ(from_csv.rows(), 1u);
  for (const char* col : {"t_start", "duration", "normal_velocity", "max_normal_force",
                          "max_overlap", "rebound_velocity"})
    EXPECT_EQ(from_csv.f64(col)[0], from_list.f64(col)[0]) << col;
}

TEST(DemDeviceParticlesFile, BadRowsAreErrorsAtTheirLineAndColumn) {
  TempDir dir("dem_csv_bad");
  Value::Map p = head_on("a", "b");
  param(p, "particles") = Value(Value::List{});
  auto error_for = [&](const std::string& text) {
    param(p, "particles_file") = Value(dir.write("bad.csv", text).string());
    return input_error(p);
  };
  maic::InputError e = error_for("species,x,y,z,vx,vy,vz\na,1e-4,2e-4,2e-4,0.1,zero,0\n");
  EXPECT_TRUE(contains(e.where.file, "bad.csv"));
  EXPECT_EQ(e.where.line, 2);
  EXPECT_EQ(e.where.column, 6);
  EXPECT_TRUE(contains(e.message, "column vy: 'zero' is not a finite number")) << e.message;
  e = error_for("species,x,y,z\nc,2e-4,2e-4,2e-4\n");
  EXPECT_TRUE(contains(e.message, "species 'c' is not a name in the species list")) << e.message;
  e = error_for("species,x,y,z,vx\n");
  EXPECT_TRUE(contains(e.message, "needs all three columns vx, vy, vz")) << e.message;
  e = error_for("species,x,y,z\na,2e-4,2e-4,2e-4\na,2e-4,2e-4\n");
  EXPECT_EQ(e.where.line, 3);
  EXPECT_TRUE(contains(e.message, "3 fields, the header has 4")) << e.message;
  // overlaps are checked across the list and the file
  param(p, "particles") =
      maic::parse_yaml_text("- {species: a, position: [2.1e-4, 2.1e-4, 2.1e-4]}\n", "list.yaml");
  e = error_for("species,x,y,z\nb,2.5e-4,2.1e-4,2.1e-4\n");
  EXPECT_EQ(e.where.line, 2);
  EXPECT_TRUE(contains(e.message, "particles_file line 2.position: overlaps particles[0]"))
      << e.message;
  param(p, "particles") = Value(Value::List{});
  param(p, "particles_file") = Value((dir.path() / "missing.csv").string());
  EXPECT_TRUE(contains(input_error(p).message, "cannot open"));
  // Issue 16 item 14: the workflows' number syntax (maic::parse_decimal): hex and a number cut
  // at a NUL byte are errors (strtod read 0x10 as 16 and stopped at the NUL)
  e = error_for("species,x,y,z\na,0x1p-12,2e-4,2e-4\n");
  EXPECT_TRUE(contains(e.message, "column x: '0x1p-12' is not a finite number")) << e.message;
  e = error_for(std::string("species,x,y,z\na,2e-4") + '\0' + "9,2e-4,2e-4\n");
  EXPECT_TRUE(contains(e.message, "column x:")) << e.message;
}

// A spreadsheet's UTF-8 byte order mark before the header is not part of its first cell (it was
// an "unknown column" whose name showed an invisible character).
TEST(DemDeviceParticlesFile, AByteOrderMarkIsNotPartOfTheHeader) {
  TempDir dir("dem_csv_bom");
  Value::Map p = head_on("a", "b");
  param(p, "particles") = Value(Value::List{});
  param(p, "particles_file") = Value(dir.write("bom.csv", "\xEF\xBB\xBF" + head_on_csv()).string());
  const Table from_bom = collisions(p);
  EXPECT_EQ(from_bom.rows(), 1u);
}

}  // namespace

namespace {

// The shipped CSV of workflows/dem_placed.yaml: two magnets (m = 0.26 emu, R = 1.18 mm)
// head-to-tail 6 mm apart, at rest, no field, no gravity. Head-to-tail dipoles have the energy
// U(r) = -mu0 m^2 / (2 pi r^3), so at touch (r = 2R) the approach speed is
// v = sqrt(2 [U(r0) - U(2R)] / m*): 0.3457 m/s.
TEST(DemDeviceParticlesFile, HeadToTailMagnetsFromTheShippedCsvMeetAtTheDipoleEnergySpeed) {
  const double R = 1.18e-3, rho = 4700, m = 2.6e-4, r0 = 6e-3, mu0 = dem_test::kMu0;
  const Value::Map p{
      {"box", Value(Value::Map{{"x", Value("1 cm")}, {"y", Value("1 cm")}, {"z", Value("1 cm")}})},
      {"species",
       maic::parse_yaml_text("- {name: magnet, count: 0, radius: 1.18 mm, density: 4.7 g/cm^3,\n"
                             "   dipole_moment: 0.26 emu, stiffness: 1000 N/m}\n"
                             "- {name: host, count: 0, radius: 100 um, density: 1.19 g/cm^3,\n"
                             "   stiffness: 100 N/m}\n",
                             "species.yaml")},
      {"particles_file",
       Value(std::string(MAIC_SOURCE_DIR) + "/workflows/data/two_magnets_head_to_tail.csv")},
      {"gravity", Value(0.0)},
      {"settle", Value(0.0)},
      {"duration", Value("60 ms")},
      {"time_step", Value("0.5 us")},
      {"sample_every", Value("60 ms")}};
  const Table c = collisions(p);
  ASSERT_GE(c.rows(), 1u);
  EXPECT_EQ(c.str("pair")[0], "magnet-magnet");
  const double mass = 4.0 / 3.0 * kPi * R * R * R * rho, m_eff = 0.5 * mass;
  const auto U = [&](double r) { return -mu0 * m * m / (2 * kPi * r * r * r); };
  const double v = std::sqrt(2 * (U(r0) - U(2 * R)) / m_eff);
  EXPECT_NEAR(c.f64("normal_velocity")[0], v, 0.003 * v);
  // the four hosts at rest on the floor, far from the magnets, never touch anything
  for (std::size_t k = 0; k < c.rows(); ++k) EXPECT_EQ(c.str("pair")[k], "magnet-magnet");
}

}  // namespace
