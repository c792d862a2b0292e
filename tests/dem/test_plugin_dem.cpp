// dem.device through maic::invoke on the module as it ships (dlopen, like `maic` does).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>

#include "dem_plugin_support.hpp"

namespace {

using dem_test::device;
using maic::Table;
using maic::Value;

// A few dozen 1 mm hosts in a 4 x 4 x 8 mm box, falling for 20 ms.
Value::Map small_box(const std::string& time_step = "2 us", const std::string& radius = "0.5 mm") {
  Value::Map host{{"name", Value("host")},         {"count", Value(30)},
                  {"radius", Value(radius)},       {"density", Value("1.19 g/cm^3")},
                  {"restitution", Value(0.8)},     {"friction", Value(0.4)},
                  {"stiffness", Value("1000 N/m")}};
  return {
      {"box", Value(Value::Map{{"x", Value("4 mm")}, {"y", Value("4 mm")}, {"z", Value("8 mm")}})},
      {"species", Value(Value::List{Value(host)})},
      {"duration", Value("20 ms")},
      {"settle", Value("0 s")},
      {"time_step", Value(time_step)}};
}

TEST(DemDevicePlugin, FallingHostsGiveASchemaCollisionLogDeterministically) {
  maic::InvokeOptions opt;
  opt.seed = 7;
  auto a = maic::invoke(device(), small_box(), {}, opt);
  const Table& c = std::get<Table>(a.at("collisions"));
  // The shared `collisions` columns (schemas/include/maic/schemas/collisions.hpp; the test
  // executable does not link maic::schemas, so they are listed here).
  for (const char* name : {"t_start", "duration", "normal_velocity", "max_normal_force",
                           "max_overlap", "max_tangential_force"})
    EXPECT_EQ(c.column(name).type(), maic::ColumnType::Float64) << name;
  EXPECT_EQ(c.column("pair").type(), maic::ColumnType::String);
  EXPECT_EQ(c.column("max_normal_force").unit(), "N");
  EXPECT_EQ(c.column("id_1").type(), maic::ColumnType::Int64);
  ASSERT_GT(c.rows(), 0u);
  bool wall = false;
  for (std::size_t k = 0; k < c.rows(); ++k) {
    EXPECT_GT(c.f64("max_normal_force")[k], 0.0);
    EXPECT_GT(c.f64("max_overlap")[k], 0.0);
    EXPECT_GT(c.f64("duration")[k], 0.0);
    if (c.str("pair")[k] == "host-wall") {
      wall = true;
      EXPECT_EQ(c.i64("id_2")[k], -1);
    }
  }
  EXPECT_TRUE(wall);
  EXPECT_EQ(c.meta.at("contact_model"), "walton_braun");
  EXPECT_GT(std::get<Table>(a.at("collision_counts")).rows(), 0u);
  EXPECT_GT(std::get<Table>(a.at("number_density")).rows(), 0u);
  EXPECT_GT(std::get<Table>(a.at("mean_speeds")).rows(), 0u);
  auto b = maic::invoke(device(), small_box(), {}, opt);
  EXPECT_EQ(c, std::get<Table>(b.at("collisions")));
  EXPECT_EQ(std::get<Table>(a.at("mean_speeds")), std::get<Table>(b.at("mean_speeds")));
}

TEST(DemDevicePlugin, NegativeRadiusIsAnInputErrorAtTheItem) {
  // Through the YAML reader so that the value carries its location.
  const Value species = maic::parse_yaml_text(
      "- {name: host, count: 3, radius: -1 mm, density: 1190, stiffness: 100}\n", "species.yaml");
  Value::Map p = small_box();
  p[1].second = species;
  try {
    maic::invoke(device(), p);
    FAIL() << "no error";
  } catch (const maic::InputError& e) {
    EXPECT_NE(e.message.find("species[0].radius"), std::string::npos) << e.message;
    EXPECT_EQ(e.where.file, "species.yaml") << e.formatted();
    EXPECT_EQ(e.where.line, 1) << e.formatted();
  }
}

TEST(DemDevicePlugin, UnstableTimeStepNamesTheSafeValue) {
  std::string msg = "no error";
  try {
    maic::invoke(device(), small_box("1 ms"));
  } catch (const maic::Error& e) {
    msg = e.what();
  }
  EXPECT_NE(msg.find("host"), std::string::npos) << msg;
  EXPECT_NE(msg.find("dt"), std::string::npos) << msg;
}

// Hosts at rest in free fall: 0.5 ms after the start every particle moves at g t = 4.905 mm/s
// (the 2 % insertion clearance, >= 10 um, is not closed before 1.4 ms) and none rotates.
TEST(DemDevicePlugin, SpeedDistributionsCountEveryParticleInSiBins) {
  Value::Map p = small_box();
  Value::Map bead{{"name", Value("bead")},
                  {"count", Value(4)},
                  {"radius", Value("0.6 mm")},
                  {"density", Value("4.7 g/cm^3")},
                  {"stiffness", Value("1000 N/m")}};
  Value::List species = p[1].second.as_list();  // the hosts
  species.push_back(Value(bead));
  p[1].second = Value(species);
  p.emplace_back("speed_times", Value(Value::List{Value("0.5 ms"), Value("20 ms")}));
  p.emplace_back("speed_bins", Value(10));
  p.emplace_back("speed_max", Value("1 cm/s"));
  auto out = maic::invoke(device(), p);
  const Table& d = std::get<Table>(out.at("speed_distributions"));
  EXPECT_EQ(d.column("translational_lower").unit(), "m/s");
  EXPECT_EQ(d.column("translational_upper").unit(), "m/s");
  EXPECT_EQ(d.column("rotational_lower").unit(), "rad/s");
  EXPECT_EQ(d.column("time").unit(), "s");
  ASSERT_EQ(d.rows(), 2u * 2u * 10u);  // species x times x bins
  const auto& t = d.f64("time");
  const auto& sp = d.str("species");
  const auto& bin = d.i64("bin");
  const auto& lo = d.f64("translational_lower");
  const auto& hi = d.f64("translational_upper");
  const auto& nv = d.i64("translational_count");
  const auto& nw = d.i64("rotational_count");
  std::map<std::pair<std::string, double>, std::int64_t> sum_v, sum_w;
  for (std::size_t k = 0; k < d.rows(); ++k) {
    sum_v[{sp[k], t[k]}] += nv[k];
    sum_w[{sp[k], t[k]}] += nw[k];
    // 1 cm/s in 10 bins: edges every 1 mm/s, in m/s; the last bin is open
    EXPECT_NEAR(lo[k], 1e-3 * bin[k], 1e-15);
    if (bin[k] < 9)
      EXPECT_NEAR(hi[k], 1e-3 * (bin[k] + 1), 1e-15);
    else
      EXPECT_TRUE(std::isinf(hi[k]));
    if (std::fabs(t[k] - 5e-4) < 1e-12) {
      // free fall: all in [4, 5) mm/s, none rotating (auto spin top: bin 0)
      EXPECT_EQ(nv[k], bin[k] == 4 ? (sp[k] == "host" ? 30 : 4) : 0) << sp[k] << " bin " << bin[k];
      EXPECT_EQ(nw[k], bin[k] == 0 ? (sp[k] == "host" ? 30 : 4) : 0);
    }
  }
  ASSERT_EQ(sum_v.size(), 4u);
  for (const auto& [key, n] : sum_v) {
    EXPECT_EQ(n, key.first == "host" ? 30 : 4) << key.first << " at " << key.second;
    EXPECT_EQ(sum_w[key], n);
    EXPECT_TRUE(std::fabs(key.second - 5e-4) < 1e-12 || std::fabs(key.second - 2e-2) < 1e-12)
        << key.second;
  }
}

// The bed settles with the field off: a magnet floating (no gravity) with its dipole along x in
// a steady field along z (f = 0, phase pi/2) feels no torque before the switch-on, then swings
// like a pendulum released at 90 degrees, whose fastest spin, through the field direction, is
// sqrt(2 m B / J) (energy m B = J w^2 / 2). Collisions of the settling are not reported.
TEST(DemDevicePlugin, SettlingKeepsTheFieldOffAndTimesCountFromTheSwitchOn) {
  using dem_test::param;
  using dem_test::vec;
  const double R = 1.18e-3, rho = 4700, m = 2.6e-4, N = 5600, I = 5;
  Value::Map magnet{{"name", Value("magnet")},
                    {"count", Value(0)},
                    {"radius", Value(R)},
                    {"density", Value(rho)},
                    {"dipole_moment", Value("0.26 emu")},
                    {"stiffness", Value("1000 N/m")}};
  Value::Map p{
      {"box", Value(Value::Map{{"x", Value("1 cm")}, {"y", Value("1 cm")}, {"z", Value("1 cm")}})},
      {"species", Value(Value::List{Value(magnet)})},
      {"particles", Value(Value::List{Value(Value::Map{{"species", Value("magnet")},
                                                       {"position", vec(5e-3, 5e-3, 5e-3)},
                                                       {"dipole_direction", vec(1, 0, 0)}})})},
      {"gravity", Value(0.0)},
      {"field_mode", Value("solenoid")},
      {"turns_per_metre", Value(N)},
      {"current", Value(I)},
      {"phase", Value(dem_test::kPi / 2)},
      {"settle", Value("10 ms")},
      {"duration", Value("10 ms")},
      {"time_step", Value("2 us")},
      {"sample_every", Value("0.1 ms")}};
  auto out = maic::invoke(device(), p);
  const Table& s = std::get<Table>(out.at("mean_speeds"));
  const double mass = 4.0 / 3.0 * dem_test::kPi * R * R * R * rho;
  const double J = 0.4 * mass * R * R;
  const double wmax = std::sqrt(2 * m * dem_test::kMu0 * N * I / J);
  double peak = 0.0;
  std::size_t before = 0;
  for (std::size_t k = 0; k < s.rows(); ++k) {
    const double t = s.f64("time")[k], w = s.f64("rotational")[k];
    if (t < -1e-12) {
      EXPECT_EQ(w, 0.0) << "spinning at t = " << t << " s before the switch-on";
      ++before;
    } else if (t < 1e-12) {  // velocity Verlet's half kick dt/2 tau/J with the field just on
      EXPECT_NEAR(w, 1e-6 * m * dem_test::kMu0 * N * I / J, 1e-3 * w);
    }
    peak = std::max(peak, w);
  }
  EXPECT_EQ(before, 99u);  // -9.9 ms .. -0.1 ms every 0.1 ms
  EXPECT_NEAR(s.f64("time").front(), -9.9e-3, 1e-12);
  EXPECT_LT(peak, wmax * 1.001);
  EXPECT_GT(peak, wmax * 0.98);
  EXPECT_NE(s.meta.at("time").find("settle = 0.01 s"), std::string::npos) << s.meta.at("time");

  // falling hosts: contacts of the settling are not in the window
  Value::Map h = small_box();
  param(h, "settle") = Value("10 ms");
  param(h, "duration") = Value("10 ms");
  auto f = maic::invoke(device(), h);
  const Table& c = std::get<Table>(f.at("collisions"));
  ASSERT_GT(c.rows(), 0u);
  for (double t : c.f64("t_start")) {
    EXPECT_GE(t, 0.0);
    EXPECT_LT(t, 10e-3);
  }
  std::int64_t total = 0;
  for (auto n : std::get<Table>(f.at("collision_counts")).i64("count")) total += n;
  EXPECT_EQ(total, static_cast<std::int64_t>(c.rows()));
  EXPECT_NE(c.meta.at("settle").find("0.01 s"), std::string::npos);
}

// Thesis sec. 4.3.3: the scaled box keeps the particles per volume (all lengths) or per floor
// area (constant height).
TEST(DemDevicePlugin, BoxScaleUpKeepsParticlesPerVolume) {
  for (const char* mode : {"all", "horizontal"}) {
    Value::Map p = small_box();
    Value::Map host{{"name", Value("host")},
                    {"count", Value(3)},
                    {"radius", Value("0.2 mm")},
                    {"density", Value("1.19 g/cm^3")},
                    {"stiffness", Value("1000 N/m")}};
    dem_test::param(p, "species") = Value(Value::List{Value(host)});
    dem_test::param(p, "box_scale") = Value(2.0);
    dem_test::param(p, "scale_mode") = Value(mode);
    dem_test::param(p, "duration") = Value("0.1 ms");
    dem_test::param(p, "time_step") = Value("0.5 us");
    auto out = maic::invoke(device(), p);
    const Table& s = std::get<Table>(out.at("mean_speeds"));
    const bool all = std::string(mode) == "all";
    EXPECT_EQ(s.meta.at("box"), all ? "0.008 x 0.008 x 0.016 m" : "0.008 x 0.008 x 0.008 m");
    EXPECT_EQ(s.meta.at("particles"), all ? "host 24" : "host 12");
  }
}

TEST(DemDevicePlugin, OverlappingOrOutsidePlacedParticlesAreInputErrors) {
  const Value particles = maic::parse_yaml_text(
      "- {species: host, position: [2 mm, 2 mm, 2 mm]}\n"
      "- {species: host, position: [2.9 mm, 2 mm, 2 mm]}\n",
      "placed.yaml");
  Value::Map p = small_box();
  dem_test::param(p, "particles") = particles;
  try {
    maic::invoke(device(), p);
    FAIL() << "no error";
  } catch (const maic::InputError& e) {
    EXPECT_NE(e.message.find("particles[1].position: overlaps particles[0]"), std::string::npos)
        << e.message;
    EXPECT_EQ(e.where.line, 2) << e.formatted();
  }
  dem_test::param(p, "particles") =
      maic::parse_yaml_text("- {species: host, position: [0.3 mm, 2 mm, 2 mm]}\n", "placed.yaml");
  try {
    maic::invoke(device(), p);
    FAIL() << "no error";
  } catch (const maic::InputError& e) {
    EXPECT_NE(e.message.find("not inside the box"), std::string::npos) << e.message;
  }
}

}  // namespace

namespace {

TEST(DemDevicePlugin, CountsOverrideTheSpeciesList) {
  Value::Map p = small_box();
  dem_test::param(p, "counts") = Value(Value::Map{{"host", Value(7)}});
  dem_test::param(p, "duration") = Value("0.1 ms");
  auto out = maic::invoke(device(), p);
  EXPECT_EQ(std::get<Table>(out.at("collisions")).meta.at("count_host"), "7");
  // An unknown species name, or a count that is not a whole number >= 0, is an input error.
  dem_test::param(p, "counts") = Value(Value::Map{{"magnet", Value(7)}});
  EXPECT_THROW(maic::invoke(device(), p), maic::InputError);
  dem_test::param(p, "counts") = Value(Value::Map{{"host", Value(-2)}});
  EXPECT_THROW(maic::invoke(device(), p), maic::InputError);
}

}  // namespace
