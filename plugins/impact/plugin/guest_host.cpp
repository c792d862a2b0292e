#include "plugin/guest_host.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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
    "against F_sep_md (the Maugis-Dugdale pull-off), mp and rp against the larger of the DMT and "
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
  rr_.yield_stress = in.yield_stress;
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
    md_method_ = "DMT limit (lambda " + num(lambda_) + " < 1e-4)";
  } else if (lambda_ > 1e4) {
    md_mode_ = MdMode::kJkrLimit;
    F_sep_md_ = F_sep_jkr_;
    md_method_ = "JKR limit (lambda " + num(lambda_) + " > 1e4)";
  } else {
    F_sep_md_ = maugis_dugdale_pull_off(w_, R_eff_, lambda_).force;
    md_mode_ = MdMode::kDirect;
    md_method_ = "direct solve of Maugis's equations";
    if (rows >= kMdTableMinRows && P_hi >= P_lo) {
      md_table_.emplace(w_, R_eff_, K_, lambda_, P_lo, P_hi, kMdTableTolerance);
      if (md_table_->converged()) {
        md_mode_ = MdMode::kTable;
        md_method_ = "monotone cubic table of Maugis's A(Pbar) on [" + num(P_lo) + ", " +
                     num(P_hi) + "] N, " + std::to_string(md_table_->nodes()) +
                     " nodes, midpoint error " + num(md_table_->midpoint_error(), 2) +
                     " (relative, against the direct solve)";
      } else {
        md_warning_ = "Maugis-Dugdale table did not reach " + num(kMdTableTolerance) +
                      " relative accuracy (" + num(md_table_->midpoint_error(), 2) + " with " +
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
      return "md";
    default:
      return "dmt";
  }
}

GuestHostModel::Row GuestHostModel::evaluate(double P, double v) const {
  Row r;
  r.a[kHertz] = hertz_contact_radius(P, R_eff_, K_);
  r.a[kDmt] = dmt_contact_radius(P, w_, R_eff_, K_);
  r.a[kJkr] = jkr_contact_radius(P, w_, R_eff_, K_);
  r.a[kMp] = maugis_pollock_contact_radius(P, w_, R_eff_, H_);
  switch (md_mode_) {
    case MdMode::kTable:
      r.a[kMd] = md_table_->radius(P);
      break;
    case MdMode::kDirect:
      r.a[kMd] = maugis_dugdale_contact_radius(P, w_, R_eff_, K_, lambda_);
      break;
    case MdMode::kDmtLimit:
      r.a[kMd] = r.a[kDmt];
      break;
    case MdMode::kJkrLimit:
      r.a[kMd] = r.a[kJkr];
      break;
    case MdMode::kHertz:
      r.a[kMd] = r.a[kHertz];
      break;
  }
  RogersReedInput rr = rr_;
  rr.velocity = v;
  const RogersReedResult rp = rogers_reed(rr);
  r.a[kRp] = rp.r_p;
  r.H_p = rp.H_p;
  r.rp_valid = rp.valid;
  r.thesis_negative_root =
      in_.formulas == RogersReedInput::Formulas::thesis && rp.elastic && rp.Q_p > 0;
  for (int t = 0; t < kTheories; ++t) r.F[t] = attraction(r.a[t]);
  r.delta_dmt = hertz_overlap(r.a[kDmt], R_eff_);
  return r;
}

double GuestHostModel::attraction(double a) const {
  return vdw_total(A12_, in_.guest_radius, in_.host_radius, in_.separation, a);
}

// --- schemas --------------------------------------------------------------------------------

Schema bonds_schema() {
  std::vector<ColumnSpec> c = {
      {"collision", ColumnType::Int64, "1", "row of the collision in the input table (0-based)"},
      {"normal_velocity", ColumnType::Float64, "m/s", "impact velocity of the guest (the row's)"},
      {"max_normal_force", ColumnType::Float64, "N",
       "load P on the guest contact: the row's, or rebuilt by Hertz impact (meta force_from)"},
      {"dem_force", ColumnType::Float64, "N", "the row's max_normal_force (the DEM's peak force)"},
      {"a_hertz", ColumnType::Float64, "m", "Hertz contact radius, a^3 = P R_eff/K"},
      {"a_dmt", ColumnType::Float64, "m", "DMT contact radius, a^3 = R_eff (P + 2 pi w R_eff)/K"},
      {"a_jkr", ColumnType::Float64, "m", "JKR contact radius (thesis eq 4.44)"},
      {"a_md", ColumnType::Float64, "m", "Maugis-Dugdale contact radius (load-stable branch)"},
      {"a_mp", ColumnType::Float64, "m",
       "Maugis-Pollock fully plastic radius, pi a^2 H = P + 2 pi w R_eff"},
      {"r_p", ColumnType::Float64, "m",
       "Rogers-Reed radius of the plastic zone at the row's velocity"},
      {"H_p", ColumnType::Float64, "m", "Rogers-Reed depth of permanent deformation"},
      {"delta_dmt", ColumnType::Float64, "m",
       "DMT/Hertz approach a_dmt^2/R_eff (thesis eq 4.43, Fig 4.34)"},
      {"F_vdw", ColumnType::Float64, "N", "vdW force of the undeformed spheres (eq 4.46)"},
  };
  for (const char* t : kTheoryNames)
    c.push_back({std::string("F_vdw_") + t, ColumnType::Float64, "N",
                 std::string("F_vdw plus the eq 4.47 term with the ") + t + " radius"});
  c.push_back({"F_sep_dmt", ColumnType::Float64, "N", "DMT separation force 2 pi w R_eff"});
  c.push_back({"F_sep_jkr", ColumnType::Float64, "N", "JKR separation force 1.5 pi w R_eff"});
  c.push_back({"F_sep_md", ColumnType::Float64, "N", "Maugis-Dugdale separation force"});
  c.push_back({"tabor", ColumnType::Float64, "1", "Tabor parameter mu (z0 = vdw_separation)"});
  c.push_back({"regime", ColumnType::String, "1", "adhesion regime of mu (Johnson-Greenwood map)"});
  for (const char* t : kTheoryNames)
    c.push_back(
        {std::string("bonded_") + t, ColumnType::Int64, "1",
         "1 when F_vdw_" + std::string(t) + " exceeds its separation force (meta bonded_rule)"});
  return Schema{"impact_bonds", std::move(c),
                "one row per selected collision: a guest on the host"};
}

Schema bond_summary_schema() {
  std::vector<ColumnSpec> c = {
      {"theory", ColumnType::String, "1", "hertz, dmt, jkr, md, mp or rp (Rogers-Reed r_p)"},
      {"separation_theory", ColumnType::String, "1", "whose separation force it is compared with"},
      {"F_sep", ColumnType::Float64, "N", "that separation force"},
      {"collisions", ColumnType::Int64, "1", "selected collisions"},
      {"bonded", ColumnType::Int64, "1", "collisions with bonded_<theory> = 1"},
      {"fraction_bonded", ColumnType::Float64, "1", "bonded / collisions"},
  };
  for (const char* q : {"05", "25", "50", "75", "95"})
    c.push_back({std::string("a_q") + q, ColumnType::Float64, "m",
                 std::string(q) + " % quantile of the contact radius"});
  for (const char* q : {"05", "25", "50", "75", "95"})
    c.push_back({std::string("F_vdw_q") + q, ColumnType::Float64, "N",
                 std::string(q) + " % quantile of the attraction"});
  return Schema{"impact_bond_summary", std::move(c), "one row per contact theory"};
}

Schema histograms_schema() {
  return Schema{
      "impact_histograms",
      {
          {"theory", ColumnType::String, "1", "hertz, dmt, jkr, md, mp or rp"},
          {"quantity", ColumnType::String, "1", "contact_radius, attraction, depth or overlap"},
          {"unit", ColumnType::String, "1", "SI unit of bin_low and bin_high (m or N)"},
          {"bin_low", ColumnType::Float64, "1", "lower bin edge, in `unit` (0 for the zeros)"},
          {"bin_high", ColumnType::Float64, "1", "upper bin edge, in `unit` (0 for the zeros)"},
          {"count", ColumnType::Int64, "1", "collisions in the bin"},
      },
      "long format, log-spaced bins (edges 10^(k/bins_per_decade)); zeros in a [0, 0] bin"};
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
                   "'): " + column + " = " + num(x) + " " + unit +
                   " is outside the allowed range [0, inf) " + unit);
    };
    if (!(v >= 0 && std::isfinite(v))) throw bad("normal_velocity", v, "m/s");
    if (!(P >= 0 && std::isfinite(P))) throw bad("max_normal_force", P, "N");
    s.rows.push_back(i);
  }
  return s;
}

// --- the tables -----------------------------------------------------------------------------

std::optional<GuestHostTables> guest_host_tables(const GuestHostInput& in,
                                                 const SelectedCollisions& selected,
                                                 const std::function<bool(double)>& keep_going) {
  const std::size_t n = selected.rows.size();
  const std::vector<double>& V = *selected.velocity;
  const std::vector<double>& F = *selected.force;
  double P_lo = std::numeric_limits<double>::infinity(), P_hi = 0;
  for (std::size_t r : selected.rows) {
    P_lo = std::min(P_lo, F[r]);
    P_hi = std::max(P_hi, F[r]);
  }
  const GuestHostModel model(in, n ? P_lo : 0, n ? P_hi : 0, n);

  std::vector<std::int64_t> collision(n);
  std::vector<double> velocity(n), force(n), dem_force(n), H_p(n), delta(n);
  std::array<std::vector<double>, kTheories> a, Fv;
  std::array<std::vector<std::int64_t>, kTheories> bonded;
  std::array<double, kTheories> F_sep;
  for (int t = 0; t < kTheories; ++t) {
    a[t].resize(n);
    Fv[t].resize(n);
    bonded[t].resize(n);
    F_sep[t] = model.separation_force(static_cast<Theory>(t));
  }
  std::array<std::size_t, kTheories> above_R{}, bonded_count{};
  std::size_t rp_invalid = 0, negative_root = 0;
  const double R1 = in.guest_radius;
  constexpr std::size_t kBlock = 1 << 16;
  for (std::size_t i = 0; i < n; ++i) {
    if (i % kBlock == 0 && keep_going && !keep_going(static_cast<double>(i) / n))
      return std::nullopt;
    const std::size_t row = selected.rows[i];
    const GuestHostModel::Row r = model.evaluate(F[row], V[row]);
    collision[i] = static_cast<std::int64_t>(row);
    velocity[i] = V[row];
    force[i] = F[row];
    dem_force[i] = (*selected.dem_force)[row];
    H_p[i] = r.H_p;
    delta[i] = r.delta_dmt;
    for (int t = 0; t < kTheories; ++t) {
      a[t][i] = r.a[t];
      Fv[t][i] = r.F[t];
      const bool b = r.F[t] > F_sep[t];
      bonded[t][i] = b;
      bonded_count[t] += b;
      above_R[t] += r.a[t] > R1;
    }
    rp_invalid += !r.rp_valid;
    negative_root += r.thesis_negative_root;
  }

  GuestHostTables out;
  std::string above;
  for (int t = 0; t < kTheories; ++t)
    above += std::string(t ? ", " : "") + kTheoryNames[t] + " " + std::to_string(above_R[t]);
  // Validity (maic/validity.hpp): the contact theories are small-strain, a well below the
  // guest radius (a < 0.3 R_guest: Johnson 1985 sec. 4.2, the Hertz strain a/R < ~0.1-0.3 and
  // the JKR/DMT/MD sphere approximations), Maugis-Pollock's plastic radius below the guest
  // radius, and Rogers-Reed's depth H_p below the guest radius (r_p^2 = 2 R H_p).
  const ValidRange small_strain{0.0, 0.3 * R1, "m",
                                "small-strain contact: a < 0.3 R_guest (ERRATA I41)"};
  const ValidRange below_radius{0.0, R1, "m", "below the guest radius"};
  std::string strained;
  std::size_t strained_max = 0;
  for (int t : {kHertz, kDmt, kJkr, kMd, kMp}) {
    const ValidRange& r = t == kMp ? below_radius : small_strain;
    const OutOfRange o = count_out_of_range(r, a[t]);
    if (o.outside() == 0) continue;
    strained_max = std::max(strained_max, o.outside());
    char f[32];
    std::snprintf(f, sizeof f, "%.3g", o.worst_above);
    strained += std::string(strained.empty() ? "" : ", ") + kTheoryNames[t] + " " +
                std::to_string(o.outside()) + " (farthest " + f + "x)";
  }

  // bond_summary. Quantiles without a selection per column: every radius except r_p is a
  // non-decreasing function of the load P, and every attraction a non-decreasing function of its
  // radius, so their order statistics are the functions of P's (and of r_p's for rp).
  Table& s = out.summary;
  std::vector<std::string> theory, sep_theory;
  std::vector<double> sep, fraction;
  std::vector<std::int64_t> count, nbonded;
  std::array<std::vector<double>, 5> aq, Fq;
  const std::vector<double> probs = {0.05, 0.25, 0.50, 0.75, 0.95};
  const auto P_points = quantile_points(force, probs);
  const auto rp_points = quantile_points(a[kRp], probs);
  for (int t = 0; t < kTheories; ++t) {
    theory.emplace_back(kTheoryNames[t]);
    sep_theory.emplace_back(model.separation_theory(static_cast<Theory>(t)));
    sep.push_back(F_sep[t]);
    count.push_back(static_cast<std::int64_t>(n));
    nbonded.push_back(static_cast<std::int64_t>(bonded_count[t]));
    fraction.push_back(n ? static_cast<double>(bonded_count[t]) / static_cast<double>(n)
                         : std::numeric_limits<double>::quiet_NaN());
    for (std::size_t q = 0; q < probs.size(); ++q) {
      if (n == 0) {
        aq[q].push_back(std::numeric_limits<double>::quiet_NaN());
        Fq[q].push_back(std::numeric_limits<double>::quiet_NaN());
        continue;
      }
      QuantilePoint qa;
      if (t == kRp) {
        qa = rp_points[q];
      } else {
        qa = {model.evaluate(P_points[q].lo, 0).a[t], model.evaluate(P_points[q].hi, 0).a[t],
              P_points[q].frac};
      }
      const QuantilePoint qF{model.attraction(qa.lo), model.attraction(qa.hi), qa.frac};
      aq[q].push_back(qa.value());
      Fq[q].push_back(qF.value());
    }
  }
  s.add("theory", std::move(theory)).add("separation_theory", std::move(sep_theory));
  s.add("F_sep", "N", std::move(sep)).add("collisions", "1", std::move(count));
  s.add("bonded", "1", std::move(nbonded)).add("fraction_bonded", "1", std::move(fraction));
  const char* qn[] = {"05", "25", "50", "75", "95"};
  for (int q = 0; q < 5; ++q) s.add(std::string("a_q") + qn[q], "m", std::move(aq[q]));
  for (int q = 0; q < 5; ++q) s.add(std::string("F_vdw_q") + qn[q], "N", std::move(Fq[q]));
  s.meta["bonded_rule"] = kBondedRule;
  s.meta["quantiles"] = "linear interpolation between order statistics (type 7)";

  // histograms
  std::vector<std::string> h_theory, h_quantity, h_unit;
  std::vector<double> h_low, h_high;
  std::vector<std::int64_t> h_count;
  auto histogram = [&](const char* th, const char* quantity, const char* unit,
                       const std::vector<double>& x) {
    const LogHistogram h = log_histogram(x, in.bins_per_decade);
    auto row = [&](double lo, double hi, std::int64_t c) {
      h_theory.emplace_back(th);
      h_quantity.emplace_back(quantity);
      h_unit.emplace_back(unit);
      h_low.push_back(lo);
      h_high.push_back(hi);
      h_count.push_back(c);
    };
    if (h.zeros) row(0, 0, h.zeros);
    for (std::size_t i = 0; i < h.count.size(); ++i) row(h.low[i], h.high[i], h.count[i]);
  };
  for (int t = 0; t < kTheories; ++t) {
    histogram(kTheoryNames[t], "contact_radius", "m", a[t]);
    if (t == kRp) histogram(kTheoryNames[t], "depth", "m", H_p);
    if (t == kDmt) histogram(kTheoryNames[t], "overlap", "m", delta);
    histogram(kTheoryNames[t], "attraction", "N", Fv[t]);
  }
  Table& h = out.histograms;
  h.add("theory", std::move(h_theory)).add("quantity", std::move(h_quantity));
  h.add("unit", std::move(h_unit)).add("bin_low", "1", std::move(h_low));
  h.add("bin_high", "1", std::move(h_high)).add("count", "1", std::move(h_count));
  h.meta["bins_per_decade"] = std::to_string(in.bins_per_decade);
  h.meta["figures"] =
      "thesis Figs 4.31 (rp depth), 4.32 (rp contact_radius), 4.33 (dmt contact_radius), 4.34 "
      "(dmt overlap), 4.35 (jkr), 4.36 (mp), 4.37-4.40 (dmt, jkr, mp, rp attraction)";

  // bonds: the per-row columns move in.
  Table& b = out.bonds;
  b.add("collision", "1", std::move(collision));
  b.add("normal_velocity", "m/s", std::move(velocity));
  b.add("max_normal_force", "N", std::move(force));
  b.add("dem_force", "N", std::move(dem_force));
  for (int t : {kHertz, kDmt, kJkr, kMd, kMp})
    b.add(std::string("a_") + kTheoryNames[t], "m", std::move(a[t]));
  b.add("r_p", "m", std::move(a[kRp]));
  b.add("H_p", "m", std::move(H_p));
  b.add("delta_dmt", "m", std::move(delta));
  b.add("F_vdw", "N", std::vector<double>(n, model.F_vdw()));
  for (int t = 0; t < kTheories; ++t)
    b.add(std::string("F_vdw_") + kTheoryNames[t], "N", std::move(Fv[t]));
  b.add("F_sep_dmt", "N", std::vector<double>(n, model.F_sep_dmt()));
  b.add("F_sep_jkr", "N", std::vector<double>(n, model.F_sep_jkr()));
  b.add("F_sep_md", "N", std::vector<double>(n, model.F_sep_md()));
  b.add("tabor", "1", std::vector<double>(n, model.tabor()));
  b.add("regime", std::vector<std::string>(n, model.regime()));
  for (int t = 0; t < kTheories; ++t)
    b.add(std::string("bonded_") + kTheoryNames[t], "1", std::move(bonded[t]));

  auto& m = b.meta;
  for (int t : {kHertz, kDmt, kJkr, kMd})
    set_valid_range(b, std::string("a_") + kTheoryNames[t], small_strain);
  set_valid_range(b, "a_mp", below_radius);
  set_valid_range(b, "H_p", {0.0, R1, "m", "Rogers-Reed: H_p below the guest radius"});
  const auto formulas = in.formulas == RogersReedInput::Formulas::thesis ? "thesis" : "corrected";
  m["guest"] = in.guest.name;
  m["host"] = in.host.name;
  m["guest_radius"] = num(in.guest_radius, 10);
  m["host_radius"] = num(in.host_radius, 10);
  m["yield_stress"] = num(in.yield_stress, 10);
  m["vdw_separation"] = num(in.separation, 10);
  m["formulas"] = formulas;
  m["R_eff"] = num(model.R_eff(), 10);
  m["K"] = num(model.K(), 10);
  m["E_star"] = num(model.E_star(), 10);
  m["work_of_adhesion"] = num(model.w(), 10);
  m["hamaker_combined"] = num(model.A12(), 10);
  m["hardness"] = num(model.hardness(), 10);
  m["psi"] = num(model.psi(), 10);
  m["tabor"] = num(model.tabor(), 10);
  m["maugis_lambda"] = num(model.lambda(), 10);
  m["regime"] = model.regime();
  m["F_vdw"] = num(model.F_vdw(), 10);
  m["F_sep_dmt"] = num(model.F_sep_dmt(), 10);
  m["F_sep_jkr"] = num(model.F_sep_jkr(), 10);
  m["F_sep_md"] = num(model.F_sep_md(), 10);
  m["bonded_rule"] = kBondedRule;
  m["a_md_method"] = model.md_method();
  m["collisions_selected"] = std::to_string(n);
  m["contact_radius_above_guest_radius"] = above;
  m["rp_H_p_above_guest_radius"] = std::to_string(rp_invalid);
  m["notes"] =
      "The guest carries the whole host-host peak force as its load P and the collision's normal "
      "velocity as its impact velocity (thesis sec. 4.4.1); contact radii above the guest radius "
      "are outside small-strain theory (ERRATA I41). formulas selects the Rogers-Reed recipe "
      "(r_p, H_p); the contact theories always use the correct two-body forms (ERRATA M2, M4, M7).";

  // warnings
  if (n == 0) out.warnings.push_back("no collision of the selected pairs in the input table");
  if (strained_max > 0)
    out.warnings.push_back(
        "ERRATA I41: up to " + std::to_string(strained_max) + " of " + std::to_string(n) +
        " collisions exceed the small-strain range of a contact theory (a > 0.3 R_guest = " +
        num(0.3 * R1) + " m; Maugis-Pollock a > R_guest): " + strained +
        "; the host-host force on a guest is outside small-strain contact theory there");
  if (rp_invalid > 0)
    out.warnings.push_back("Rogers-Reed: H_p >= guest radius in " + std::to_string(rp_invalid) +
                           " of " + std::to_string(n) +
                           " collisions; r_p^2 = 2 R H_p has no meaning there (ERRATA I28)");
  if (negative_root > 0)
    out.warnings.push_back(
        "thesis formulas: " + std::to_string(negative_root) +
        " collisions below psi = " + num(model.psi()) +
        " m/s got the thesis's squared negative root, a nonzero r_p for an elastic impact "
        "(ERRATA I16)");
  if (!model.md_warning().empty()) out.warnings.push_back(model.md_warning());
  return out;
}

}  // namespace maic::impact_plugin
