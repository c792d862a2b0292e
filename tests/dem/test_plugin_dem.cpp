// dem.device through maic::invoke on the module as it ships (dlopen, like `maic` does).
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>

#include "maic/invoke.hpp"
#include "maic/yaml.hpp"

namespace {

using maic::Table;
using maic::Value;

const maic::Component& device() {
  static const maic::Library* lib = [] {
    void* handle = dlopen(MAIC_DEM_PLUGIN, RTLD_NOW | RTLD_LOCAL);
    if (!handle) throw std::runtime_error(dlerror());
    auto entry =
        reinterpret_cast<const maic_plugin_header* (*)()>(dlsym(handle, MAIC_PLUGIN_ENTRY_NAME));
    if (!entry) throw std::runtime_error("no entry point");
    const maic_plugin_header* header = entry();
    if (header->abi_version != MAIC_ABI_VERSION) throw std::runtime_error("ABI mismatch");
    return header->library();
  }();
  for (const auto& c : lib->components)
    if (c.name == "dem.device") return c;
  throw std::runtime_error("no dem.device");
}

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

}  // namespace
