// dem_lammps.device through the plugin (parameters in, dem.device's tables out), against
// dem.device on the same parameters: a head-on Hertz collision and a sphere bouncing on the
// floor under gravity; and the refusals of what LAMMPS lacks or this backend does not
// translate yet.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "h5_columns.hpp"
#include "maic/invoke.hpp"
#include "maic/yaml.hpp"

namespace {

using maic::Table;
using maic::Value;

const maic::Component& component(const char* module, const std::string& name) {
  void* handle = dlopen(module, RTLD_NOW | RTLD_LOCAL);  // never closed: see dem's tests
  if (!handle) throw std::runtime_error(dlerror());
  auto entry =
      reinterpret_cast<const maic_plugin_header* (*)()>(dlsym(handle, MAIC_PLUGIN_ENTRY_NAME));
  if (!entry) throw std::runtime_error("no entry point");
  for (const auto& c : entry()->library()->components)
    if (c.name == name) return c;
  throw std::runtime_error("no " + name);
}
const maic::Component& lammps() {
  return component(MAIC_DEM_LAMMPS_PLUGIN, "dem_lammps.device");
}
const maic::Component& device() {
  return component(MAIC_DEM_PLUGIN, "dem.device");
}

Value vec(double x, double y, double z) {
  return Value(Value::List{Value(x), Value(y), Value(z)});
}

// Two 1 mm glass spheres head-on at 1 m/s along z, in a 2 cm box, no gravity.
Value::Map head_on(double e) {
  const double R = 1e-3, c = 0.01, dz = R + 5e-6;
  Value::Map s{{"name", Value("glass")},       {"count", Value(0)},
               {"radius", Value(R)},           {"density", Value(2500.0)},
               {"youngs_modulus", Value(1e7)}, {"poisson_ratio", Value(0.3)},
               {"restitution", Value(e)},      {"friction", Value(0.5)}};
  auto placed = [&](double z, double vz) {
    return Value(Value::Map{
        {"species", Value("glass")}, {"position", vec(c, c, z)}, {"velocity", vec(0, 0, vz)}});
  };
  return {{"box", Value(Value::Map{{"x", Value(0.02)}, {"y", Value(0.02)}, {"z", Value(0.02)}})},
          {"species", Value(Value::List{Value(s)})},
          {"particles", Value(Value::List{placed(c - dz, 0.5), placed(c + dz, -0.5)})},
          {"gravity", Value(0.0)},
          {"settle", Value(0.0)},
          {"contact_model", Value("hertz_mindlin")},
          {"time_step", Value(1e-6)},
          {"duration", Value(5e-4)},
          {"sample_every", Value(1e-4)}};
}

void expect_same_collisions(const Table& a, const Table& b, double tol_e) {
  ASSERT_EQ(a.rows(), b.rows());
  for (std::size_t k = 0; k < a.rows(); ++k) {
    EXPECT_EQ(a.str("pair")[k], b.str("pair")[k]);
    EXPECT_NEAR(a.f64("normal_velocity")[k], b.f64("normal_velocity")[k], 1e-6);
    EXPECT_NEAR(a.f64("rebound_velocity")[k], b.f64("rebound_velocity")[k], tol_e);
    EXPECT_NEAR(a.f64("max_normal_force")[k] / b.f64("max_normal_force")[k], 1.0, 1e-3);
    EXPECT_NEAR(a.f64("duration")[k], b.f64("duration")[k], 2.5e-6);
  }
}

}  // namespace

TEST(DemLammpsPlugin, HeadOnCollisionGivesDemDevicesTables) {
  for (double e : {1.0, 0.5}) {
    const auto l = maic::invoke(lammps(), head_on(e));
    const auto d = maic::invoke(device(), head_on(e));
    const Table& lc = std::get<Table>(l.at("collisions"));
    const Table& dc = std::get<Table>(d.at("collisions"));
    ASSERT_EQ(lc.rows(), 1u);
    EXPECT_NEAR(lc.f64("rebound_velocity")[0] / lc.f64("normal_velocity")[0], e, 3e-3);
    expect_same_collisions(lc, dc, 2e-3);
    // the diagnostics read LAMMPS's state: the speeds after the rebound, e/2 each
    const Table& ls = std::get<Table>(l.at("mean_speeds"));
    const Table& ds = std::get<Table>(d.at("mean_speeds"));
    ASSERT_EQ(ls.rows(), ds.rows());
    EXPECT_NEAR(ls.f64("translational").back(), 0.5 * e, 2e-3);
    EXPECT_NEAR(ls.f64("translational").back(), ds.f64("translational").back(), 1e-3);
    EXPECT_EQ(std::get<Table>(l.at("collision_counts")).rows(),
              std::get<Table>(d.at("collision_counts")).rows());
  }
}

// A sphere dropped on the floor: gravity, the floor's contact and its log on both backends.
TEST(DemLammpsPlugin, BounceOnTheFloorUnderGravityAsDemDevice) {
  Value::Map p = head_on(0.7);
  for (auto& [k, v] : p) {
    if (k == "particles")
      v = Value(Value::List{Value(Value::Map{{"species", Value("glass")},
                                             {"position", vec(0.01, 0.01, 1.5e-3)},
                                             {"velocity", vec(0, 0, -0.3)}})});
    if (k == "gravity") v = Value(9.81);
    if (k == "duration") v = Value(2e-3);
  }
  const Table lc = std::get<Table>(maic::invoke(lammps(), p).at("collisions"));
  const Table dc = std::get<Table>(maic::invoke(device(), p).at("collisions"));
  ASSERT_GE(lc.rows(), 1u);
  EXPECT_EQ(lc.str("pair")[0], "glass-wall");
  expect_same_collisions(lc, dc, 2e-3);
}

TEST(DemLammpsPlugin, RefusesWhatLammpsLacks) {
  // invoke runs the validate hook first, as `maic validate` and `maic run` do
  auto expect_refused = [](Value::Map p, const std::string& words) {
    try {
      maic::invoke(lammps(), p);
      FAIL() << "accepted: " << words;
    } catch (const maic::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  Value::Map wb = head_on(0.5);
  for (auto& [k, v] : wb) {
    if (k == "contact_model") v = Value("walton_braun");
    if (k == "species") {  // a Walton-Braun species gives its spring (the core checks that first)
      Value::Map s = v.as_list()[0].as_map();
      s.emplace_back("stiffness", Value(1000.0));
      v = Value(Value::List{Value(s)});
    }
  }
  expect_refused(wb, "not in LAMMPS");
  Value::Map vdw = head_on(0.5);
  vdw.emplace_back("hamaker", Value(1e-19));
  vdw.emplace_back("vdw_cutoff", Value(1e-6));
  expect_refused(vdw, "hamaker");
  Value::Map traj = head_on(0.5);
  traj.emplace_back("trajectory_every", Value(1e-4));
  expect_refused(traj, "trajectory_every");
}

// collision_stream on LAMMPS: a settling bed's log written to the side file as the run goes
// holds the rows the table holds without it, bit for bit (the same LAMMPS run, cut the same
// way: streaming only moves the rows out of memory at each stop).
TEST(DemLammpsPlugin, StreamedLogHoldsTheTablesRows) {
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::temp_directory_path() / ("dem_lammps_stream_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  Value::Map p{
      {"box", Value(Value::Map{{"x", Value("1 cm")}, {"y", Value("1 cm")}, {"z", Value("2 cm")}})},
      {"species", maic::parse_yaml_text("- {name: glass, count: 150, radius: 0.5 mm, density: "
                                        "2500, youngs_modulus: 10 MPa, poisson_ratio: 0.3, "
                                        "restitution: 0.6, friction: 0.4}\n",
                                        "species.yaml")},
      {"contact_model", Value("hertz_mindlin")},
      {"wall_youngs_modulus", Value("10 MPa")},
      {"wall_poisson_ratio", Value(0.3)},
      {"gravity", Value(9.81)},
      {"insert_height", Value("1 cm")},
      {"settle", Value(0.0)},
      {"duration", Value("40 ms")},
      {"time_step", Value(1e-6)},
      {"sample_every", Value("10 ms")}};
  maic::InvokeOptions o;
  o.output_dir = dir / "plain";
  fs::create_directories(o.output_dir);
  const Table want = std::get<Table>(maic::invoke(lammps(), p, {}, o).at("collisions"));
  ASSERT_GT(want.rows(), 40u) << "too few collisions to test the stream";
  p.emplace_back("collision_stream", Value(true));
  o.output_dir = dir / "streamed";
  fs::create_directories(o.output_dir);
  const Table got = std::get<Table>(maic::invoke(lammps(), p, {}, o).at("collisions"));
  EXPECT_EQ(got.rows(), 0u);
  EXPECT_EQ(got.meta.at("streamed_rows"), std::to_string(want.rows()));
  maic_test::expect_file_holds(o.output_dir / "dem_lammps.device.collisions.h5", "collisions",
                               want);
  fs::remove_all(dir);
}
