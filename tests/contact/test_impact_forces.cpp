// A collision log's peak forces rebuilt by Hertz impact (maic/contact/impact_forces.hpp): each
// selected row gets hertz_impact's force with the E* of its two species' materials, the others
// 0; a pair's species may contain '-'; a bad row or a species without a material is an error
// that names the row, its pair and the value, or the pair and the species that have one.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "maic/contact/elastic.hpp"
#include "maic/contact/hertz_impact.hpp"
#include "maic/contact/impact_forces.hpp"

namespace maic::contact {
namespace {

const std::map<std::string, ElasticMaterial> kSpecies = {
    {"host", {"pmma", 3.3e9, 0.5}},  // thesis Table 3.1
    {"big-magnet", {"magnet", 160e9, 0.24}},
};

std::string error_of(const ImpactLog& log, const std::vector<std::size_t>& rows) {
  try {
    hertz_impact_forces(log, rows, kSpecies);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ImpactForces, EachSelectedRowIsAHertzImpactWithItsPairsModulus) {
  const std::vector<std::string> pair = {"host-host", "big-magnet-host", "host-host", "host-wall"};
  const std::vector<double> v = {0.1, 0.3, 0.2, 5.0}, m = {2e-9, 3e-9, 2e-9, 1},
                            R = {5e-5, 8e-5, 5e-5, 1};
  const ImpactLog log{pair, v, m, R};
  const RebuiltForces f = hertz_impact_forces(log, std::vector<std::size_t>{0, 1, 2}, kSpecies);
  ASSERT_EQ(f.force.size(), 4u);
  const double e_hh = reduced_modulus(3.3e9, 0.5, 3.3e9, 0.5);
  const double e_mh = reduced_modulus(160e9, 0.24, 3.3e9, 0.5);
  // by hand, independent of the library: 1/E* = 2 (1 - 0.5^2) / 3.3 GPa (a (1 - nu) slip gives
  // 3.3 GPa); Johnson (1985) eqs 11.22-11.23: delta = (15 m v^2 / (16 E* sqrt R))^(2/5),
  // F = 4/3 E* sqrt(R) delta^(3/2)
  EXPECT_DOUBLE_EQ(e_hh, 2.2e9);
  const double delta = std::pow(15.0 * 2e-9 * 0.01 / (16.0 * 2.2e9 * std::sqrt(5e-5)), 0.4);
  const double f0 = 4.0 / 3.0 * 2.2e9 * std::sqrt(5e-5) * std::pow(delta, 1.5);
  EXPECT_EQ(f.force[0], hertz_impact(0.1, 2e-9, 5e-5, e_hh).force);
  EXPECT_NEAR(f.force[0], f0, 1e-12 * f0);
  EXPECT_EQ(f.force[1], hertz_impact(0.3, 3e-9, 8e-5, e_mh).force);
  EXPECT_EQ(f.force[2], hertz_impact(0.2, 2e-9, 5e-5, e_hh).force);
  EXPECT_EQ(f.force[3], 0.0);  // not selected: no material needed
  ASSERT_EQ(f.moduli.size(), 2u);
  EXPECT_EQ(f.moduli[0].pair, "host-host");
  EXPECT_EQ(f.moduli[0].e_star, e_hh);
  EXPECT_EQ(f.moduli[1].pair, "big-magnet-host");
  EXPECT_EQ(f.moduli[1].material_a, "magnet");
  EXPECT_EQ(f.moduli[1].material_b, "pmma");
}

TEST(ImpactForces, ABadRowNamesItsPairAndValue) {
  const std::vector<std::string> pair = {"host-host", "host-host"};
  const std::vector<double> v = {0.1, 0.1}, m = {2e-9, -1}, R = {5e-5, 5e-5};
  const std::string e = error_of({pair, v, m, R}, {0, 1});
  EXPECT_NE(e.find("row 1 (pair 'host-host'): reduced_mass = -1 kg is outside the allowed range "
                   "(0, inf) kg"),
            std::string::npos)
      << e;
  const std::vector<double> fast = {0.1, NAN};
  EXPECT_NE(error_of({pair, fast, m, R}, {1}).find("normal_velocity = nan m/s"), std::string::npos);
}

TEST(ImpactForces, ASpeciesWithoutAMaterialNamesThePairAndTheKnownOnes) {
  const std::vector<std::string> pair = {"glass-host"};
  const std::vector<double> x = {1};
  try {
    hertz_impact_forces({pair, x, x, x}, std::vector<std::size_t>{0}, kSpecies);
    ADD_FAILURE() << "no material for glass";
  } catch (const MissingMaterial& e) {
    EXPECT_NE(std::string(e.what()).find("pair 'glass-host' (species with a material: "
                                         "big-magnet, host)"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace maic::contact
