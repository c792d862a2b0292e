// One contact step of an overlapping pair or wall contact as System's force loops take it: the
// contact law of normal model M (contact.hpp) plus the bookkeeping around it (history start,
// collision-record maxima, the largest friction ratio). Shared by the pair loop (system_pairs.cpp)
// and the wall loop (system_walls.hpp).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "engine/contact.hpp"
#include "engine/params.hpp"

namespace maic::dem::detail {

// |F_t| of a step from the law's results: ftn when it computed the root (at the cap), else
// sqrt(ft2); and whether it exceeds a (contact_base.hpp's ft_norm and ft_exceeds, for the
// kernels that hold the two values in lanes rather than a ContactResult).
[[gnu::always_inline]] inline double ft_norm_of(double ftn, double ft2) {
  return ftn >= 0.0 ? ftn : std::sqrt(ft2);
}
[[gnu::always_inline]] inline bool ft_exceeds_of(double ftn, double ft2, double a) {
  return ftn >= 0.0 ? ftn > a : sqrt_exceeds(ft2, a);
}

// A contact step into its collision record: the maxima of F_N, the overlap alpha and |F_t|, and
// the end of the last step with a normal force (t_end: the step's end) [N, m, s].
[[gnu::always_inline]] inline void record_step(ContactLog& lg, double fn, double alpha,
                                               double t_end, double ftn, double ft2) {
  lg.max_fn = std::max(lg.max_fn, fn);
  lg.max_overlap = std::max(lg.max_overlap, alpha);
  if (fn != 0.0) lg.t_force_end = t_end;
  if (ft_exceeds_of(ftn, ft2, lg.max_ft)) lg.max_ft = ft_norm_of(ftn, ft2);
}

// The largest |F_t| / (mu F_N) so far, raised by a contact step (the root and the division
// only when it may grow).
[[gnu::always_inline]] inline void raise_friction_ratio(double& ratio, double mu, double fn,
                                                        double ftn, double ft2) {
  const double mufn = mu * fn;
  if (mufn > 0.0 && ft_exceeds_of(ftn, ft2, ratio * mufn))
    ratio = std::max(ratio, ft_norm_of(ftn, ft2) / mufn);
}

// First touch starts the history (and opens the collision record: lg, when logging); every
// contact step updates the record's maxima.
// (inlined: it runs for every contact of every step, and the call spilled the result to memory)
template <class M>
[[gnu::always_inline]] inline ContactResult touch(const Params& p, const PairCoeffs& c,
                                                  ContactHistory& h, ContactLog* lg,
                                                  const Eigen::Vector3d& nrm, double alpha,
                                                  const Eigen::Vector3d& vc, double t,
                                                  double& ratio) {
  if (!h.active) {
    h = ContactHistory{};
    h.active = 1;
    if (lg) {
      *lg = ContactLog{};
      lg->t_start = t;
      lg->vn_impact = -vc.dot(nrm);
    }
  }
  const ContactResult res = contact_force<M>(p, c, h, nrm, alpha, vc, p.dt);
  if (lg) record_step(*lg, res.fn, alpha, t + p.dt, res.ftn, res.ft2);
  raise_friction_ratio(ratio, c.friction, res.fn, res.ftn, res.ft2);
  return res;
}

}  // namespace maic::dem::detail
