#include "engine/granular_coeffs.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace maic::dem_lammps {

double tsuji_alpha(double e) {
  // pair_granular.cpp coeff(), the same coefficients in fix_wall_gran.cpp init()
  return 1.2728 - 4.2783 * e + 11.087 * e * e - 22.348 * e * e * e + 27.467 * std::pow(e, 4) -
         18.022 * std::pow(e, 5) + 4.8218 * std::pow(e, 6);
}

double tsuji_input_for(double c) {
  const double lo = tsuji_alpha(1.0), hi = tsuji_alpha(0.0);
  if (!(c >= lo && c <= hi)) {
    std::ostringstream os;
    os << "dem.lammps: a normal damping coefficient of " << c
       << " (sqrt(5) beta) lies outside what LAMMPS's damping tsuji can give, [" << lo << ", " << hi
       << "]: choose a restitution that gives one inside";
    throw std::invalid_argument(os.str());
  }
  double a = 0.0, b = 1.0;  // tsuji_alpha(a) >= c >= tsuji_alpha(b)
  for (int k = 0; k < 200 && b - a > 1e-16; ++k) {
    const double m = 0.5 * (a + b);
    (tsuji_alpha(m) >= c ? a : b) = m;
  }
  return 0.5 * (a + b);
}

namespace {

GranularCoeffs common(const dem::PairCoeffs& c, double poisson) {
  if (!(poisson >= 0.0 && poisson < 0.5))
    throw std::invalid_argument("dem.lammps: poisson must lie in [0, 0.5)");
  GranularCoeffs g;
  g.poisson = poisson;
  g.kt = 8.0 * c.g_eff;
  g.x_gammat = std::sqrt(4.0 * c.g_eff / c.e_eff);
  g.friction = c.friction;
  const double alpha = std::sqrt(5.0) * c.beta;
  g.elastic = alpha == 0.0;
  g.damping = g.elastic ? 0.0 : tsuji_input_for(alpha);
  return g;
}

}  // namespace

GranularCoeffs pair_granular(const dem::PairCoeffs& c, double poisson) {
  GranularCoeffs g = common(c, poisson);
  g.youngs = 2.0 * (1.0 - poisson * poisson) * c.e_eff;
  return g;
}

GranularCoeffs wall_granular(const dem::PairCoeffs& c, double poisson) {
  GranularCoeffs g = common(c, poisson);
  g.youngs = 2.0 * (1.0 - poisson) * c.e_eff;
  return g;
}

std::string granular_keywords(const GranularCoeffs& g) {
  std::ostringstream os;
  os.precision(17);
  os << "hertz/material " << g.youngs << ' ' << g.damping << ' ' << g.poisson
     << " tangential mindlin " << g.kt << ' ' << g.x_gammat << ' ' << g.friction << " damping "
     << (g.elastic ? "velocity" : "tsuji");
  return os.str();
}

}  // namespace maic::dem_lammps
