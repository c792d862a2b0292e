// Coating time by contact-area accumulation (thesis sec. 4.4.1): the host-host collisions of a
// window press guests into patches of Hertz contact area; the hosts are coated once the patches
// add up to their surface. SI throughout: forces in N, lengths in m, areas in m^2, times in s.
#pragma once

#include <cstddef>

namespace maic::coating {

// pi a^2 [m^2] of one host-host collision, a from thesis eq 4.42, a^3 = (3/8)((1 - nu^2)/E) F D
// (Hertz for two identical spheres of diameter D, Young's modulus E [Pa], Poisson ratio nu),
// through maic::contact::hertz_contact_radius_identical_spheres. F >= 0 [N].
double host_host_patch_area(double F, double E, double nu, double D);

// Each host-host patch lies on the surfaces of both hosts (ERRATA I39). kOnce is the thesis's
// count (97.5 s); kBoth counts both surfaces (48.8 s).
enum class PatchCount { kOnce, kBoth };
double patch_surfaces(PatchCount c);  // 1 or 2

// t = window * A_hosts / (k * sum pi a^2) [s], A_hosts = hosts * pi D^2, k = patch_surfaces():
// the thesis's sweep estimate (sec. 4.4.1, ERRATA M27). It treats the patches as never
// overlapping, so it is the time at which the deposited area equals the surface, a lower bound
// of the time to cover it. Requires total_patch_area > 0, hosts >= 1, D > 0, window > 0.
double area_coating_time(double total_patch_area, double window, std::size_t hosts, double D,
                         PatchCount count);

// Coverage of a surface on which patches of total area A_dep land at independent uniformly
// random places: 1 - exp(-A_dep / A_surface) (the Boolean-model / random-sequential-overlap
// result; Poisson statistics of the number of patches covering a point). x = A_dep / A_surface
// >= 0. At the area coating time, x = 1 and the coverage is 1 - 1/e = 63.2 %.
double random_overlap_coverage(double deposited_fraction);

// Time to reach a coverage c in [0, 1) under random overlap, given the area coating time t_area:
// t = -ln(1 - c) * t_area [s]. c = 0.95 gives 3.0 t_area.
double time_to_coverage(double coverage, double area_time);

}  // namespace maic::coating
