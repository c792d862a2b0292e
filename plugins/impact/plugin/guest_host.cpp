#include "plugin/guest_host.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "engine/contact_mechanics.hpp"
#include "engine/vdw.hpp"
#include "maic/errors.hpp"
#include "maic/validity.hpp"
#include "plugin/statistics.hpp"
#include "plugin/text.hpp"

namespace maic::impact_plugin {

using namespace maic::impact;

const char* const kBondedRule =
    "bonded_<theory> = 1 when F_vdw_<theory> (eq 4.46 for the undeformed spheres plus the eq 4.47 "
    "flat-contact term A12 a^2/(6 z^3) with that theory's contact radius a; r_p for rp) exceeds a "
    "separation force: hertz and dmt against F_sep_dmt = 2 pi w R_eff (Fig 4.37; the thesis's "
    "'DMT' radius is the Hertz eq 4.42), jkr against F_sep_jkr = 1.5 pi w R_eff (Fig 4.38), md "
    "against F_sep_md (the Maugis-Dugdale pull-off), auto (the larger of the md and mp radii) "
    "against F_sep_md, mp and rp against the larger of the DMT and "
    "JKR separation forces, which is always F_sep_dmt (Figs 4.39 and 4.40 compare with 'the "
    "DMT/JKR' separation force)";

namespace {

constexpr double kMdTableTolerance = 1e-7;   // relative, at the table's midpoints
constexpr std::size_t kMdTableMinRows = 64;  // fewer rows: the direct solve is cheaper

}  // namespace

GuestHostModel::GuestHostModel(const GuestHostInput& in, double P_lo, double P_hi, std::size_t rows)
    : in_(in) {
  const Material& g = in.guest;
  const Material& h = in.host;
  const double R1 = in.guest_radius, R2 = in.host_radius, z = in.separation;
  R_eff_ = effective_radius(R1, R2);
  K_ = contact_modulus_K(k_constant(g.youngs_modulus, g.poisson_ratio),
                         k_constant(h.youngs_modulus, h.poisson_ratio));
  E_star_ = reduced_modulus(g.youngs_modulus, g.poisson_ratio, h.youngs_modulus, h.poisson_ratio);
  w_ = work_of_adhesion(g.surface_energy_dispersive, g.surface_energy_polar,
                        h.surface_energy_dispersive, h.surface_energy_polar);
  A12_ = hamaker_combined(g.hamaker, h.hamaker);
  // Maugis-Pollock's hardness H = 3 Y (Tabor 1951) from the uniaxial yield stress Y; Rogers-Reed
  // takes the peak Hertz pressure at first yield, 1.6 Y (Johnson 1985 sec. 6.2), in corrected
  // mode and Y itself in thesis mode (as sec. 3.2 does with 15 MPa), so the thesis's numbers stay
  // reproducible. Before issue 13 both used yield_stress as the peak pressure: H came out 3 x
  // 1.6 Y, 1.6-1.9x too hard.
  H_ = hardness_from_yield(in.yield_stress);
  F_vdw_ = vdw_sphere_sphere(A12_, R1, R2, z);
  F_sep_dmt_ = dmt_pull_off(w_, R_eff_);
  F_sep_jkr_ = jkr_pull_off(w_, R_eff_);

  rr_.guest_density = g.density;
  rr_.guest_E = g.youngs_modulus;
  rr_.guest_nu = g.poisson_ratio;
  rr_.host_E = h.youngs_modulus;
  rr_.host_nu = h.poisson_ratio;
  rr_.guest_radius = R1;
  rr_.host_radius = R2;
  rr_.yield_stress = in.formulas == RogersReedInput::Formulas::thesis
                         ? in.yield_stress
                         : hertz_first_yield_pressure(in.yield_stress, in.yield_poisson);
  rr_.work_of_adhesion = w_;
  rr_.formulas = in.formulas;
  rr_.velocity = 0;
  psi_ = rogers_reed(rr_).psi;

  if (w_ > 0) {
    mu_ = tabor_parameter(w_, R_eff_, E_star_, z);
    lambda_ = maugis_parameter(dugdale_stress(w_, z), w_, R_eff_, K_);
  }
  // "DMT", "Maugis-Dugdale", "JKR": the engine's names without "(transition)", short enough
  // to be stored inline in each of a million strings.
  regime_ = std::string(adhesion_regime_name(classify_adhesion_regime(mu_)));
  regime_ = regime_.substr(0, regime_.find(" ("));

  if (w_ == 0) {
    md_mode_ = MdMode::kHertz;
    F_sep_md_ = 0;
    md_method_ = "Hertz (w = 0: no adhesion)";
  } else if (lambda_ < 1e-4) {
    md_mode_ = MdMode::kDmtLimit;
    F_sep_md_ = F_sep_dmt_;
    md_method_ = "DMT limit (lambda " + format_g(lambda_) + " < 1e-4)";
  } else if (lambda_ > 1e4) {
    md_mode_ = MdMode::kJkrLimit;
    F_sep_md_ = F_sep_jkr_;
    md_method_ = "JKR limit (lambda " + format_g(lambda_) + " > 1e4)";
  } else {
    F_sep_md_ = maugis_dugdale_pull_off(w_, R_eff_, lambda_).force;
    md_mode_ = MdMode::kDirect;
    md_method_ = "direct solve of Maugis's equations";
    if (rows >= kMdTableMinRows && P_hi >= P_lo) {
      md_table_.emplace(w_, R_eff_, K_, lambda_, P_lo, P_hi, kMdTableTolerance);
      if (md_table_->converged()) {
        md_mode_ = MdMode::kTable;
        md_method_ = "monotone cubic table of Maugis's A(Pbar) on [" + format_g(P_lo) + ", " +
                     format_g(P_hi) + "] N, " + std::to_string(md_table_->nodes()) +
                     " nodes, midpoint error " + format_g(md_table_->midpoint_error(), 2) +
                     " (relative, against the direct solve)";
      } else {
        md_warning_ = "Maugis-Dugdale table did not reach " + format_g(kMdTableTolerance) +
                      " relative accuracy (" + format_g(md_table_->midpoint_error(), 2) + " with " +
                      std::to_string(md_table_->nodes()) +
                      " nodes); a_md uses the direct solve (slow)";
        md_table_.reset();
      }
    }
  }
}

double GuestHostModel::separation_force(Theory t) const {
  switch (t) {
    case kJkr:
      return F_sep_jkr_;
    case kMd:
    case kAuto:
      return F_sep_md_;
    case kMp:
    case kRp:
      return std::max(F_sep_dmt_, F_sep_jkr_);
    default:
      return F_sep_dmt_;
  }
}

const char* GuestHostModel::separation_theory(Theory t) const {
  switch (t) {
    case kJkr:
      return "jkr";
    case kMd:
    case kAuto:
      return "md";
    default:
      return "dmt";
  }
}

double GuestHostModel::elastic_radius(Theory t, double P, bool* finite) const {
  double a = 0;
  MdMode mode = md_mode_;
  switch (t) {
    case kHertz:
      a = hertz_contact_radius(P, R_eff_, K_);
      break;
    case kDmt:
      a = dmt_contact_radius(P, w_, R_eff_, K_);
      break;
    case kJkr:
      a = jkr_contact_radius(P, w_, R_eff_, K_);
      break;
    case kMd:
      switch (md_mode_) {
        case MdMode::kTable:
          a = md_table_->radius(P);
          break;
        case MdMode::kDirect:
          a = maugis_dugdale_contact_radius(P, w_, R_eff_, K_, lambda_);
          break;
        case MdMode::kDmtLimit:
          a = dmt_contact_radius(P, w_, R_eff_, K_);
          break;
        case MdMode::kJkrLimit:
          a = jkr_contact_radius(P, w_, R_eff_, K_);
          break;
        case MdMode::kHertz:
          a = hertz_contact_radius(P, R_eff_, K_);
          break;
      }
      break;
    default:
      throw std::logic_error("elastic_radius: not an elastic theory");
  }
  if (finite) *finite = false;
  if (a <= kSmallStrainLimit * R_eff_) return a;
  // Beyond small strain: the exact sphere profile (Sneddon 1965; Maugis 1995 for adhesion).
  if (finite) *finite = true;
  if (t == kMd) {
    if (mode == MdMode::kDmtLimit) t = kDmt;
    if (mode == MdMode::kJkrLimit) t = kJkr;
    if (mode == MdMode::kHertz) t = kHertz;
  }
  try {
    switch (t) {
      case kHertz:
        return hertz_sphere_contact_radius(P, R_eff_, E_star_);
      case kDmt:
        return dmt_sphere_contact_radius(P, w_, R_eff_, E_star_);
      case kJkr:
        return jkr_sphere_contact_radius(P, w_, R_eff_, E_star_);
      default:
        return maugis_dugdale_sphere_contact_radius(P, w_, R_eff_, E_star_, lambda_);
    }
  } catch (const std::domain_error&) {
    // Not even a sphere sunk to its equator carries this load elastically (P_S grows only
    // logarithmically as a -> R): no contact solution exists. The parabolic radius, beyond R,
    // is kept so that the row counts outside every solution's range.
    return a;
  }
}

GuestHostModel::Row GuestHostModel::evaluate(double P, double v) const {
  Row r;
  for (Theory t : {kHertz, kDmt, kJkr, kMd}) {
    bool finite = false;
    r.a[t] = elastic_radius(t, P, &finite);
    r.finite[t] = finite;
  }
  r.a[kMp] = maugis_pollock_contact_radius(P, w_, R_eff_, H_);
  RogersReedInput rr = rr_;
  rr.velocity = v;
  const RogersReedResult rp = rogers_reed(rr);
  r.a[kRp] = rp.r_p;
  r.H_p = rp.H_p;
  r.rp_valid = rp.valid;
  r.thesis_negative_root =
      in_.formulas == RogersReedInput::Formulas::thesis && rp.elastic && rp.Q_p > 0;
  r.a[kAuto] = std::max(r.a[kMd], r.a[kMp]);
  r.finite[kAuto] = r.a[kMd] >= r.a[kMp] && r.finite[kMd];
  for (int t = 0; t < kTheories; ++t) r.F[t] = attraction(r.a[t]);
  // the DMT approach: Hertz's a^2/R_eff, or Sneddon's sphere approach beyond small strain
  r.delta_dmt = r.finite[kDmt] && r.a[kDmt] < R_eff_ ? sneddon_sphere_approach(r.a[kDmt], R_eff_)
                                                     : hertz_overlap(r.a[kDmt], R_eff_);
  return r;
}

double GuestHostModel::attraction(double a) const {
  return vdw_total(A12_, in_.guest_radius, in_.host_radius, in_.separation, a);
}

// --- selecting and checking the rows --------------------------------------------------------

namespace {

bool pair_selected(const std::string& pair, const std::vector<std::string>& pairs) {
  for (const auto& p : pairs) {
    if (pair == p) return true;
    const auto dash = p.find('-');
    if (dash != std::string::npos && p.find('-', dash + 1) == std::string::npos &&
        pair == p.substr(dash + 1) + "-" + p.substr(0, dash))
      return true;
  }
  return false;
}

}  // namespace

SelectedCollisions select_collisions(const Table& t, const std::vector<std::string>& pairs) {
  const Schema needed{"collisions",
                      {{"pair", ColumnType::String, "1", ""},
                       {"normal_velocity", ColumnType::Float64, "m/s", ""},
                       {"max_normal_force", ColumnType::Float64, "N", ""}},
                      ""};
  const auto why = schema_violations(t, needed);
  if (!why.empty())
    throw Error("input 'collisions': " + join(why, "; ") +
                " (impact.guest_host needs pair, normal_velocity [m/s] and max_normal_force [N])");
  SelectedCollisions s;
  const auto& pair = t.str("pair");
  s.velocity = &t.f64("normal_velocity");
  s.force = &t.f64("max_normal_force");
  s.dem_force = s.force;
  for (std::size_t i = 0; i < pair.size(); ++i) {
    if (!pair_selected(pair[i], pairs)) continue;
    const double v = (*s.velocity)[i], P = (*s.force)[i];
    auto bad = [&](const char* column, double x, const char* unit) {
      return Error("input 'collisions': row " + std::to_string(i) + " (pair '" + pair[i] +
                   "'): " + column + " = " + format_g(x) + " " + unit +
                   " is outside the allowed range [0, inf) " + unit);
    };
    if (!(v >= 0 && std::isfinite(v))) throw bad("normal_velocity", v, "m/s");
    if (!(P >= 0 && std::isfinite(P))) throw bad("max_normal_force", P, "N");
    s.rows.push_back(i);
  }
  return s;
}

}  // namespace maic::impact_plugin
