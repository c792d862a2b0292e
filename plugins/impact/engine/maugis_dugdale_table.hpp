// The Maugis–Dugdale contact radius tabulated over a load range, for evaluating it at many loads
// with the same materials, radii and Maugis parameter lambda (a collision log: lambda depends on
// w, R_eff, K and z0 only, which do not change from row to row). The direct solve
// (maugis_dugdale_contact_radius in maic/contact/spheres.hpp) costs ~17 us per call: it locates the
// pull-off and bisects Maugis's equations every time; a table lookup costs tens of ns.
//
// What is tabulated: the non-dimensional radius A(Pbar) = maugis_dugdale_radius_coefficient
// (Maugis 1992 notation, see maic/contact/spheres.hpp) on the load-stable branch, as a function of
//   v = asinh(sqrt(Pbar + Pbar_c)),   Pbar_c = maugis_dugdale_pull_off_coefficient(lambda).
// Near the pull-off Pbar - (-Pbar_c) grows as (A - A_c)^2, so A is smooth in sqrt(Pbar + Pbar_c);
// for large loads A ~ Pbar^(1/3) (Hertz), i.e. exponential in v, so a uniform grid in v has a
// uniform relative accuracy from the pull-off to Hertzian loads.
// Interpolation: cubic Hermite on a uniform v grid, node slopes from fourth-order finite
// differences, limited by the Fritsch–Carlson (1980) conditions so that the interpolant is
// monotone (A increases with the load, as on the stable branch). The grid is refined by halving
// its spacing until the interpolant matches the direct solve at every midpoint to within
// `rel_tol` (relative); the midpoints then become nodes, so the final table is finer still.
// SI at the interface: loads in N, radii in m.
#pragma once

#include <cstddef>
#include <vector>

#include "engine/contact_mechanics.hpp"

namespace maic::impact {

class MaugisDugdaleRadiusTable {
 public:
  // w [J/m^2] > 0, R_eff [m] > 0, K [Pa] > 0, 1e-4 <= lambda <= 1e4 (as for
  // maugis_dugdale_contact_radius); the table covers loads P_lo <= P <= P_hi [N], with P_lo at or
  // above the pull-off load (-pull_off().force; std::domain_error below it). rel_tol > 0 is the
  // accuracy asked for at the midpoints; max_nodes caps the refinement (each node costs one
  // direct solve). Throws std::invalid_argument on invalid arguments.
  MaugisDugdaleRadiusTable(double w, double R_eff, double K, double lambda, double P_lo,
                           double P_hi, double rel_tol = 1e-7, std::size_t max_nodes = 1 << 14);

  // Contact radius a [m] at load P [N]: the table inside [P_lo, P_hi], the direct solve outside
  // (std::domain_error below the pull-off). Monotone non-decreasing in P inside the table.
  double radius(double P) const;

  // The same in Maugis's non-dimensional variables: A at Pbar = P / (pi w R_eff).
  double radius_coefficient(double Pbar) const;

  // The load-controlled pull-off for these w, R_eff, lambda (computed once).
  const MaugisDugdalePullOff& pull_off() const { return pull_off_; }

  double lambda() const { return lambda_; }
  double load_scale() const { return load_scale_; }      // pi w R_eff [N]
  double radius_scale() const { return radius_scale_; }  // (pi w R_eff^2 / K)^(1/3) [m]
  std::size_t nodes() const { return A_.size(); }
  // Largest relative deviation from the direct solve found at the midpoints of the last grid
  // checked (the table returned has those midpoints as nodes as well).
  double midpoint_error() const { return midpoint_error_; }
  // True when midpoint_error() <= rel_tol before max_nodes was reached.
  bool converged() const { return converged_; }

 private:
  double interpolate(double v) const;
  void compute_slopes();

  double w_, R_eff_, K_, lambda_;
  double load_scale_, radius_scale_;
  MaugisDugdalePullOff pull_off_;
  double Pbar_lo_, Pbar_hi_;  // the tabulated range
  double v_lo_ = 0, h_ = 0;   // grid: v_i = v_lo + i h
  std::vector<double> A_, dA_;
  double midpoint_error_ = 0;
  bool converged_ = false;
};

}  // namespace maic::impact
