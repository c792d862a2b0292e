// dem.device's long-run support: checkpoints (checkpoint_every) and restarts (restart_from)
// give the tables of the uninterrupted run; trajectories (trajectory_every) record the state
// in HDF5 with an XDMF index, checked on a free fall whose positions are known exactly.
#include <gtest/gtest.h>

#include <hdf5.h>
#include <cstring>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "dem_plugin_support.hpp"
#include "plugin_test_support.hpp"

namespace {

using dem_test::device;
using dem_test::param;
using dem_test::vec;
using maic::Table;
using maic::Value;
using maic_test::contains;
using maic_test::TempDir;
namespace fs = std::filesystem;

// 150 hosts settling (dem_test::settling_bed), with two speed snapshots.
Value::Map bed() {
  Value::Map p = dem_test::settling_bed(150);
  p.emplace_back("speed_times", Value(Value::List{Value("-1 ms"), Value("3 ms")}));
  return p;
}

std::map<std::string, maic::Datum> run(const Value::Map& p, const fs::path& out) {
  maic::InvokeOptions o;
  o.output_dir = out;
  o.seed = 5;
  return maic::invoke(device(), p, {}, o);
}

void expect_same_tables(const std::map<std::string, maic::Datum>& a,
                        const std::map<std::string, maic::Datum>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [port, d] : a) {
    const Table& ta = std::get<Table>(d);
    const Table& tb = std::get<Table>(b.at(port));
    ASSERT_EQ(ta.num_columns(), tb.num_columns()) << port;
    for (std::size_t k = 0; k < ta.num_columns(); ++k) {
      const auto &ca = ta.columns()[k], &cb = tb.columns()[k];
      if (ca.type() == maic::ColumnType::Float64 && cb.type() == maic::ColumnType::Float64) {
        // bit for bit, so that an undefined value (NaN, e.g. a mixing index of one species)
        // compares equal to itself
        const auto &va = std::get<std::vector<double>>(ca.data()),
                   &vb = std::get<std::vector<double>>(cb.data());
        EXPECT_TRUE(va.size() == vb.size() &&
                    std::memcmp(va.data(), vb.data(), va.size() * sizeof(double)) == 0)
            << port << "." << ca.name();
      } else {
        EXPECT_TRUE(ca.data() == cb.data()) << port << "." << ca.name();
      }
    }
  }
}

// Without trajectory frames the hosts' orientations are not integrated (device_params.cpp,
// rotate_all): an orientation does not enter a sphere's dynamics, so asking for frames changes
// no table.
TEST(DemDeviceTrajectory, WritingFramesChangesNoTable) {
  TempDir dir("dem_frames");
  Value::Map framed = bed();
  param(framed, "trajectory_every") = Value("2 ms");
  const auto plain = run(bed(), dir.path());
  const auto with_frames = run(framed, dir.path());
  EXPECT_TRUE(fs::exists(dir.path() / "dem.device.trajectory.h5"));
  EXPECT_GT(std::get<Table>(plain.at("collisions")).rows(), 10u);
  expect_same_tables(plain, with_frames);
}

TEST(DemDeviceCheckpoint, RestartFromTheLastCheckpointGivesTheUninterruptedTables) {
  TempDir dir("dem_ckpt");
  const Value::Map plain = bed();
  Value::Map with_ckpt = plain;
  param(with_ckpt, "checkpoint_every") = Value("3 ms");  // at 3, 6, 9 ms of the 10 ms run
  const auto uninterrupted = run(plain, dir.path());
  const auto checkpointed = run(with_ckpt, dir.path());
  expect_same_tables(uninterrupted, checkpointed);  // writing checkpoints changes nothing
  EXPECT_GT(std::get<Table>(uninterrupted.at("collisions")).rows(), 10u);

  // the checkpoint left is the last before the end (9 ms, after both speed snapshots)
  const fs::path ckpt = dir.path() / "ckpt.bin";
  fs::copy_file(dir.path() / "dem.device.checkpoint", ckpt);
  Value::Map restart = with_ckpt;
  param(restart, "restart_from") = Value(ckpt.string());
  const auto restarted = run(restart, dir.path());
  expect_same_tables(uninterrupted, restarted);
  EXPECT_EQ(std::get<Table>(restarted.at("collisions")).meta.at("restarted_from"), ckpt.string());

  // only the same run may restart from it
  Value::Map other = restart;
  param(other, "duration") = Value("9 ms");
  try {
    run(other, dir.path());
    ADD_FAILURE() << "no error";
  } catch (const maic::InputError& e) {
    EXPECT_TRUE(contains(e.message, "was written by a run with other parameters")) << e.message;
  }
  param(restart, "restart_from") = Value(dir.write("not.bin", "hello").string());
  try {
    run(restart, dir.path());
    ADD_FAILURE() << "no error";
  } catch (const maic::InputError& e) {
    EXPECT_TRUE(contains(e.message, "is not a dem.device checkpoint")) << e.message;
  }
  // Issue 16 item 8: a checkpoint with flipped bytes was accepted and the restart differed. A
  // flip anywhere (the key, the run state, the engine's arrays, the checksum) or a cut is now
  // an error at restart_from; a format-3 file of an older maic is named as such.
  std::ifstream in(ckpt, std::ios::binary);
  const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(good.size(), 1000u);
  const fs::path bad = dir.path() / "bad.checkpoint";
  auto expect_refused = [&](const std::string& bytes, const char* why, const std::string& what) {
    std::ofstream(bad, std::ios::binary | std::ios::trunc) << bytes;
    param(restart, "restart_from") = Value(bad.string());
    try {
      run(restart, dir.path());
      ADD_FAILURE() << what << ": accepted";
    } catch (const maic::InputError& e) {
      EXPECT_TRUE(contains(e.message, why)) << what << ": " << e.message;
    }
  };
  for (std::size_t i : {std::size_t{30}, std::size_t{45}, std::size_t{60}, good.size() / 3,
                        good.size() / 2, good.size() - 1}) {
    std::string flipped = good;
    flipped[i] = static_cast<char>(flipped[i] ^ 0x08);
    expect_refused(flipped, "is damaged", "flip at " + std::to_string(i));
  }
  expect_refused(good.substr(0, good.size() - 8), "is damaged", "cut");
  expect_refused(good.substr(0, 40), "truncated", "header only");
  std::string old = good;
  old[27] = '3';
  expect_refused(old, "older maic (format 3", "format 3");
}

// positions of frame k of the trajectory file, n x 3
std::vector<double> frame_positions(const fs::path& h5, int k, std::size_t n, double& t) {
  const hid_t f = H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(f, 0);
  char name[64];
  std::snprintf(name, sizeof name, "/frames/%06d/position", k);
  std::vector<double> x(3 * n, std::nan(""));
  const hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
  EXPECT_GE(d, 0) << name;
  if (d >= 0) {
    H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, x.data());
    H5Dclose(d);
  }
  std::snprintf(name, sizeof name, "/frames/%06d", k);
  const hid_t a = H5Aopen_by_name(f, name, "time", H5P_DEFAULT, H5P_DEFAULT);
  H5Aread(a, H5T_NATIVE_DOUBLE, &t);
  H5Aclose(a);
  H5Fclose(f);
  return x;
}

// A sphere thrown in a box without touching anything: velocity Verlet is exact for a constant
// force, so frame k holds x0 + v0 t + g t^2 / 2 to rounding (20,000 steps of it: 1e-12 m; an
// integrator of first order would be off by g dt t / 2 = 1e-7 m), at t = k * 5 ms.
TEST(DemDeviceTrajectory, FreeFallFramesFollowTheParabola) {
  TempDir dir("dem_traj");
  struct V {
    double x, y, z;
  };
  const V x0{5e-3, 5e-3, 8e-3}, v0{0.1, -0.05, 0.2};
  Value::Map p{
      {"box", Value(Value::Map{{"x", Value("1 cm")}, {"y", Value("1 cm")}, {"z", Value("2 cm")}})},
      {"species", maic::parse_yaml_text(
                      "- {name: host, count: 0, radius: 200 um, density: 1190, stiffness: 100}\n",
                      "species.yaml")},
      {"particles", Value(Value::List{Value(Value::Map{{"species", Value("host")},
                                                       {"position", vec(x0.x, x0.y, x0.z)},
                                                       {"velocity", vec(v0.x, v0.y, v0.z)}})})},
      {"settle", Value(0.0)},
      {"duration", Value("20 ms")},
      {"time_step", Value("1 us")},
      {"trajectory_every", Value("5 ms")}};
  const auto out = run(p, dir.path());
  const fs::path h5 = dir.path() / "dem.device.trajectory.h5";
  ASSERT_TRUE(fs::exists(h5));
  EXPECT_TRUE(contains(std::get<Table>(out.at("collisions")).meta.at("trajectory"), "5 frames"));
  const double g = 9.81;
  for (int k = 0; k < 5; ++k) {
    double t = -1;
    const std::vector<double> x = frame_positions(h5, k, 1, t);
    EXPECT_NEAR(t, 5e-3 * k, 1e-15);
    EXPECT_NEAR(x[0], x0.x + v0.x * t, 1e-12) << k;
    EXPECT_NEAR(x[1], x0.y + v0.y * t, 1e-12) << k;
    EXPECT_NEAR(x[2], x0.z + v0.z * t - 0.5 * g * t * t, 1e-12) << k;
  }
  std::ifstream in(dir.path() / "dem.device.trajectory.xdmf");
  const std::string xdmf{std::istreambuf_iterator<char>(in), {}};
  std::size_t grids = 0;
  for (std::size_t pos = 0; (pos = xdmf.find("<Grid Name=\"frame ", pos)) != std::string::npos;
       ++pos)
    ++grids;
  EXPECT_EQ(grids, 5u);
  EXPECT_TRUE(contains(xdmf, "dem.device.trajectory.h5:/frames/000004/position"));
  EXPECT_TRUE(contains(xdmf, "CollectionType=\"Temporal\""));
}

}  // namespace

namespace {

// `maic validate` warns about a time step near the stability bound (issue 8): the 200 um PMMA
// host pair at 100 N/m has t_c = pi sqrt(m*/K1) = 15.7 us, so the bound is 0.785 us; 0.7 us is
// 89 % of it (a warning), 0.9 us above it (refused), 0.5 us and automatic are quiet.
TEST(DemDeviceAdvice, ValidateWarnsNearTheStabilityBoundAndRefusesAbove) {
  TempDir dir("dem_advice");
  auto workflow = [&](const std::string& dt) {
    dir.write("w.yaml",
              "maic: 1\nnodes:\n  device:\n    plugin: dem.device\n    params:\n"
              "      species:\n        - {name: host, count: 10, radius: 100 um, density: 1190,"
              " stiffness: 100 N/m}\n      wall_stiffness: 100 N/m\n      duration: 1 ms\n"
              "      time_step: " +
                  dt + "\n");
    return maic_test::run_maic("validate w.yaml", dir.path());
  };
  const auto near = workflow("0.7 us");
  EXPECT_EQ(near.status, 0) << near.output;
  EXPECT_TRUE(contains(near.output, "warning: device (dem.device): time_step 7e-07 s is 89."))
      << near.output;
  // above the bound: what `run` would refuse, validate refuses, at the parameter (exit 2)
  const auto above = workflow("0.9 us");
  EXPECT_EQ(above.status, 2) << above.output;
  EXPECT_TRUE(contains(above.output, "w.yaml:10:")) << above.output;
  EXPECT_TRUE(contains(above.output, "time_step: dem: time step 9e-07 s exceeds")) << above.output;
  for (const char* quiet : {"0.5 us", "0"})
    EXPECT_FALSE(contains(workflow(quiet).output, "warning")) << quiet;
}

}  // namespace
