// The thesis's normal contact model: Walton–Braun latching springs (thesis eq 4.5; Walton &
// Braun 1986) with Walton's 2-D friction law (thesis eqs 4.6–4.15; Walton 1993). A normal model
// as contact_models.hpp lists them (the recipe is in contact.hpp): the word that selects it, its
// pair springs, its force of one step, its collision time and its stored energy.
#pragma once

#include <Eigen/Core>
#include <string_view>

#include "engine/contact_base.hpp"
#include "engine/contact_walton_friction.hpp"
#include "engine/params.hpp"

namespace maic::dem {

struct WaltonBraun {
  static constexpr std::string_view kName = "walton_braun";  // dem.device's contact_model
  static constexpr std::string_view kDoc = "Walton-Braun latching springs (thesis)";
  // A material's spring is its stiffness Material::kn (K1 [N/m]), not its moduli.
  static constexpr bool kTakesStiffness = true;
  static constexpr std::string_view kStiffnessLabel = "K1", kStiffnessUnit = "N/m";
  static constexpr std::string_view kCollisionTimeNote = "";  // t_c needs no reference speed

  struct Coeffs {
    double k1 = 0.0, k2 = 0.0, k0 = 0.0;  // loading, unloading, initial tangential [N/m]
    double unload = 0.0;                  // 1 - K1/K2: alpha0 = alpha_max unload (eq 4.5)
  };

  // K1 = 2 k_i k_j / (k_i + k_j) (harmonic mean; equal materials give k; a wall: with
  // wall.kn), or over->kn; K2 = K1 / e^2 (e = sqrt(K1/K2), eq 4.5, ERRATA M24);
  // K0 = kt_ratio K1. Throws std::invalid_argument for a stiffness <= 0.
  static Coeffs pair_coeffs(const Params& p, const Material& a, const Material& b,
                            const PairMix& mix, const PairOverride* over);
  // t_c = pi sqrt(m*/K1): the loading half-period of the linear spring [s]
  static double collision_time(const Params& p, const PairMix& mix, const Coeffs& k);
  static double stiffness(const Coeffs& k) { return k.k1; }  // the tables' K1 [N/m]

  // Normal and friction force of one step (fn, ft, ft2); vt: tangential relative velocity
  // [m/s], dt [s]. Inlined into the force loops (see contact.hpp).
  [[gnu::always_inline]] static ContactResult force(const Params& p, const PairMix& mix,
                                                    const Coeffs& k, ContactHistory& h,
                                                    const Eigen::Vector3d& n, double alpha,
                                                    double /*vn*/, const Eigen::Vector3d& vt,
                                                    double dt) {
    ContactResult r;
    r.fn = walton_braun_normal(h, alpha, k.k1, k.k2, k.unload);
    r.ft = walton_tangential(h, n, vt * dt, r.fn, k.k0, mix.friction, p.walton_gamma, r.ft2);
    return r;
  }

  // The recoverable part of the normal spring's energy at overlap alpha > 0 [J]: 1/2 K1 alpha^2
  // while loading, 1/2 K2 (alpha - alpha0)^2 on the unloading line (eq 4.5).
  static double elastic_energy(const PairMix& mix, const Coeffs& k, const ContactHistory& h,
                               double alpha);
};

}  // namespace maic::dem
