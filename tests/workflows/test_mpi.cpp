// `mpirun -np 3 maic run` (issue 7): rank 0 schedules, ranks 1 and 2 run the node instances.
// The results.h5 datasets equal a serial run's with the same jobs and threads; the provenance
// adds the rank layout; an instance that throws on a worker is reported with its rank while the
// other nodes are saved; a rerun takes the finished instances from the cache.
#include <gtest/gtest.h>

#include <string>

#include "hdf5_store.hpp"
#include "mpi_run.hpp"
#include "plugin_test_support.hpp"

namespace {

using maic_test::contains;
namespace fs = std::filesystem;

// md.collision (4 instances, tiny) and dem.device (2 instances, two time steps).
std::string workflow(const std::string& dem_steps) {
  return "maic: 1\nname: mpi-sweep\nseed: 3\nnodes:\n"
         "  md:\n    plugin: md.collision\n"
         "    params: {molecules: 13, velocity: 100 m/s, steps: 300, window_steps: 100,\n"
         "             equilibration_steps: 200, max_extensions: 0, sample_every: 20}\n"
         "    sweep:\n      offset: [0, 0.25, 0.5, 0.75]\n"
         "  device:\n    plugin: dem.device\n    params:\n"
         "      box: {x: 4 mm, y: 4 mm, z: 8 mm}\n"
         "      species:\n"
         "        - {name: host, count: 30, radius: 0.4 mm, density: 1190, stiffness: 1000 N/m}\n"
         "      duration: 10 ms\n      settle: 5 ms\n"
         "    sweep:\n      time_step: " +
         dem_steps + "\n";
}

using maic_test::run_mpi;

TEST(Mpi, ThreeRanksGiveTheSerialDatasets) {
  maic_test::TempDir dir("maic_mpi_same");
  dir.write("w.yaml", workflow("[1 us, 0.5 us]"));
  const auto serial = maic_test::run_maic("run w.yaml -o serial -j 2 -t 2 -q", dir.path());
  ASSERT_EQ(serial.status, 0) << serial.output;
  const auto par = run_mpi("run w.yaml -o par -q", dir.path());
  ASSERT_EQ(par.status, 0) << par.output;
  for (const char* node : {"md", "device"})
    EXPECT_EQ(maic::h5::read_node(dir.path() / "serial/results.h5", node),
              maic::h5::read_node(dir.path() / "par/results.h5", node))
        << node;
  const auto dump = maic_test::run_maic("show par md.outcome", dir.path());
  EXPECT_EQ(dump.status, 0);
  // the rank layout is in the provenance (h5dump: the attribute's text)
  const std::string cmd =
      "h5dump -a /provenance/mpi '" + (dir.path() / "par/results.h5").string() + "'";
  FILE* p = popen(cmd.c_str(), "r");
  std::string text;
  std::array<char, 4096> buf;
  while (p && std::fgets(buf.data(), static_cast<int>(buf.size()), p)) text += buf.data();
  if (p) pclose(p);
  EXPECT_TRUE(contains(text, "3 ranks: rank 0 schedules")) << text;
  // and which worker ran each instance: ranks 1 and 2 only (none came from the cache)
  const std::string ranks_cmd =
      "h5dump -d /provenance/instances/mpi_rank '" + (dir.path() / "par/results.h5").string() + "'";
  p = popen(ranks_cmd.c_str(), "r");
  std::string ranks;
  while (p && std::fgets(buf.data(), static_cast<int>(buf.size()), p)) ranks += buf.data();
  if (p) pclose(p);
  const auto data = ranks.find("DATA {");
  ASSERT_NE(data, std::string::npos) << ranks;
  std::string values = ranks.substr(data);
  values = values.substr(values.find('\n'));
  EXPECT_TRUE(contains(values, "1") || contains(values, "2")) << ranks;
  EXPECT_FALSE(contains(values, "-1") || contains(values, " 0,") || contains(values, " 3"))
      << ranks;
}

// The instance that throws is testkit.fail's second (a failure only the run can meet: what
// validate can refuse, such as a time step above the stability bound, stops the run before it
// starts).
TEST(Mpi, AnInstanceThatThrowsIsReportedTheRestIsSavedAndTheRerunResumes) {
  maic_test::TempDir dir("maic_mpi_fail");
  dir.write("w.yaml", workflow("[1 us, 0.5 us]") +
                          "  boom:\n    plugin: testkit.fail\n    params: {message: runtime}\n"
                          "    sweep:\n      fail: [false, true]\n");
  const std::string plugins = " --plugin-path '" MAIC_TESTKIT_DIR "'";
  const auto first = run_mpi("run w.yaml -o out" + plugins, dir.path());
  EXPECT_NE(first.status, 0) << first.output;
  EXPECT_TRUE(contains(first.output, "'boom' (testkit.fail): boom[1]: runtime")) << first.output;
  EXPECT_TRUE(contains(first.output, "(on MPI rank ")) << first.output;
  // the md node finished and is in results.h5
  const auto md = maic::h5::read_node(dir.path() / "out/results.h5", "md");
  EXPECT_EQ(std::get<maic::Table>(md.at("outcome")).rows(), 4u);
  // the rerun takes md, device and boom[0] from the cache and fails boom[1] again
  const auto second = run_mpi("run w.yaml -o out" + plugins, dir.path());
  EXPECT_TRUE(contains(second.output, "[md] reused")) << second.output;
  EXPECT_TRUE(contains(second.output, "[device] reused")) << second.output;
  EXPECT_TRUE(contains(second.output, "boom[1]: runtime")) << second.output;
}

// A plugin that kills its process (here: abort) on a worker rank loses that instance only: the
// worker ran it in a child process, reports it lost with the signal, and serves the next one.
TEST(Mpi, AnInstanceWhoseProcessDiesIsReportedLostAndTheRunGoesOn) {
  maic_test::TempDir dir("maic_mpi_crash");
  dir.write("w.yaml",
            "maic: 1\nnodes:\n  ok:\n    plugin: testkit.fail\n    params: {fail: false}\n"
            "    sweep:\n      message: [a, b, c]\n"
            "  crash:\n    plugin: testkit.fail\n    params: {fail: false}\n"
            "    sweep:\n      crash: [false, true]\n");
  const auto r = run_mpi("run w.yaml -o out --plugin-path '" MAIC_TESTKIT_DIR "'", dir.path());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "crash[1]")) << r.output;
  EXPECT_TRUE(contains(r.output, "died (signal 6")) << r.output;
  const auto ok = maic::h5::read_node(dir.path() / "out/results.h5", "ok");
  EXPECT_EQ(std::get<maic::Table>(ok.at("out")).rows(), 3u);
}

// A sampled design (Latin hypercube) under mpirun gives the serial run's datasets: the draws come
// from the workflow's seed before anything runs, whichever rank runs which point.
TEST(Mpi, ASampledDesignGivesTheSerialDatasets) {
  maic_test::TempDir dir("maic_mpi_sample");
  dir.write(
      "s.yaml",
      "maic: 1\nseed: 5\nnodes:\n  src:\n    plugin: testkit.source\n    params: {rows: 3}\n"
      "    sample:\n      design: lhs\n      points: 6\n      params:\n"
      "        scale: {uniform: [1 mm, 3 mm]}\n        mode: {choice: [fast, careful]}\n"
      "  total:\n    plugin: testkit.sum\n    foreach: src\n    inputs: {samples: src.samples}\n");
  const std::string plugins = " --plugin-path '" MAIC_TESTKIT_DIR "'";
  const auto serial =
      maic_test::run_maic("run s.yaml -o serial -j 2 -t 2 -q" + plugins, dir.path());
  ASSERT_EQ(serial.status, 0) << serial.output;
  const auto par = run_mpi("run s.yaml -o par -q" + plugins, dir.path());
  ASSERT_EQ(par.status, 0) << par.output;
  for (const char* node : {"src", "total"})
    EXPECT_EQ(maic::h5::read_node(dir.path() / "serial/results.h5", node),
              maic::h5::read_node(dir.path() / "par/results.h5", node))
        << node;
}

}  // namespace

namespace {

// The workflow's own design across two nodes (design.hpp) under mpirun: the repeated points are
// not sent to a worker, and the datasets equal the serial run's.
TEST(Mpi, AWorkflowDesignGivesTheSerialDatasets) {
  maic_test::TempDir dir("maic_mpi_design");
  dir.write("d.yaml",
            "maic: 1\nseed: 5\nsample:\n  design: saltelli\n  points: 4\n  params:\n"
            "    src.scale: {uniform: [1 m, 3 m]}\n    sc.factor: {uniform: [1, 3]}\n"
            "nodes:\n  src:\n    plugin: testkit.source\n    params: {rows: 3}\n"
            "  sc:\n    plugin: testkit.scale\n    inputs: {length: src.total}\n");
  const std::string plugins = " --plugin-path '" MAIC_TESTKIT_DIR "'";
  const auto serial =
      maic_test::run_maic("run d.yaml -o serial -j 2 -t 2 -q" + plugins, dir.path());
  ASSERT_EQ(serial.status, 0) << serial.output;
  const auto par = run_mpi("run d.yaml -o par -q" + plugins, dir.path());
  ASSERT_EQ(par.status, 0) << par.output;
  for (const char* node : {"src", "sc"})
    EXPECT_EQ(maic::h5::read_node(dir.path() / "serial/results.h5", node),
              maic::h5::read_node(dir.path() / "par/results.h5", node))
        << node;
}

}  // namespace
