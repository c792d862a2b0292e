// Van der Waals (Hamaker) attraction of two rigid spheres, for scales that compare a measured
// attraction with the continuum estimate (md's section 2.2 case). SI throughout: A in J, radii
// and separations in m, force in N (attractive, as a magnitude). Header-only.
// (impact's vdw_sphere_sphere, plugins/impact/engine/vdw.hpp, calls this one.)
#pragma once

#include <stdexcept>

#include "maic/contact/elastic.hpp"

namespace maic::contact {

// F = A R1 R2 / (6 D^2 (R1 + R2)) = A R_eff / (6 D^2) [N]; equal spheres R: A R / (12 D^2); a
// plane (R2 = kFlat, infinite): A R1 / (6 D^2). Hamaker 1937 (Physica 4:1058); thesis eqs 2.4
// (sec. 2.2), 4.3, 4.4, 4.46 (ERRATA M8). D is the surface-to-surface distance. Valid for D << R
// (Derjaguin limit), D above contact (~0.2-0.4 nm) and below retardation (~5 nm). Throws
// std::invalid_argument unless A >= 0 and R1, R2, D > 0.
inline double hamaker_sphere_sphere_force(double A, double R1, double R2, double D) {
  if (!(A >= 0.0) || !(R1 > 0.0) || !(R2 > 0.0) || !(D > 0.0))
    throw std::invalid_argument("contact: Hamaker force needs A >= 0 and R1, R2, D > 0");
  return A * effective_radius(R1, R2) / (6.0 * D * D);
}

}  // namespace maic::contact
