// MPI-parallel nodes (issue 19 part 2): under `mpirun -np N maic run` an instance of a
// Component::mpi_parallel component runs on a group of worker ranks with a communicator of its
// own (testmpi.ranks reduces over it), the node's `ranks:` or all N - 1 workers; the provenance
// records how many; a rank count the run cannot give is refused before anything runs.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "hdf5_store.hpp"
#include "mpi_run.hpp"
#include "plugin_test_support.hpp"

namespace {

using maic_test::contains;
using maic_test::run_mpi;
namespace fs = std::filesystem;

const std::string kPlugins = " --plugin-path '" MAIC_TESTKIT_DIR "'";

// r: every worker; s: `ranks` of them (s_extra: more of its params).
std::string workflow(const std::string& s_ranks, const std::string& s_extra = "") {
  return "maic: 1\nname: ranks\nnodes:\n"
         "  r:\n    plugin: testmpi.ranks\n    params: {value: 2}\n"
         "  s:\n    plugin: testmpi.ranks\n" +
         (s_ranks.empty() ? "" : "    ranks: " + s_ranks + "\n") + "    params: {value: 3" +
         s_extra + "}\n";
}

double scalar(const fs::path& results, const std::string& node, const std::string& port) {
  return std::get<maic::Scalar>(maic::h5::read_node(results, node).at(port)).value;
}

// The values of an integer dataset of results.h5, as h5dump prints them ("3, 2").
std::string dataset_text(const fs::path& results, const std::string& path) {
  const std::string cmd = "h5dump -d " + path + " '" + results.string() + "'";
  FILE* p = popen(cmd.c_str(), "r");
  std::string text;
  std::array<char, 4096> buf;
  while (p && std::fgets(buf.data(), static_cast<int>(buf.size()), p)) text += buf.data();
  if (p) pclose(p);
  const auto data = text.find("(0): ");
  return data == std::string::npos ? text : text.substr(data + 5, text.find('\n', data) - data - 5);
}

TEST(MpiRanks, AParallelNodeRunsOnItsRanksAndARerunGivesTheSameBytes) {
  maic_test::TempDir dir("maic_mpi_ranks");
  dir.write("w.yaml", workflow("2"));
  const auto run = run_mpi("run w.yaml -o a --no-cache" + kPlugins, dir.path(), 4);
  ASSERT_EQ(run.status, 0) << run.output;
  const fs::path a = dir.path() / "a/results.h5";
  // r on the three workers: 2 * (1 + 2 + 3); s on two: 3 * (1 + 2); the first rank's outputs
  EXPECT_EQ(scalar(a, "r", "ranks"), 3.0);
  EXPECT_EQ(scalar(a, "r", "sum"), 12.0);
  EXPECT_EQ(scalar(a, "s", "ranks"), 2.0);
  EXPECT_EQ(scalar(a, "s", "sum"), 9.0);
  EXPECT_EQ(scalar(a, "s", "first"), 1.0);
  EXPECT_EQ(dataset_text(a, "/provenance/instances/mpi_ranks"), "3, 2");
  // the first rank's progress reaches the terminal; the other ranks' warnings are not kept
  EXPECT_TRUE(contains(run.output, "reduced")) << run.output;
  EXPECT_FALSE(contains(run.output, "a warning from rank")) << run.output;
  const auto again = run_mpi("run w.yaml -o b --no-cache -q" + kPlugins, dir.path(), 4);
  ASSERT_EQ(again.status, 0) << again.output;
  for (const char* node : {"r", "s"})
    EXPECT_EQ(maic::h5::read_node(a, node), maic::h5::read_node(dir.path() / "b/results.h5", node))
        << node;
}

// Two instances of a swept node, two ranks each, on four workers: two disjoint groups, which may
// form at the same time (MPI_Comm_create_group over each group alone).
TEST(MpiRanks, TheInstancesOfASweepRunOnGroupsOfTheirOwn) {
  maic_test::TempDir dir("maic_mpi_ranks_sweep");
  dir.write("w.yaml",
            "maic: 1\nnodes:\n  s:\n    plugin: testmpi.ranks\n    ranks: 2\n"
            "    sweep:\n      value: [1, 10]\n");
  const auto r = run_mpi("run w.yaml -o out --no-cache -q" + kPlugins, dir.path(), 5);
  ASSERT_EQ(r.status, 0) << r.output;
  const auto s = maic::h5::read_node(dir.path() / "out/results.h5", "s");
  const maic::Table& ranks = std::get<maic::Table>(s.at("ranks"));
  const maic::Table& sum = std::get<maic::Table>(s.at("sum"));
  EXPECT_EQ(ranks.f64("ranks"), (std::vector<double>{2, 2}));
  EXPECT_EQ(sum.f64("sum"), (std::vector<double>{3, 30}));  // value * (1 + 2)
  EXPECT_EQ(dataset_text(dir.path() / "out/results.h5", "/provenance/instances/mpi_ranks"), "2, 2");
}

// The rank count is part of the cache key: the same node on fewer ranks is computed again.
TEST(MpiRanks, AnotherRankCountIsNotTakenFromTheCache) {
  maic_test::TempDir dir("maic_mpi_ranks_cache");
  dir.write("w.yaml", workflow("2"));
  ASSERT_EQ(run_mpi("run w.yaml -o a -q" + kPlugins, dir.path(), 4).status, 0);
  const auto same = run_mpi("run w.yaml -o b" + kPlugins, dir.path(), 4);
  EXPECT_TRUE(contains(same.output, "[s] reused")) << same.output;
  dir.write("w.yaml", workflow("1"));
  const auto fewer = run_mpi("run w.yaml -o c" + kPlugins, dir.path(), 4);
  ASSERT_EQ(fewer.status, 0) << fewer.output;
  EXPECT_FALSE(contains(fewer.output, "[s] reused")) << fewer.output;
  EXPECT_EQ(scalar(dir.path() / "c/results.h5", "s", "ranks"), 1.0);
}

TEST(MpiRanks, MoreRanksThanTheWorkersAreRefusedBeforeAnythingRuns) {
  maic_test::TempDir dir("maic_mpi_ranks_big");
  dir.write("w.yaml", workflow("5"));
  const auto r = run_mpi("run w.yaml -o out" + kPlugins, dir.path(), 4);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(contains(r.output,
                       "w.yaml:9:12: node 's' asks for ranks: 5, more than the 3 "
                       "worker ranks of this run"))
      << r.output;
  EXPECT_TRUE(contains(r.output, "nothing was run")) << r.output;
  EXPECT_FALSE(fs::exists(dir.path() / "out/results.h5"));
}

// A failure on a rank other than the first fails the node with that rank's message; the other
// node is saved.
TEST(MpiRanks, AFailureOnAnotherRankOfTheGroupFailsTheNode) {
  maic_test::TempDir dir("maic_mpi_ranks_fail");
  dir.write("w.yaml", workflow("2", ", fail_on_rank: 1"));
  const auto r = run_mpi("run w.yaml -o out --no-cache" + kPlugins, dir.path(), 4);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "testmpi.ranks fails on its rank 1 (on MPI rank 2)")) << r.output;
  EXPECT_EQ(scalar(dir.path() / "out/results.h5", "r", "ranks"), 3.0);
}

// Without worker ranks an MPI-parallel node runs on one process; asking for more is refused.
TEST(MpiRanks, WithoutWorkersANodeRunsOnOneProcessAndMoreRanksAreRefused) {
  maic_test::TempDir dir("maic_mpi_ranks_serial");
  dir.write("one.yaml", workflow(""));
  const auto plain =
      maic_test::run_maic("run one.yaml -o plain --no-cache -q" + kPlugins, dir.path());
  ASSERT_EQ(plain.status, 0) << plain.output;
  EXPECT_EQ(scalar(dir.path() / "plain/results.h5", "r", "ranks"), 1.0);
  // mpirun -np 1: the core's MPI, the component on MPI_COMM_SELF
  const auto np1 = run_mpi("run one.yaml -o np1 --no-cache -q" + kPlugins, dir.path(), 1);
  ASSERT_EQ(np1.status, 0) << np1.output;
  EXPECT_EQ(scalar(dir.path() / "np1/results.h5", "s", "sum"), 3.0);
  dir.write("two.yaml", workflow("2"));
  const auto two = maic_test::run_maic("run two.yaml -o two" + kPlugins, dir.path());
  EXPECT_EQ(two.status, 2) << two.output;
  EXPECT_TRUE(contains(two.output,
                       "two.yaml:9:12: node 's' asks for ranks: 2, which needs "
                       "`mpirun -np 3 maic run` or more"))
      << two.output;
  EXPECT_FALSE(fs::exists(dir.path() / "two/results.h5"));
}

#ifdef MAIC_HAS_LAMMPS
// dem_lammps.device on two worker ranks (LAMMPS's domain decomposition over the group): the
// provenance says two, a rerun gives the same bytes, and the collision log agrees with the
// serial run's (here it even equals it: the bed is dilute and a sphere rarely has two contacts
// at once, so the order of a force sum, which the decomposition changes, does not enter).
TEST(MpiRanks, DemLammpsRunsOnTwoRanksReproducibly) {
  maic_test::TempDir dir("maic_mpi_ranks_lammps");
  dir.write("bed.yaml",
            "maic: 1\nname: bed\nseed: 2\nnodes:\n  lammps:\n    plugin: dem_lammps.device\n"
            "    params:\n      box: {x: 1 cm, y: 1 cm, z: 2 cm}\n"
            "      species:\n        - {name: glass, count: 200, radius: 0.5 mm, density: 2500,\n"
            "           youngs_modulus: 10 MPa, poisson_ratio: 0.3, restitution: 0.6,\n"
            "           friction: 0.4}\n"
            "      contact_model: hertz_mindlin\n      wall_youngs_modulus: 10 MPa\n"
            "      wall_poisson_ratio: 0.3\n      gravity: 9.81 m/s^2\n"
            "      insert_height: 1 cm\n      settle: 0 s\n      duration: 40 ms\n"
            "      time_step: 1 us\n      sample_every: 10 ms\n");
  const auto serial = maic_test::run_maic("run bed.yaml -o serial --no-cache -q", dir.path());
  ASSERT_EQ(serial.status, 0) << serial.output;
  const auto a = run_mpi("run bed.yaml -o a --no-cache -q", dir.path(), 3);
  ASSERT_EQ(a.status, 0) << a.output;
  const auto b = run_mpi("run bed.yaml -o b --no-cache -q", dir.path(), 3);
  ASSERT_EQ(b.status, 0) << b.output;
  EXPECT_EQ(dataset_text(dir.path() / "a/results.h5", "/provenance/instances/mpi_ranks"), "2");
  const auto on_two = maic::h5::read_node(dir.path() / "a/results.h5", "lammps");
  EXPECT_EQ(on_two, maic::h5::read_node(dir.path() / "b/results.h5", "lammps"));
  const auto n1 = static_cast<double>(
      std::get<maic::Table>(
          maic::h5::read_node(dir.path() / "serial/results.h5", "lammps").at("collisions"))
          .rows());
  const auto n2 = static_cast<double>(std::get<maic::Table>(on_two.at("collisions")).rows());
  ASSERT_GT(n1, 100.0);
  EXPECT_LT(std::abs(n1 - n2), 3.0 * std::sqrt(n1 + n2)) << n1 << " vs " << n2;
}
#endif

}  // namespace
