// One contact step of an overlapping pair or wall contact as System's force loops take it: the
// contact law of normal model M (contact.hpp) plus the bookkeeping around it (history start,
// collision-record maxima, the largest friction ratio). Shared by the pair loop (system_pairs.cpp)
// and the wall loop (system_walls.hpp).
#pragma once

#include <Eigen/Core>
#include <algorithm>

#include "engine/contact.hpp"
#include "engine/params.hpp"

namespace maic::dem::detail {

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
  if (lg) {
    lg->max_fn = std::max(lg->max_fn, res.fn);
    lg->max_overlap = std::max(lg->max_overlap, alpha);
    if (res.fn != 0.0) lg->t_force_end = t + p.dt;
    if (ft_exceeds(res, lg->max_ft)) lg->max_ft = res.ft_norm();
  }
  // largest |F_t| / (mu F_N) so far (the root and the division only when it may grow)
  const double mufn = c.friction * res.fn;
  if (mufn > 0.0 && ft_exceeds(res, ratio * mufn)) ratio = std::max(ratio, res.ft_norm() / mufn);
  return res;
}

}  // namespace maic::dem::detail
