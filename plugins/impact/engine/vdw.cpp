#include "engine/vdw.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "engine/contact_mechanics.hpp"
#include "maic/contact/van_der_waals.hpp"

namespace maic::impact {
namespace {

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(what);
}

void require_hamaker_gap(double A, double z) {
  require(A >= 0 && std::isfinite(A), "vdw: Hamaker constant must be >= 0 and finite");
  require(z > 0 && std::isfinite(z), "vdw: separation z must be positive and finite");
}

}  // namespace

double vdw_sphere_sphere(double A, double R1, double R2, double z) {
  require_hamaker_gap(A, z);
  require(R1 > 0 && R2 > 0, "vdw_sphere_sphere: radii must be positive");
  return contact::hamaker_sphere_sphere_force(A, R1, R2, z);  // R2 = kFlat: a plane
}

double vdw_sphere_plane(double A, double R, double z) {
  return vdw_sphere_sphere(A, R, kFlat, z);
}

double vdw_deformed_contact(double A, double rho, double z) {
  require_hamaker_gap(A, z);
  require(rho >= 0 && std::isfinite(rho), "vdw_deformed_contact: rho must be >= 0");
  return A * rho * rho / (6 * z * z * z);
}

double vdw_total(double A, double R1, double R2, double z, double rho) {
  return vdw_sphere_sphere(A, R1, R2, z) + vdw_deformed_contact(A, rho, z);
}

double hamaker_combined(double A1, double A2) {
  require(A1 >= 0 && A2 >= 0, "hamaker_combined: Hamaker constants must be >= 0");
  return std::sqrt(A1 * A2);
}

double hamaker_from_surface_energy(double gamma_d, double D0) {
  require(gamma_d >= 0 && D0 > 0, "hamaker_from_surface_energy: need gamma_d >= 0, D0 > 0");
  return 24 * std::numbers::pi * D0 * D0 * gamma_d;
}

double work_of_adhesion(double g1d, double g1p, double g2d, double g2p) {
  require(g1d >= 0 && g1p >= 0 && g2d >= 0 && g2p >= 0,
          "work_of_adhesion: surface energy components must be >= 0");
  return 2 * std::sqrt(g1d * g2d) + 2 * std::sqrt(g1p * g2p);
}

}  // namespace maic::impact
