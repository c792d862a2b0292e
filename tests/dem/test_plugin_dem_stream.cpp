// dem.device's collision_stream: the collision log written to <output>/<node>.collisions.h5 as
// the run goes. The file's rows must be the table's rows of the same run without streaming, bit
// for bit and in order (the statistics window applied as the rows come); the table keeps its meta
// and no rows; every other table is unchanged; what cannot be combined with it is refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "dem_plugin_support.hpp"
#include "h5_columns.hpp"
#include "plugin_test_support.hpp"

namespace {

using dem_test::device;
using dem_test::param;
using maic::Table;
using maic::Value;
using maic_test::contains;
using maic_test::TempDir;
namespace fs = std::filesystem;

// 300 hosts settling and colliding; the statistics window (the last 4 ms of 8) drops the rows
// of the first half as they are streamed.
Value::Map bed() {
  Value::Map p = dem_test::settling_bed(300);
  p.emplace_back("stats_window", Value("4 ms"));
  return p;
}

std::map<std::string, maic::Datum> run(const Value::Map& p, const fs::path& out) {
  fs::create_directories(out);  // the core makes the output folder before anything runs
  maic::InvokeOptions o;
  o.output_dir = out;
  o.seed = 5;
  return maic::invoke(device(), p, {}, o);
}

TEST(DemDeviceStream, TheFileHoldsTheTablesRowsAndEveryOtherTableIsUnchanged) {
  TempDir dir("dem_stream");
  Value::Map streamed = bed();
  param(streamed, "collision_stream") = Value(true);
  const auto plain = run(bed(), dir.path() / "plain");
  const auto out = run(streamed, dir.path() / "streamed");
  const Table& want = std::get<Table>(plain.at("collisions"));
  ASSERT_GT(want.rows(), 40u) << "too few collisions to test the stream";
  const fs::path file = dir.path() / "streamed/dem.device.collisions.h5";
  ASSERT_TRUE(fs::exists(file));
  EXPECT_FALSE(fs::exists(file.string() + ".part"));
  maic_test::expect_file_holds(file, "collisions", want);
  // the table: no rows, the same meta, and where the rows went
  const Table& col = std::get<Table>(out.at("collisions"));
  EXPECT_EQ(col.rows(), 0u);
  EXPECT_EQ(col.meta.at("streamed_to"), file.string());
  EXPECT_EQ(col.meta.at("streamed_rows"), std::to_string(want.rows()));
  EXPECT_EQ(col.meta.at("window"), want.meta.at("window"));
  for (const auto& [port, d] : plain)
    if (port != "collisions") EXPECT_TRUE(d == out.at(port)) << port;
}

TEST(DemDeviceStream, CheckpointsAndRestartsAreRefusedWithIt) {
  for (const auto& [other, value] :
       {std::pair{"checkpoint_every", "2 ms"}, std::pair{"restart_from", "x.checkpoint"}}) {
    Value::Map p = bed();
    param(p, "collision_stream") = Value(true);
    param(p, other) = Value(value);
    try {
      TempDir dir("dem_stream_refused");
      run(p, dir.path());
      ADD_FAILURE() << other << " was accepted";
    } catch (const maic::InputError& e) {
      EXPECT_TRUE(contains(e.message, std::string("cannot be combined with ") + other))
          << e.message;
    }
  }
}

}  // namespace

namespace {

// Through `maic`: validate warns that the CSV export of a streamed log will have no rows; run
// fails that node with the file's name and keeps the device's tables and the file.
TEST(DemDeviceStream, AConsumerOfTheRowsIsWarnedAtValidateAndRefusedAtRun) {
  TempDir dir("dem_stream_cli");
  dir.write("w.yaml",
            "maic: 1\nnodes:\n  device:\n    plugin: dem.device\n    params:\n"
            "      box: {x: 5 mm, y: 5 mm, z: 10 mm}\n"
            "      species: [{name: host, count: 100, radius: 200 um, density: 1190, "
            "stiffness: 100 N/m}]\n"
            "      insert_height: 4 mm\n      settle: 0 s\n      duration: 5 ms\n"
            "      time_step: 1 us\n      collision_stream: true\n"
            "  export:\n    plugin: io.write_csv\n    params: {path: c.csv}\n"
            "    inputs: {table: device.collisions}\n");
  const auto v = maic_test::run_maic("validate w.yaml", dir.path());
  EXPECT_EQ(v.status, 0) << v.output;
  EXPECT_TRUE(contains(v.output, "warning: export (io.write_csv): input 'table' will have no rows"))
      << v.output;
  const auto r = maic_test::run_maic("run w.yaml -o out -q", dir.path());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "input 'table' has no rows: its device node streamed them to"))
      << r.output;
  EXPECT_TRUE(fs::exists(dir.path() / "out/device.collisions.h5"));
  EXPECT_FALSE(fs::exists(dir.path() / "out/c.csv"));
  const auto shown = maic_test::run_maic("show out", dir.path());
  EXPECT_TRUE(contains(shown.output, "device.collisions: table, 0 rows")) << shown.output;
  // the counts are kept whole
  EXPECT_TRUE(contains(shown.output, "device.collision_counts: table,")) << shown.output;
  EXPECT_FALSE(contains(shown.output, "device.collision_counts: table, 0 rows")) << shown.output;
}

}  // namespace
