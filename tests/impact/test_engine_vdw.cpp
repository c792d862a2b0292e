// Van der Waals forces, Hamaker constants and the work of adhesion (engine/vdw.hpp). Expected
// values come from the thesis/ERRATA printed numbers, from hand evaluation, or from an
// independent Derjaguin integration, never from the code under test.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "engine/contact_mechanics.hpp"
#include "engine/vdw.hpp"

namespace maic::impact {
namespace {

using std::numbers::pi;

constexpr double kApmma = 8.442e-20;  // J, thesis sec. 4.4.1 (2.1e-21 x 40.2)
constexpr double kAalumina = 14e-20;  // J, thesis sec. 4.4.1 (literature)
constexpr double kRguest = 100e-9;    // m, alumina guest radius (ch. 3)
constexpr double kRhost = 100e-6;     // m, PMMA host radius

TEST(EngineVdw, CombinedHamakerIsThesisA12) {
  EXPECT_NEAR(hamaker_combined(kApmma, kAalumina), 1.087e-19, 0.0005e-19);  // sec. 4.4.1
  EXPECT_DOUBLE_EQ(hamaker_combined(3e-20, 3e-20), 3e-20);  // like with like is itself
}

TEST(EngineVdw, SphereSphereGivesThesisForces) {
  const double A12 = hamaker_combined(kApmma, kAalumina);
  // Thesis sec. 4.4.1 prints 1.13e-8 N and 6.65e-8 N; ERRATA §4 gives 1.1313e-8 and 6.6487e-8.
  EXPECT_NEAR(vdw_sphere_sphere(A12, kRguest, kRhost, 4e-10), 1.131e-8, 0.0005e-8);
  EXPECT_NEAR(vdw_sphere_sphere(A12, kRguest, kRhost, 1.65e-10), 6.649e-8, 0.0005e-8);
}

TEST(EngineVdw, SphereSphereLimits) {
  const double A = 1e-19, R = 1e-6, z = 4e-10;
  // Equal spheres: A R/(12 z^2) (thesis text after eq 4.3).
  EXPECT_NEAR(vdw_sphere_sphere(A, R, R, z), A * R / (12 * z * z), 1e-15 * A * R / (z * z));
  // A sphere on a flat (R2 = infinity) is eq 4.4, and a huge sphere approaches it.
  const double plane = A * R / (6 * z * z);
  EXPECT_NEAR(vdw_sphere_plane(A, R, z), plane, 1e-15 * plane);
  EXPECT_NEAR(vdw_sphere_sphere(A, R, kFlat, z), plane, 1e-15 * plane);
  EXPECT_NEAR(vdw_sphere_sphere(A, R, 1e6 * R, z), plane, 2e-6 * plane);
  // Inverse-square in the gap.
  EXPECT_NEAR(vdw_sphere_plane(A, R, 2 * z), plane / 4, 1e-15 * plane);
}

TEST(EngineVdw, DeformedContactTermAtErrataJkrRadius) {
  // ERRATA §4: F_def (eq 4.47) at the JKR radius 5.720e-7 m and 4 Å is 9.26e-5 N.
  EXPECT_NEAR(vdw_deformed_contact(1.087e-19, 5.720e-7, 4e-10), 9.26e-5, 0.005e-5);
  EXPECT_EQ(vdw_deformed_contact(1e-19, 0, 4e-10), 0.0);
}

// Derjaguin: F = integral of 2 pi r p(h(r)) dr with the parallel-plate pressure
// p(h) = A/(6 pi h^3), over a sphere flattened to a circle of radius rho at gap z and curving
// away as h = z + (r^2 - rho^2)/(2R) outside it. The total must be the sphere term plus the
// flat-contact term, not the flat term alone (ERRATA M9).
double derjaguin_flattened_sphere(double A, double R, double z, double rho) {
  auto p = [A](double h) { return A / (6 * pi * h * h * h); };
  double force = pi * rho * rho * p(z);
  // Outside the circle, u = (r^2 - rho^2)/(2R) makes 2 pi r dr = 2 pi R du; integrate over ln u.
  const double x0 = std::log(1e-10 * z), x1 = std::log(1e10 * z);
  const int n = 20000;  // even, Simpson
  const double dx = (x1 - x0) / n;
  double sum = 0;
  for (int i = 0; i <= n; ++i) {
    const double u = std::exp(x0 + i * dx);
    const double f = 2 * pi * R * p(z + u) * u;
    sum += f * (i == 0 || i == n ? 1 : (i % 2 ? 4 : 2));
  }
  return force + sum * dx / 3;
}

TEST(EngineVdw, TotalIsDerjaguinIntegralOfFlattenedSphere) {
  const double A = 1.087e-19, R = 99.9e-9, z = 4e-10;
  for (double rho : {0.0, 2e-9, 2e-8, 1e-7}) {
    SCOPED_TRACE(rho);
    const double expected = derjaguin_flattened_sphere(A, R, z, rho);
    EXPECT_NEAR(vdw_total(A, R, kFlat, z, rho), expected, 1e-6 * expected);
  }
  // Deformation must add to, not replace, the undeformed attraction.
  EXPECT_GT(vdw_total(A, R, kFlat, z, 2e-9), vdw_deformed_contact(A, 2e-9, z));
}

TEST(EngineVdw, HamakerFromSurfaceEnergy) {
  // The thesis's factor: 2.1e-21 J per mJ/m^2 is 24 pi D0^2 * 1e-3 with D0 = 0.1669 nm.
  EXPECT_NEAR(24 * pi * std::pow(0.1669e-9, 2) * 1e-3, 2.1e-21, 0.001e-21);
  EXPECT_NEAR(hamaker_from_surface_energy(1e-3, kThesisHamakerCutoff), 2.1e-21, 0.001e-21);
  // Thesis A_PMMA = 2.1e-21 x 40.2 = 8.442e-20 J (total gamma); the dispersive 35.9 mJ/m^2
  // gives 7.539e-20 J (ERRATA §4); the argon value 2.1e-21 x 43 = 9.03e-20 J (ERRATA §5).
  EXPECT_NEAR(hamaker_from_surface_energy(40.2e-3, kThesisHamakerCutoff), 8.442e-20, 0.01e-20);
  EXPECT_NEAR(hamaker_from_surface_energy(35.9e-3, kThesisHamakerCutoff), 7.539e-20, 0.01e-20);
  EXPECT_NEAR(hamaker_from_surface_energy(43e-3, kThesisHamakerCutoff), 9.03e-20, 0.01e-20);
  // Israelachvili's own D0 = 0.165 nm, by hand: 24 pi (0.165e-9)^2 = 2.0527e-18 m^2.
  EXPECT_NEAR(hamaker_from_surface_energy(35.9e-3), 2.0527e-18 * 35.9e-3, 1e-4 * 7.37e-20);
}

TEST(EngineVdw, WorkOfAdhesionFromTable31) {
  // Table 3.1: PMMA gd 35.9, gp 4.3; alumina gd 100, gp 540 mJ/m^2. Thesis ch. 3: 0.21621 J/m^2.
  const double w = work_of_adhesion(35.9e-3, 4.3e-3, 100e-3, 540e-3);
  EXPECT_NEAR(w, 0.216207, 5e-7);
  EXPECT_DOUBLE_EQ(work_of_adhesion(100e-3, 540e-3, 35.9e-3, 4.3e-3), w);  // symmetric
  // Dupré for a solid against itself: w = 2 gamma (no interface energy).
  EXPECT_NEAR(work_of_adhesion(30e-3, 10e-3, 30e-3, 10e-3), 2 * 40e-3, 1e-15);
  // The 519.5 mJ/m^2 of sec. 4.4.1 does not follow from Table 3.1 (ERRATA I35).
  EXPECT_GT(std::abs(w - 0.5195), 0.3);
}

TEST(EngineVdw, ScalesWithLengthAtFixedStress) {
  // Scale every length by s with stresses fixed: energies go as s^3 (Hamaker), energies per
  // area as s; every force must then go as s^2.
  const double A = 1e-19, R1 = 1e-7, R2 = 1e-4, z = 4e-10, rho = 3e-8, g = 0.04, D0 = 0.165e-9;
  for (double s : {1e-2, 7.0, 1e3}) {
    SCOPED_TRACE(s);
    const double A_s = A * s * s * s;
    const double f = vdw_total(A, R1, R2, z, rho);
    EXPECT_NEAR(vdw_total(A_s, s * R1, s * R2, s * z, s * rho), s * s * f, 1e-12 * s * s * f);
    const double d = vdw_deformed_contact(A, rho, z);
    EXPECT_NEAR(vdw_deformed_contact(A_s, s * rho, s * z), s * s * d, 1e-12 * s * s * d);
    const double h = hamaker_from_surface_energy(g, D0);
    EXPECT_NEAR(hamaker_from_surface_energy(s * g, s * D0), s * s * s * h, 1e-12 * s * s * s * h);
  }
}

TEST(EngineVdw, RejectsUnphysicalInput) {
  EXPECT_THROW(vdw_sphere_sphere(1e-19, 1e-7, 1e-4, 0), std::invalid_argument);
  EXPECT_THROW(vdw_sphere_plane(1e-19, -1e-7, 4e-10), std::invalid_argument);
  EXPECT_THROW(vdw_deformed_contact(-1e-19, 1e-8, 4e-10), std::invalid_argument);
  EXPECT_THROW(hamaker_combined(-1, 1), std::invalid_argument);
  EXPECT_THROW(work_of_adhesion(-1e-3, 0, 0, 0), std::invalid_argument);
}

}  // namespace
}  // namespace maic::impact
