// The contact law's translation into LAMMPS's keywords (granular_coeffs.hpp), against LAMMPS's
// own formulas (pair_granular.cpp coeff() and mix_stiffnessE, fix_wall_gran.cpp's
// hertz/material, 29 Sep 2021), written out here as LAMMPS computes them.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/contact_hertz_mindlin.hpp"
#include "engine/device.hpp"
#include "engine/granular_coeffs.hpp"

using namespace maic;
using dem_lammps::tsuji_alpha;
using dem_lammps::tsuji_input_for;

TEST(LammpsCoeffs, TsujiInputGivesTheWantedDamping) {
  EXPECT_DOUBLE_EQ(tsuji_alpha(0.0), 1.2728);
  EXPECT_NEAR(tsuji_alpha(1.0), 3e-4, 1e-12);
  for (double c : {tsuji_alpha(1.0), 0.01, 0.3, 0.4935, 0.9, 1.2728}) {
    const double e = tsuji_input_for(c);
    EXPECT_GE(e, 0.0);
    EXPECT_LE(e, 1.0);
    EXPECT_NEAR(tsuji_alpha(e), c, 1e-13) << c;
  }
  EXPECT_THROW(tsuji_input_for(1.3), std::invalid_argument);
  EXPECT_THROW(tsuji_input_for(1e-5), std::invalid_argument);
  // passing e itself is not the law: e = 0.5 gives LAMMPS alpha 0.34, our exact damping needs
  // the c of x'' = -x^1.5 - c x^0.25 x' that rebounds at 0.5
  EXPECT_NEAR(tsuji_alpha(0.5), 0.3415, 1e-3);
  EXPECT_GT(dem::hertz_c_exact(0.5), 0.4);
}

TEST(LammpsCoeffs, ModuliMixAsLammpsMixesThem) {
  dem::PairCoeffs c;
  c.e_eff = 5.49e6;
  c.g_eff = 2.1e6;
  c.beta = dem::hertz_c_exact(0.6) / std::sqrt(5.0);
  c.friction = 0.4;
  const double nu = 0.3;
  const auto p = dem_lammps::pair_granular(c, nu);
  // pair_coeff I J hertz/material E e nu: E* = 1/((1-nu^2)/E + (1-nu^2)/E)
  EXPECT_NEAR(1.0 / (2.0 * (1.0 - nu * nu) / p.youngs), c.e_eff, 1e-9 * c.e_eff);
  const auto w = dem_lammps::wall_granular(c, nu);
  // fix wall/gran hertz/material: E/(2(1-nu)) (then times 4/3, as the pair's)
  EXPECT_NEAR(w.youngs / (2.0 * (1.0 - nu)), c.e_eff, 1e-9 * c.e_eff);
  EXPECT_DOUBLE_EQ(p.kt, 8.0 * c.g_eff);
  // LAMMPS's tangential damping x_gammat alpha sqrt(m* k_n) equals our
  // 2 sqrt(5/6) beta sqrt(8 G* a m*), with k_n = 4/3 E* a
  const double a = 1e-5, m = 2e-6;
  const double ours = 2.0 * std::sqrt(5.0 / 6.0) * c.beta * std::sqrt(8.0 * c.g_eff * a * m);
  const double theirs =
      p.x_gammat * tsuji_alpha(p.damping) * std::sqrt(m * 4.0 / 3.0 * c.e_eff * a);
  EXPECT_NEAR(theirs, ours, 1e-10 * ours);
  // and the normal: alpha sqrt(m* k_n) against 2 sqrt(5/6) beta sqrt(2 E* a m*)
  EXPECT_NEAR(tsuji_alpha(p.damping) * std::sqrt(m * 4.0 / 3.0 * c.e_eff * a),
              2.0 * std::sqrt(5.0 / 6.0) * c.beta * std::sqrt(2.0 * c.e_eff * a * m), 1e-10);
  EXPECT_EQ(dem_lammps::granular_keywords(p).rfind("hertz/material ", 0), 0u);
  c.beta = 0.0;
  EXPECT_TRUE(dem_lammps::pair_granular(c, nu).elastic);
  EXPECT_NE(
      dem_lammps::granular_keywords(dem_lammps::pair_granular(c, nu)).find("damping velocity"),
      std::string::npos);
}

TEST(LammpsCoeffs, RefusesWhatLammpsLacks) {
  dem::Params p;
  p.species = {dem::Species{}};
  p.model = dem::NormalModel::WaltonBraun;
  try {
    dem_lammps::check_supported(p);
    FAIL() << "walton_braun was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not in LAMMPS"), std::string::npos) << e.what();
  }
  p.model = dem::NormalModel::HertzMindlin;
  EXPECT_NO_THROW(dem_lammps::check_supported(p));
  p.species[0].dipole = 1e-4;  // magnets and a field: dem.device's formulas in the callback
  p.field.mode = dem::FieldMode::Solenoid;
  EXPECT_NO_THROW(dem_lammps::check_supported(p));
  p.hamaker = 1e-19;
  EXPECT_THROW(dem_lammps::check_supported(p), std::invalid_argument);
}
