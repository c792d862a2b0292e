// The shipped DEM workflows: `maic validate` accepts them (fast: nothing runs), and the magnet
// sizes of dem_magnets.yaml's size study keep the thesis's 1.6 g at constant magnetisation.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "dem_plugin_support.hpp"
#include "maic/units.hpp"

namespace {

int sh(const std::string& cmd, std::string* out) {
  FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
  std::array<char, 4096> buf{};
  std::string s;
  while (std::fgets(buf.data(), buf.size(), p)) s += buf.data();
  *out = s;
  return WEXITSTATUS(::pclose(p));
}

std::string workflow(const char* name) {
  return std::string(MAIC_SOURCE_DIR) + "/workflows/" + name;
}

TEST(DemWorkflows, ShippedWorkflowsValidate) {
  for (const char* name : {"dem_magnets.yaml", "dem_mixture.yaml", "dem_reproduction.yaml"}) {
    std::string log;
    EXPECT_EQ(sh(std::string(MAIC_EXE) + " validate " + workflow(name), &log), 0) << log;
    EXPECT_NE(log.find(": ok"), std::string::npos) << log;
  }
}

TEST(DemWorkflows, MagnetSizesKeepTheTotalMassAndTheMagnetisation) {
  std::ifstream in(workflow("dem_magnets.yaml"));
  std::stringstream text;
  text << in.rdbuf();
  const maic::Value wf = maic::parse_yaml_text(text.str(), "dem_magnets.yaml");
  const auto& sizes = wf.at("nodes").at("size").at("sweep").at("species").as_list();
  ASSERT_EQ(sizes.size(), 3u);
  for (const auto& list : sizes) {
    const maic::Value& s = list.as_list().at(0);
    const double r = s.at("radius").as_si(maic::dim::length);
    const double rho = s.at("density").as_si(maic::dim::density);
    const double m = s.at("dipole_moment").as_si(maic::dim::magnetic_moment);
    const double volume = 4.0 / 3.0 * dem_test::kPi * r * r * r;
    const double total = static_cast<double>(s.at("count").as_int()) * volume * rho;
    EXPECT_NEAR(total, 1.6e-3, 0.02 * 1.6e-3) << r;  // thesis sec. 4.3.1: 1.6 g
    // 0.26 emu for the 2.36 mm magnet: magnetisation m / V = 7.6e5 A/m
    EXPECT_NEAR(m / volume, 2.6e-4 / (4.0 / 3.0 * dem_test::kPi * std::pow(1.18e-3, 3)),
                0.01 * m / volume)
        << r;
  }
}

}  // namespace
