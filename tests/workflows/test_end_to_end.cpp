// workflows/maic_pmma_alumina.yaml, the README's main job, at a tiny size (fewer particles, a
// shorter run, a looser MD bracket): it runs, gives finite outputs in a physically sensible
// order, and a second run with the same seed gives identical results.h5 datasets.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "hdf5_store.hpp"
#include "plugin_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using maic::Scalar;
using maic::Table;

using maic_test::read_text;
using maic_test::replace_once;

std::string tiny_workflow() {
  std::string w = read_text(fs::path(MAIC_SOURCE_DIR) / "workflows/maic_pmma_alumina.yaml");
  replace_once(w, "count: 16,", "count: 6,");
  replace_once(w, "count: 400,", "count: 150,");
  replace_once(w, "duration: 50 ms", "duration: 10 ms");
  replace_once(w, "stats_window: 50 ms", "stats_window: 10 ms");
  return w;
}

const Table& table(const maic::h5::DatumMap& node, const std::string& port) {
  return std::get<Table>(node.at(port));
}

TEST(EndToEnd, PmmaAluminaTinyRunsAndRepeats) {
  maic_test::TempDir dir("maic_e2e");
  dir.write("e2e.yaml", tiny_workflow());
  const auto first = maic_test::run_maic("run e2e.yaml -o out1 -q", dir.path());
  ASSERT_EQ(first.status, 0) << first.output;
  const fs::path results = dir.path() / "out1/results.h5";

  const auto area = maic::h5::read_node(results, "coating_time");
  const double t_default = std::get<Scalar>(area.at("coating_time")).value;
  const Table& terms = table(area, "terms");
  EXPECT_TRUE(std::isfinite(t_default) && t_default > 0) << t_default;
  // Counting both host surfaces halves the thesis's count; 99 % coverage under random overlap
  // takes longer than the area-equivalent time.
  EXPECT_NEAR(terms.f64("coating_time")[0], 2 * terms.f64("coating_time")[1], 1e-9 * t_default);
  EXPECT_GT(terms.f64("time_to_99")[1], terms.f64("coating_time")[1]);

  // The headline: theta(t) rises monotonically, stays below the RSA jamming limit (the default
  // saturation) and inside its band; the band brackets the central curve.
  const auto coverage = maic::h5::read_node(results, "coverage");
  const Table& c = table(coverage, "coverage");
  ASSERT_GE(c.rows(), 3u);
  for (std::size_t i = 0; i < c.rows(); ++i) {
    EXPECT_GT(c.f64("theta")[i], 0);
    EXPECT_LT(c.f64("theta")[i], 0.547);
    EXPECT_LE(c.f64("theta_low")[i], c.f64("theta")[i] + 1e-12);
    EXPECT_GE(c.f64("theta_high")[i], c.f64("theta")[i] - 1e-12);
    if (i > 0) {
      EXPECT_GE(c.f64("theta")[i], c.f64("theta")[i - 1]);
    }
  }
  const Table& head = table(coverage, "headline");
  EXPECT_EQ(head.str("quantity").back(), "attainable coverage (t -> infinity)");
  const auto kinetic = maic::h5::read_node(results, "kinetic");
  const double t_kin = std::get<Scalar>(kinetic.at("coating_time")).value;
  EXPECT_TRUE(std::isfinite(t_kin) && t_kin > 0) << t_kin;

  // The same seed again, without the cache: identical datasets.
  const auto second = maic_test::run_maic("run e2e.yaml -o out2 -q --no-cache", dir.path());
  ASSERT_EQ(second.status, 0) << second.output;
  for (const char* node : {"sticking", "device", "adhesion", "coating_time", "coverage", "kinetic"})
    EXPECT_EQ(maic::h5::read_node(results, node),
              maic::h5::read_node(dir.path() / "out2/results.h5", node))
        << node;
}

}  // namespace

namespace {

// Issue 8 made `maic validate` warn that the main job's sticking criterion came from LJ particles
// ~100x smaller than its 200 nm guest. Issue 13: the guest is judged by the continuum sticking
// law (impact.sticking_law), whose declared range (from the size the MD ladder confirms it at,
// upwards) holds the guest, so the same machinery now finds nothing to warn about.
TEST(Workflows, ValidateFindsTheGuestInsideTheStickingLawsRange) {
  const auto r = maic_test::run_maic("validate workflows/maic_pmma_alumina.yaml", MAIC_SOURCE_DIR);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_FALSE(maic_test::contains(r.output, "guest diameters are, for the sticking criterion"))
      << r.output;
  EXPECT_FALSE(maic_test::contains(r.output, "104x above")) << r.output;
}

TEST(Workflows, EveryShippedWorkflowValidates) {
  int n = 0;
  for (const auto& f : fs::directory_iterator(fs::path(MAIC_SOURCE_DIR) / "workflows")) {
    if (f.path().extension() != ".yaml") continue;
#ifndef MAIC_HAS_LAMMPS
    if (f.path().filename().string().rfind("dem_lammps", 0) == 0) continue;  // not built here
#endif
    const auto r =
        maic_test::run_maic("validate '" + f.path().string() + "'", f.path().parent_path());
    EXPECT_EQ(r.status, 0) << f.path() << "\n" << r.output;
    ++n;
  }
  EXPECT_GE(n, 10);
}

}  // namespace
