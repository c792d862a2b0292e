// The tables of impact.guest_host: one bonds row per evaluated guest (a selected collision at a
// coverage level), the summary per level and theory, the histograms, the validity counts.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numbers>

#include "maic/errors.hpp"
#include "maic/schemas/meta.hpp"
#include "maic/validity.hpp"
#include "plugin/guest_host.hpp"
#include "plugin/load_sharing.hpp"
#include "plugin/statistics.hpp"
#include "plugin/text.hpp"

namespace maic::impact_plugin {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Per-guest results, column-wise.
struct Evaluated {
  std::vector<std::int64_t> collision, loaded;
  std::vector<double> velocity, force, dem_force, coverage, mean_loaded, load, disc, H_p, delta;
  std::array<std::vector<double>, kTheories> a, Fv;
  std::array<std::vector<std::int64_t>, kTheories> bonded;
  std::array<std::size_t, kTheories> finite{}, bonded_count{}, above_R{};
  std::size_t rp_invalid = 0, negative_root = 0, plastic = 0, host_disc_wider = 0;
};

std::optional<Evaluated> evaluate(const GuestHostModel& model, const SelectedCollisions& sel,
                                  const std::vector<GuestRow>& guests,
                                  const std::function<bool(double)>& keep_going) {
  const std::size_t n = guests.size();
  const double R1 = model.input().guest_radius;
  Evaluated e;
  e.collision.resize(n), e.loaded.resize(n);
  for (auto* v : {&e.velocity, &e.force, &e.dem_force, &e.coverage, &e.mean_loaded, &e.load,
                  &e.disc, &e.H_p, &e.delta})
    v->resize(n);
  std::array<double, kTheories> F_sep;
  for (int t = 0; t < kTheories; ++t) {
    e.a[t].resize(n), e.Fv[t].resize(n), e.bonded[t].resize(n);
    F_sep[t] = model.separation_force(static_cast<Theory>(t));
  }
  constexpr std::size_t kBlock = 1 << 14;
  for (std::size_t i = 0; i < n; ++i) {
    if (i % kBlock == 0 && keep_going && !keep_going(static_cast<double>(i) / n))
      return std::nullopt;
    const GuestRow& g = guests[i];
    const GuestHostModel::Row r = model.evaluate(g.guest_load, (*sel.velocity)[g.row]);
    e.collision[i] = static_cast<std::int64_t>(g.row);
    e.velocity[i] = (*sel.velocity)[g.row];
    e.force[i] = (*sel.force)[g.row];
    e.dem_force[i] = (*sel.dem_force)[g.row];
    e.coverage[i] = g.coverage;
    e.mean_loaded[i] = g.mean_loaded;
    e.loaded[i] = g.loaded;
    e.load[i] = g.guest_load;
    e.disc[i] = g.disc_area;
    e.host_disc_wider += g.host_disc_wider;
    e.H_p[i] = r.H_p;
    e.delta[i] = r.delta_dmt;
    for (int t = 0; t < kTheories; ++t) {
      e.a[t][i] = r.a[t];
      e.Fv[t][i] = r.F[t];
      const bool b = r.F[t] > F_sep[t];
      e.bonded[t][i] = b;
      e.bonded_count[t] += b;
      e.finite[t] += r.finite[t];
      e.above_R[t] += !(r.a[t] < R1);
    }
    // The host yields when the elastic (Hertz) mean pressure exceeds the hardness: the elastic
    // radii are then too small and the plastic one (mp, and auto) applies.
    const double a_h = r.a[kHertz];
    e.plastic += a_h > 0 && g.guest_load / (std::numbers::pi * a_h * a_h) > model.hardness();
    e.rp_invalid += !r.rp_valid;
    e.negative_root += r.thesis_negative_root;
  }
  return e;
}

// One summary row per (coverage level, theory). Radii except r_p are non-decreasing in the
// guest's load, attractions in the radius, so their quantiles follow from the load's.
Table summary_table(const GuestHostModel& model, const Evaluated& e) {
  std::map<double, std::vector<std::size_t>> by_level;
  for (std::size_t i = 0; i < e.coverage.size(); ++i) by_level[e.coverage[i]].push_back(i);
  if (by_level.empty()) by_level[0.0] = {};
  const std::vector<double> probs = {0.05, 0.25, 0.50, 0.75, 0.95};
  std::vector<std::string> theory, sep_theory;
  std::vector<double> level, sep, fraction;
  std::vector<std::int64_t> count, nbonded;
  std::array<std::vector<double>, 5> aq, Fq;
  for (const auto& [theta, idx] : by_level) {
    std::vector<double> P, rp;
    for (std::size_t i : idx) P.push_back(e.load[i]), rp.push_back(e.a[kRp][i]);
    const auto P_points = quantile_points(P, probs);
    const auto rp_points = quantile_points(rp, probs);
    for (int t = 0; t < kTheories; ++t) {
      std::size_t b = 0;
      for (std::size_t i : idx) b += e.bonded[t][i] != 0;
      level.push_back(theta);
      theory.emplace_back(kTheoryNames[t]);
      sep_theory.emplace_back(model.separation_theory(static_cast<Theory>(t)));
      sep.push_back(model.separation_force(static_cast<Theory>(t)));
      count.push_back(static_cast<std::int64_t>(idx.size()));
      nbonded.push_back(static_cast<std::int64_t>(b));
      fraction.push_back(idx.empty() ? kNaN : static_cast<double>(b) / idx.size());
      for (std::size_t q = 0; q < probs.size(); ++q) {
        if (idx.empty()) {
          aq[q].push_back(kNaN), Fq[q].push_back(kNaN);
          continue;
        }
        QuantilePoint qa = rp_points[q];
        if (t != kRp)
          qa = {model.evaluate(P_points[q].lo, 0).a[t], model.evaluate(P_points[q].hi, 0).a[t],
                P_points[q].frac};
        const QuantilePoint qF{model.attraction(qa.lo), model.attraction(qa.hi), qa.frac};
        aq[q].push_back(qa.value());
        Fq[q].push_back(qF.value());
      }
    }
  }
  Table s;
  s.add("coverage", "1", std::move(level));
  s.add("theory", std::move(theory)).add("separation_theory", std::move(sep_theory));
  s.add("F_sep", "N", std::move(sep)).add("collisions", "1", std::move(count));
  s.add("bonded", "1", std::move(nbonded)).add("fraction_bonded", "1", std::move(fraction));
  const char* qn[] = {"05", "25", "50", "75", "95"};
  for (int q = 0; q < 5; ++q) s.add(std::string("a_q") + qn[q], "m", std::move(aq[q]));
  for (int q = 0; q < 5; ++q) s.add(std::string("F_vdw_q") + qn[q], "N", std::move(Fq[q]));
  s.meta["bonded_rule"] = kBondedRule;
  s.meta["quantiles"] = "linear interpolation between order statistics (type 7)";
  return s;
}

Table histogram_table(const Evaluated& e, int bins_per_decade) {
  std::vector<std::string> h_theory, h_quantity, h_unit;
  std::vector<double> h_low, h_high;
  std::vector<std::int64_t> h_count;
  auto histogram = [&](const char* th, const char* quantity, const char* unit,
                       const std::vector<double>& x) {
    const LogHistogram h = log_histogram(x, bins_per_decade);
    auto row = [&](double lo, double hi, std::int64_t c) {
      h_theory.emplace_back(th), h_quantity.emplace_back(quantity), h_unit.emplace_back(unit);
      h_low.push_back(lo), h_high.push_back(hi), h_count.push_back(c);
    };
    if (h.zeros) row(0, 0, h.zeros);
    for (std::size_t i = 0; i < h.count.size(); ++i) row(h.low[i], h.high[i], h.count[i]);
  };
  for (int t = 0; t < kTheories; ++t) {
    histogram(kTheoryNames[t], "contact_radius", "m", e.a[t]);
    if (t == kRp) histogram(kTheoryNames[t], "depth", "m", e.H_p);
    if (t == kDmt) histogram(kTheoryNames[t], "overlap", "m", e.delta);
    histogram(kTheoryNames[t], "attraction", "N", e.Fv[t]);
  }
  Table h;
  h.add("theory", std::move(h_theory)).add("quantity", std::move(h_quantity));
  h.add("unit", std::move(h_unit)).add("bin_low", "1", std::move(h_low));
  h.add("bin_high", "1", std::move(h_high)).add("count", "1", std::move(h_count));
  h.meta["bins_per_decade"] = std::to_string(bins_per_decade);
  h.meta["levels"] = "every coverage level together (the bonds table has them apart)";
  h.meta["figures"] =
      "thesis Figs 4.31 (rp depth), 4.32 (rp contact_radius), 4.33 (dmt contact_radius), 4.34 "
      "(dmt overlap), 4.35 (jkr), 4.36 (mp), 4.37-4.40 (dmt, jkr, mp, rp attraction)";
  return h;
}

std::string fmt3(double x) {
  char f[32];
  std::snprintf(f, sizeof f, "%.3g", x);
  return f;
}

}  // namespace

std::optional<GuestHostTables> guest_host_tables(const GuestHostInput& in,
                                                 const SelectedCollisions& selected,
                                                 const std::vector<GuestRow>& guests,
                                                 const std::function<bool(double)>& keep_going) {
  const std::size_t n = guests.size();
  double P_lo = std::numeric_limits<double>::infinity(), P_hi = 0;
  for (const GuestRow& g : guests)
    P_lo = std::min(P_lo, g.guest_load), P_hi = std::max(P_hi, g.guest_load);
  const GuestHostModel model(in, n ? P_lo : 0, n ? P_hi : 0, n);
  auto evaluated = evaluate(model, selected, guests, keep_going);
  if (!evaluated) return std::nullopt;
  Evaluated& e = *evaluated;
  const double R1 = in.guest_radius;

  GuestHostTables out;
  out.summary = summary_table(model, e);
  out.histograms = histogram_table(e, in.bins_per_decade);

  // Validity (maic/validity.hpp) of the contact solution applied: the parabolic theories up to
  // a = 0.3 R_guest, the sphere solutions beyond (maic/contact/finite_strain.hpp), which exist
  // for a < R_guest; Maugis-Pollock's plastic radius below the guest radius; Rogers-Reed's depth
  // H_p below the guest radius (r_p^2 = 2 R H_p).
  const ValidRange applied{0.0, R1, "m",
                           "parabolic contact below 0.3 R_guest, the sphere solution (Sneddon "
                           "1965, Maugis 1995) up to R_guest"};
  std::string outside, finite;
  std::size_t outside_max = 0;
  for (int t : {kHertz, kDmt, kJkr, kMd, kMp, kAuto}) {
    const OutOfRange o = count_out_of_range(applied, e.a[t]);
    if (t != kMp && e.finite[t])
      finite += std::string(finite.empty() ? "" : ", ") + kTheoryNames[t] + " " +
                std::to_string(e.finite[t]);
    if (o.outside() == 0) continue;
    outside_max = std::max(outside_max, o.outside());
    outside += std::string(outside.empty() ? "" : ", ") + kTheoryNames[t] + " " +
               std::to_string(o.outside()) + " (farthest " + fmt3(o.worst_above) + "x)";
  }

  Table& b = out.bonds;
  b.add("collision", "1", std::move(e.collision));
  b.add("normal_velocity", "m/s", std::move(e.velocity));
  b.add("max_normal_force", "N", std::move(e.force));
  b.add("dem_force", "N", std::move(e.dem_force));
  b.add("coverage", "1", std::move(e.coverage));
  b.add("mean_loaded_guests", "1", std::move(e.mean_loaded));
  b.add("loaded_guests", "1", std::move(e.loaded));
  b.add("guest_load", "N", std::move(e.load));
  b.add("loaded_disc_area", "m^2", std::move(e.disc));
  for (int t : {kHertz, kDmt, kJkr, kMd, kMp})
    b.add(std::string("a_") + kTheoryNames[t], "m", std::vector<double>(e.a[t]));
  b.add("r_p", "m", std::vector<double>(e.a[kRp]));
  b.add("H_p", "m", std::move(e.H_p));
  b.add("delta_dmt", "m", std::move(e.delta));
  b.add("a_auto", "m", std::vector<double>(e.a[kAuto]));
  b.add("F_vdw", "N", std::vector<double>(n, model.F_vdw()));
  for (int t = 0; t < kTheories; ++t)
    b.add(std::string("F_vdw_") + kTheoryNames[t], "N", std::move(e.Fv[t]));
  b.add("F_sep_dmt", "N", std::vector<double>(n, model.F_sep_dmt()));
  b.add("F_sep_jkr", "N", std::vector<double>(n, model.F_sep_jkr()));
  b.add("F_sep_md", "N", std::vector<double>(n, model.F_sep_md()));
  b.add("tabor", "1", std::vector<double>(n, model.tabor()));
  b.add("regime", std::vector<std::string>(n, model.regime()));
  for (int t = 0; t < kTheories; ++t)
    b.add(std::string("bonded_") + kTheoryNames[t], "1", std::move(e.bonded[t]));

  for (int t : {kHertz, kDmt, kJkr, kMd, kMp})
    set_valid_range(b, std::string("a_") + kTheoryNames[t], applied);
  set_valid_range(b, "a_auto", applied);
  set_valid_range(b, "H_p", {0.0, R1, "m", "Rogers-Reed: H_p below the guest radius"});
  auto& m = b.meta;
  m["guest"] = in.guest.name;
  m["host"] = in.host.name;
  m[schemas::meta::kGuestRadius] = format_exact(in.guest_radius);
  m[schemas::meta::kGuestDensity] = format_exact(in.guest.density);
  m[schemas::meta::kHostDensity] = format_exact(in.host.density);
  m[schemas::meta::kHostRadius] = format_exact(in.host_radius);
  m["yield_stress"] = format_g(in.yield_stress, 10);
  m["yield_pressure"] = format_g(model.yield_pressure(), 10);
  m["hardness"] = format_g(model.hardness(), 10);
  m["vdw_separation"] = format_g(in.separation, 10);
  m["formulas"] = in.formulas == impact::RogersReedInput::Formulas::thesis ? "thesis" : "corrected";
  m["R_eff"] = format_g(model.R_eff(), 10);
  m["K"] = format_g(model.K(), 10);
  m["E_star"] = format_g(model.E_star(), 10);
  m["work_of_adhesion"] = format_g(model.w(), 10);
  m["hamaker_combined"] = format_g(model.A12(), 10);
  m["psi"] = format_g(model.psi(), 10);
  m["tabor"] = format_g(model.tabor(), 10);
  m["maugis_lambda"] = format_g(model.lambda(), 10);
  m["regime"] = model.regime();
  m["F_vdw"] = format_g(model.F_vdw(), 10);
  m["F_sep_dmt"] = format_g(model.F_sep_dmt(), 10);
  m["F_sep_jkr"] = format_g(model.F_sep_jkr(), 10);
  m["F_sep_md"] = format_g(model.F_sep_md(), 10);
  m["bonded_rule"] = kBondedRule;
  m["a_md_method"] = model.md_method();
  m["guests_evaluated"] = std::to_string(n);
  m["collisions_selected"] = std::to_string(selected.rows.size());
  m["contact_solution"] =
      "parabolic (Hertz, DMT, JKR, Maugis-Dugdale) while a <= 0.3 R_guest; beyond, the exact "
      "sphere: Sneddon 1965's rigid sphere on a half-space, with the JKR edge term (Maugis 1995), "
      "the DMT force, or the Maugis-Dugdale adhesive load at the same radius";
  m["finite_strain_rows"] = finite.empty() ? "none" : finite;
  m["contact_radius_outside_applied_range"] = outside.empty() ? "none" : outside;
  m["host_yields_rows"] = std::to_string(e.plastic) + " of " + std::to_string(n) +
                          " (Hertz mean pressure above the hardness H = 3 Y)";
  m["host_disc_wider_rows"] = std::to_string(e.host_disc_wider);
  m["rp_H_p_above_guest_radius"] = std::to_string(e.rp_invalid);

  if (selected.rows.empty())
    out.warnings.push_back("no collision of the selected pairs in the input table");
  if (outside_max > 0)
    out.warnings.push_back("up to " + std::to_string(outside_max) + " of " + std::to_string(n) +
                           " guest contacts reach the guest radius (" + outside +
                           "): beyond every contact solution (docs/errata.md I41)");
  if (e.plastic > 0)
    out.warnings.push_back(
        std::to_string(e.plastic) + " of " + std::to_string(n) +
        " guest contacts have an elastic mean pressure above the hardness H = " +
        format_g(model.hardness()) +
        " Pa: the host yields there, the elastic radii (hertz, dmt, jkr, md) are too small and "
        "the plastic one applies (mp; auto takes the larger)");
  if (e.rp_invalid > 0)
    out.warnings.push_back("Rogers-Reed: H_p >= guest radius in " + std::to_string(e.rp_invalid) +
                           " of " + std::to_string(n) +
                           " guests; r_p^2 = 2 R H_p has no meaning there (docs/errata.md I28)");
  if (e.negative_root > 0)
    out.warnings.push_back("thesis formulas: " + std::to_string(e.negative_root) +
                           " guests below psi = " + format_g(model.psi()) +
                           " m/s got the thesis's squared negative root, a nonzero r_p for an "
                           "elastic impact (docs/errata.md I16)");
  if (!model.md_warning().empty()) out.warnings.push_back(model.md_warning());
  return out;
}

}  // namespace maic::impact_plugin
