#include "engine/contact_area.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "maic/contact/spheres.hpp"

namespace maic::coating {

double host_host_patch_area(double F, double E, double nu, double D) {
  const double a = contact::hertz_contact_radius_identical_spheres(F, E, nu, D);
  return std::numbers::pi * a * a;
}

double patch_surfaces(PatchCount c) {
  return c == PatchCount::kBoth ? 2.0 : 1.0;
}

double area_coating_time(double total_patch_area, double window, std::size_t hosts, double D,
                         PatchCount count) {
  if (!(total_patch_area > 0) || !std::isfinite(total_patch_area))
    throw std::domain_error("area_coating_time: the total patch area must be > 0 and finite");
  if (!(window > 0) || !std::isfinite(window))
    throw std::invalid_argument("area_coating_time: the window must be > 0 and finite");
  if (hosts == 0 || !(D > 0))
    throw std::invalid_argument("area_coating_time: need hosts >= 1 and D > 0");
  const double host_surface = static_cast<double>(hosts) * std::numbers::pi * D * D;
  return window * host_surface / (patch_surfaces(count) * total_patch_area);
}

double random_overlap_coverage(double deposited_fraction) {
  if (!(deposited_fraction >= 0))
    throw std::invalid_argument("random_overlap_coverage: the deposited fraction must be >= 0");
  return -std::expm1(-deposited_fraction);
}

double time_to_coverage(double coverage, double area_time) {
  if (!(coverage >= 0 && coverage < 1))
    throw std::invalid_argument("time_to_coverage: the coverage must be in [0, 1)");
  return -std::log1p(-coverage) * area_time;
}

}  // namespace maic::coating
