// Contact laws of the DEM engine (SI units), as its force loops and queries use them: a pair's
// coefficients, one contact step, the stored energy, and the list of the models for dem.device.
// The conventions and what every model shares are in contact_base.hpp; each normal model is a
// type in its own header (contact_walton_braun.hpp, contact_hertz_mindlin.hpp), registered in
// contact_models.hpp.
//
// A normal model M provides (static members; see the two models for their meaning):
//   kName, kDoc                  the contact_model word of dem.device and its doc text
//   kTakesStiffness              materials give a stiffness K1 (Material::kn) or moduli (E, nu)
//   kStiffnessLabel, kStiffnessUnit, stiffness(k)   the pair spring the tables report
//   kCollisionTimeNote           how collision_time is taken, for the time-step error
//   struct Coeffs                its pair coefficients (every model's sit side by side in
//                                PairCoeffs, so their member names must differ)
//   pair_coeffs(p, a, b, mix, over)   Coeffs of materials a, b (may throw invalid_argument)
//   collision_time(p, mix, k)    t_c of the time-step check [s]
//   force(p, mix, k, h, n, alpha, vn, vt, dt)  fn, ft, ft2 (ftn) of one step, always inlined
//   elastic_energy(mix, k, h, alpha)           the normal spring's energy at alpha > 0 [J]
// Adding a model: its header (and .cpp) with those members, and its type in NormalModels
// (contact_models.hpp), plus an enumerator there if C++ code names it. A model keeps its memory
// in ContactHistory (contact_base.hpp): more memory changes the checkpoint format.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <span>
#include <string_view>

#include "engine/contact_base.hpp"
#include "engine/contact_models.hpp"
#include "engine/params.hpp"

namespace maic::dem {

// A pair's coefficients: the mixed values, every model's springs, and t_c.
struct PairCoeffs : PairMix, NormalModels::Coeffs {
  double collision_time = 0.0;  // t_c used by the time-step check [s]
};

// The mixed e, mu, m*, R* and p.model's coefficients of materials a and b; `over` (may be null)
// replaces the mixed e, mu or K1 by the values it sets. Throws std::invalid_argument for values
// out of range.
PairCoeffs make_pair_coeffs(const Params& p, const Material& a, const Material& b, double m_eff,
                            double r_eff, const PairOverride* over = nullptr);

// Full contact step of model M: normal + tangential force, dt [s]. A template per model so that
// the force loops, compiled once per model, contain no test of the model; always inlined: it
// runs once per contact per step, and as a call its result went through memory.
template <class M>
[[gnu::always_inline]] inline ContactResult contact_force(const Params& p, const PairCoeffs& c,
                                                          ContactHistory& h,
                                                          const Eigen::Vector3d& n, double alpha,
                                                          const Eigen::Vector3d& vc, double dt) {
  const double vn = vc.dot(n);
  const Eigen::Vector3d vt = vc - vn * n;
  ContactResult r = M::force(p, c, c, h, n, alpha, vn, vt, dt);
  h.fn_prev = std::max(r.fn, 0.0);
  r.force_i = -r.fn * n + r.ft;
  return r;
}

// Elastic energy stored in the normal spring of p.model [J] (0 without overlap).
double normal_elastic_energy(const Params& p, const PairCoeffs& c, const ContactHistory& h,
                             double alpha);

// What the plugin and the messages need of a model, without its type.
struct NormalModelInfo {
  NormalModel model;
  std::string_view name, doc;  // see the model's kName, kDoc
  bool takes_stiffness;
  std::string_view stiffness_label, stiffness_unit;
  double (*stiffness)(const PairCoeffs&);
  std::string_view collision_time_note;
};

std::span<const NormalModelInfo> normal_models();  // in NormalModels' order
const NormalModelInfo& normal_model_info(NormalModel m);
// The model of that kName; std::invalid_argument naming the known ones for another word.
NormalModel normal_model_named(std::string_view name);

}  // namespace maic::dem
