// The tables of impact.guest_host: one bonds row per evaluated guest (a selected collision at a
// coverage level), the summary per level and theory, the histograms, the validity counts. Each
// table's columns are declared once, with how its row fills them (maic/table_rows.hpp): the
// output schemas and the tables come from the same lists.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>

#include "maic/errors.hpp"
#include "maic/schemas/meta.hpp"
#include "maic/table_rows.hpp"
#include "maic/validity.hpp"
#include "plugin/guest_host.hpp"
#include "plugin/load_sharing.hpp"
#include "plugin/statistics.hpp"
#include "plugin/text.hpp"

namespace maic::impact_plugin {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::array<const char*, 5> kQuantileNames = {"05", "25", "50", "75", "95"};

// One bonds row: a guest at a selected collision and coverage level (its GuestRow), what the
// collisions table gives it, and what the model makes of it.
struct BondRow : GuestRow {
  double velocity = 0;                    // the row's normal_velocity [m/s]
  double force = 0;                       // the collision's peak force, the DEM's or rebuilt [N]
  double dem_force = 0;                   // the row's max_normal_force [N]
  GuestHostModel::Row r{};                // radii, depth, approach, attractions
  std::array<bool, kTheories> bonded{};   // F[t] > the theory's separation force
  const GuestHostModel* model = nullptr;  // the pair's constants, the same on every row
};

const char* theory(int t) {
  return kTheoryNames[static_cast<std::size_t>(t)];
}

// The names of the bonds columns per theory: the declaration below and the summary, the
// histograms and the validity counts, which read the bonds table back, use the same.
std::string radius_column(int t) {
  return t == kRp ? "r_p" : std::string("a_") + theory(t);
}
std::string attraction_column(int t) {
  return std::string("F_vdw_") + theory(t);
}
std::string bonded_column(int t) {
  return std::string("bonded_") + theory(t);
}

void add_guest_columns(TableRows<BondRow>& b) {
  b.add("collision", "1", "row of the collision in the input table (0-based)", &BondRow::row)
      .add("normal_velocity", "m/s", "impact velocity of the guest (the row's)", &BondRow::velocity)
      .add("max_normal_force", "N",
           "the host-host collision's peak force: the row's, or rebuilt by Hertz impact (meta "
           "force_from)",
           &BondRow::force)
      .add("dem_force", "N", "the row's max_normal_force (the DEM's peak force)",
           &BondRow::dem_force)
      .add("coverage", "1",
           "projected guest coverage of each host surface at which the force is shared",
           &BondRow::coverage)
      .add("mean_loaded_guests", "1", "1 + the guests expected in the loaded disc of both surfaces",
           &BondRow::mean_loaded)
      .add("loaded_guests", "1", "guests sharing the force (the Poisson draw)", &BondRow::loaded)
      .add("guest_load", "N", "load P on this guest's contact: max_normal_force / loaded_guests",
           &BondRow::guest_load)
      .add("loaded_disc_area", "m^2",
           "pi rho_l^2, the disc where the gap is narrower than a guest (0: not shared)",
           &BondRow::disc_area);
}

void add_contact_columns(TableRows<BondRow>& b) {
  const auto a = [](int t) { return [t](const BondRow& x) { return x.r.a[t]; }; };
  b.add(radius_column(kHertz), "m",
        "Hertz contact radius, a^3 = P R_eff/K (Sneddon's sphere beyond 0.3 R_guest)", a(kHertz))
      .add(radius_column(kDmt), "m",
           "DMT contact radius, a^3 = R_eff (P + 2 pi w R_eff)/K (sphere beyond 0.3 R_guest)",
           a(kDmt))
      .add(radius_column(kJkr), "m",
           "JKR contact radius (thesis eq 4.44; Maugis 1995's sphere beyond 0.3 R_guest)", a(kJkr))
      .add(radius_column(kMd), "m",
           "Maugis-Dugdale contact radius, load-stable branch (sphere beyond 0.3 R_guest)", a(kMd))
      .add(radius_column(kMp), "m",
           "Maugis-Pollock fully plastic radius, pi a^2 H = P + 2 pi w R_eff", a(kMp))
      .add(radius_column(kRp), "m", "Rogers-Reed radius of the plastic zone at the row's velocity",
           a(kRp))
      .add("H_p", "m", "Rogers-Reed depth of permanent deformation",
           [](const BondRow& x) { return x.r.H_p; })
      .add("delta_dmt", "m",
           "DMT/Hertz approach a_dmt^2/R_eff (thesis eq 4.43, Fig 4.34; Sneddon's beyond 0.3 R)",
           [](const BondRow& x) { return x.r.delta_dmt; })
      .add(radius_column(kAuto), "m",
           "the contact as the materials allow it: the larger of a_md and a_mp", a(kAuto));
}

void add_force_columns(TableRows<BondRow>& b) {
  b.add("F_vdw", "N", "vdW force of the undeformed spheres (eq 4.46)",
        [](const BondRow& x) { return x.model->F_vdw(); });
  for (int t = 0; t < kTheories; ++t)
    b.add(attraction_column(t), "N",
          std::string("F_vdw plus the eq 4.47 term with the ") + theory(t) + " radius",
          [t](const BondRow& x) { return x.r.F[t]; });
  b.add("F_sep_dmt", "N", "DMT separation force 2 pi w R_eff",
        [](const BondRow& x) { return x.model->F_sep_dmt(); })
      .add("F_sep_jkr", "N", "JKR separation force 1.5 pi w R_eff",
           [](const BondRow& x) { return x.model->F_sep_jkr(); })
      .add("F_sep_md", "N", "Maugis-Dugdale separation force",
           [](const BondRow& x) { return x.model->F_sep_md(); })
      .add("tabor", "1", "Tabor parameter mu (z0 = vdw_separation)",
           [](const BondRow& x) { return x.model->tabor(); })
      .add("regime", "1", "adhesion regime of mu (Johnson-Greenwood map)",
           [](const BondRow& x) -> const std::string& { return x.model->regime(); });
  for (int t = 0; t < kTheories; ++t)
    b.add(bonded_column(t), "1",
          "1 when F_vdw_" + std::string(theory(t)) +
              " exceeds its separation force (meta bonded_rule)",
          [t](const BondRow& x) { return x.bonded[t]; });
}

const TableRows<BondRow>& bond_rows() {
  static const TableRows<BondRow> rows = [] {
    TableRows<BondRow> b;
    add_guest_columns(b);
    add_contact_columns(b);
    add_force_columns(b);
    return b;
  }();
  return rows;
}

// One summary row per (coverage level, theory).
struct SummaryRow {
  double coverage = 0;
  std::string theory, separation_theory;
  double F_sep = 0;
  std::int64_t collisions = 0, bonded = 0;
  double fraction_bonded = 0;
  std::array<double, kQuantileNames.size()> a_q{}, F_q{};
};

const TableRows<SummaryRow>& summary_rows() {
  static const TableRows<SummaryRow> rows = [] {
    TableRows<SummaryRow> s;
    s.add("coverage", "1", "the coverage level (see bonds)", &SummaryRow::coverage)
        .add("theory", "1", "hertz, dmt, jkr, md, mp or rp (Rogers-Reed r_p)", &SummaryRow::theory)
        .add("separation_theory", "1", "whose separation force it is compared with",
             &SummaryRow::separation_theory)
        .add("F_sep", "N", "that separation force", &SummaryRow::F_sep)
        .add("collisions", "1", "selected collisions", &SummaryRow::collisions)
        .add("bonded", "1", "collisions with bonded_<theory> = 1", &SummaryRow::bonded)
        .add("fraction_bonded", "1", "bonded / collisions", &SummaryRow::fraction_bonded);
    for (std::size_t q = 0; q < kQuantileNames.size(); ++q)
      s.add(std::string("a_q") + kQuantileNames[q], "m",
            std::string(kQuantileNames[q]) + " % quantile of the contact radius",
            [q](const SummaryRow& x) { return x.a_q[q]; });
    for (std::size_t q = 0; q < kQuantileNames.size(); ++q)
      s.add(std::string("F_vdw_q") + kQuantileNames[q], "N",
            std::string(kQuantileNames[q]) + " % quantile of the attraction",
            [q](const SummaryRow& x) { return x.F_q[q]; });
    return s;
  }();
  return rows;
}

struct HistogramRow {
  std::string theory, quantity, unit;
  double bin_low = 0, bin_high = 0;
  std::int64_t count = 0;
};

const TableRows<HistogramRow>& histogram_rows() {
  static const TableRows<HistogramRow> rows =
      TableRows<HistogramRow>()
          .add("theory", "1", "hertz, dmt, jkr, md, mp or rp", &HistogramRow::theory)
          .add("quantity", "1", "contact_radius, attraction, depth or overlap",
               &HistogramRow::quantity)
          .add("unit", "1", "SI unit of bin_low and bin_high (m or N)", &HistogramRow::unit)
          .add("bin_low", "1", "lower bin edge, in `unit` (0 for the zeros)",
               &HistogramRow::bin_low)
          .add("bin_high", "1", "upper bin edge, in `unit` (0 for the zeros)",
               &HistogramRow::bin_high)
          .add("count", "1", "collisions in the bin", &HistogramRow::count);
  return rows;
}

// What the meta and the warnings count over the guests.
struct Counts {
  std::array<std::size_t, kTheories> finite{};
  std::size_t rp_invalid = 0, negative_root = 0, plastic = 0, host_disc_wider = 0;
};

// The bonds table, written row by row (a million guests do not fit twice), and its counts.
struct Evaluated {
  Table bonds;
  Counts counts;
};

std::optional<Evaluated> evaluate(const GuestHostModel& model, const SelectedCollisions& sel,
                                  const std::vector<GuestRow>& guests,
                                  const std::function<bool(double)>& keep_going) {
  const std::size_t n = guests.size();
  Evaluated e;
  Counts& c = e.counts;
  TableRows<BondRow>::Writer bonds = bond_rows().writer(n);
  std::array<double, kTheories> F_sep;
  for (int t = 0; t < kTheories; ++t) F_sep[t] = model.separation_force(static_cast<Theory>(t));
  constexpr std::size_t kBlock = 1 << 14;
  BondRow b;
  b.model = &model;
  for (std::size_t i = 0; i < n; ++i) {
    if (i % kBlock == 0 && keep_going && !keep_going(static_cast<double>(i) / n))
      return std::nullopt;
    static_cast<GuestRow&>(b) = guests[i];
    b.velocity = (*sel.velocity)[b.row];
    b.force = (*sel.force)[b.row];
    b.dem_force = (*sel.dem_force)[b.row];
    b.r = model.evaluate(b.guest_load, b.velocity);
    c.host_disc_wider += b.host_disc_wider;
    for (int t = 0; t < kTheories; ++t) {
      b.bonded[t] = b.r.F[t] > F_sep[t];
      c.finite[t] += b.r.finite[t];
    }
    // The host yields when the elastic (Hertz) mean pressure exceeds the hardness: the elastic
    // radii are then too small and the plastic one (mp, and auto) applies.
    const double a_h = b.r.a[kHertz];
    c.plastic += a_h > 0 && b.guest_load / (std::numbers::pi * a_h * a_h) > model.hardness();
    c.rp_invalid += !b.r.rp_valid;
    c.negative_root += b.r.thesis_negative_root;
    bonds.add(b);
  }
  e.bonds = std::move(bonds).table();
  return e;
}

// The summary rows of one coverage level (idx: its rows of the bonds table). Radii except r_p
// are non-decreasing in the guest's load, attractions in the radius, so their quantiles follow
// from the load's.
void add_level(const GuestHostModel& model, const Table& bonds, double theta,
               const std::vector<std::size_t>& idx, std::vector<SummaryRow>& out) {
  const std::vector<double> probs = {0.05, 0.25, 0.50, 0.75, 0.95};
  const auto& load = bonds.f64("guest_load");
  const auto& r_p = bonds.f64(radius_column(kRp));
  std::vector<double> P, rp;
  for (std::size_t i : idx) P.push_back(load[i]), rp.push_back(r_p[i]);
  const auto P_points = quantile_points(P, probs);
  const auto rp_points = quantile_points(rp, probs);
  for (int t = 0; t < kTheories; ++t) {
    const auto& bonded = bonds.i64(bonded_column(t));
    std::size_t b = 0;
    for (std::size_t i : idx) b += bonded[i] != 0;
    SummaryRow& s = out.emplace_back();
    s.coverage = theta;
    s.theory = theory(t);
    s.separation_theory = model.separation_theory(static_cast<Theory>(t));
    s.F_sep = model.separation_force(static_cast<Theory>(t));
    s.collisions = static_cast<std::int64_t>(idx.size());
    s.bonded = static_cast<std::int64_t>(b);
    s.fraction_bonded = idx.empty() ? kNaN : static_cast<double>(b) / idx.size();
    for (std::size_t q = 0; q < probs.size(); ++q) {
      if (idx.empty()) {
        s.a_q[q] = s.F_q[q] = kNaN;
        continue;
      }
      QuantilePoint qa = rp_points[q];
      if (t != kRp)
        qa = {model.evaluate(P_points[q].lo, 0).a[t], model.evaluate(P_points[q].hi, 0).a[t],
              P_points[q].frac};
      const QuantilePoint qF{model.attraction(qa.lo), model.attraction(qa.hi), qa.frac};
      s.a_q[q] = qa.value();
      s.F_q[q] = qF.value();
    }
  }
}

Table summary_table(const GuestHostModel& model, const Table& bonds) {
  const auto& coverage = bonds.f64("coverage");
  std::map<double, std::vector<std::size_t>> by_level;
  for (std::size_t i = 0; i < coverage.size(); ++i) by_level[coverage[i]].push_back(i);
  if (by_level.empty()) by_level[0.0] = {};
  std::vector<SummaryRow> out;
  for (const auto& [theta, idx] : by_level) add_level(model, bonds, theta, idx, out);
  Table s = summary_rows().table(out);
  s.meta["bonded_rule"] = kBondedRule;
  s.meta["quantiles"] = "linear interpolation between order statistics (type 7)";
  return s;
}

Table histogram_table(const Table& bonds, int bins_per_decade) {
  std::vector<HistogramRow> out;
  auto histogram = [&](int t, const char* quantity, const char* unit, const std::string& column) {
    const LogHistogram h = log_histogram(bonds.f64(column), bins_per_decade);
    if (h.zeros) out.push_back({theory(t), quantity, unit, 0, 0, h.zeros});
    for (std::size_t i = 0; i < h.count.size(); ++i)
      out.push_back({theory(t), quantity, unit, h.low[i], h.high[i], h.count[i]});
  };
  for (int t = 0; t < kTheories; ++t) {
    histogram(t, "contact_radius", "m", radius_column(t));
    if (t == kRp) histogram(t, "depth", "m", "H_p");
    if (t == kDmt) histogram(t, "overlap", "m", "delta_dmt");
    histogram(t, "attraction", "N", attraction_column(t));
  }
  Table h = histogram_rows().table(out);
  h.meta["bins_per_decade"] = std::to_string(bins_per_decade);
  h.meta["levels"] = "every coverage level together (the bonds table has them apart)";
  h.meta["figures"] =
      "thesis Figs 4.31 (rp depth), 4.32 (rp contact_radius), 4.33 (dmt contact_radius), 4.34 "
      "(dmt overlap), 4.35 (jkr), 4.36 (mp), 4.37-4.40 (dmt, jkr, mp, rp attraction)";
  return h;
}

// Validity (maic/validity.hpp) of the contact solution applied: the parabolic theories up to
// a = 0.3 R_guest, the sphere solutions beyond (maic/contact/finite_strain.hpp), which exist
// for a < R_guest; Maugis-Pollock's plastic radius below the guest radius; Rogers-Reed's depth
// H_p below the guest radius (r_p^2 = 2 R H_p).
struct Validity {
  ValidRange applied;
  std::string outside, finite;  // per theory, for the meta
  std::size_t outside_max = 0;
};

Validity validity(const Table& bonds, const Counts& c, double R1) {
  Validity v{{0.0, R1, "m",
              "parabolic contact below 0.3 R_guest, the sphere solution (Sneddon 1965, Maugis "
              "1995) up to R_guest"}};
  for (int t : {kHertz, kDmt, kJkr, kMd, kMp, kAuto}) {
    const OutOfRange o = count_out_of_range(v.applied, bonds.f64(radius_column(t)));
    if (t != kMp && c.finite[t])
      v.finite +=
          std::string(v.finite.empty() ? "" : ", ") + theory(t) + " " + std::to_string(c.finite[t]);
    if (o.outside() == 0) continue;
    v.outside_max = std::max(v.outside_max, o.outside());
    v.outside += std::string(v.outside.empty() ? "" : ", ") + theory(t) + " " +
                 std::to_string(o.outside()) + " (farthest " + format_g(o.worst_above, 3) + "x)";
  }
  return v;
}

void set_bonds_meta(Table& b, const GuestHostInput& in, const GuestHostModel& model) {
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
  m["contact_solution"] =
      "parabolic (Hertz, DMT, JKR, Maugis-Dugdale) while a <= 0.3 R_guest; beyond, the exact "
      "sphere: Sneddon 1965's rigid sphere on a half-space, with the JKR edge term (Maugis 1995), "
      "the DMT force, or the Maugis-Dugdale adhesive load at the same radius";
}

// The counts of the rows, in the meta.
void set_counts_meta(Table& b, const Counts& c, const Validity& v, std::size_t selected) {
  const std::size_t n = b.rows();
  auto& m = b.meta;
  m["guests_evaluated"] = std::to_string(n);
  m["collisions_selected"] = std::to_string(selected);
  m["finite_strain_rows"] = v.finite.empty() ? "none" : v.finite;
  m["contact_radius_outside_applied_range"] = v.outside.empty() ? "none" : v.outside;
  m["host_yields_rows"] = std::to_string(c.plastic) + " of " + std::to_string(n) +
                          " (Hertz mean pressure above the hardness H = 3 Y)";
  m["host_disc_wider_rows"] = std::to_string(c.host_disc_wider);
  m["rp_H_p_above_guest_radius"] = std::to_string(c.rp_invalid);
}

std::vector<std::string> warnings(const GuestHostModel& model, const Counts& c, std::size_t rows,
                                  const Validity& v, std::size_t selected) {
  const std::string n = std::to_string(rows);
  std::vector<std::string> out;
  if (selected == 0) out.push_back("no collision of the selected pairs in the input table");
  if (v.outside_max > 0)
    out.push_back("up to " + std::to_string(v.outside_max) + " of " + n +
                  " guest contacts reach the guest radius (" + v.outside +
                  "): beyond every contact solution (docs/errata.md I41)");
  if (c.plastic > 0)
    out.push_back(std::to_string(c.plastic) + " of " + n +
                  " guest contacts have an elastic mean pressure above the hardness H = " +
                  format_g(model.hardness()) +
                  " Pa: the host yields there, the elastic radii (hertz, dmt, jkr, md) are too "
                  "small and the plastic one applies (mp; auto takes the larger)");
  if (c.rp_invalid > 0)
    out.push_back("Rogers-Reed: H_p >= guest radius in " + std::to_string(c.rp_invalid) + " of " +
                  n + " guests; r_p^2 = 2 R H_p has no meaning there (docs/errata.md I28)");
  if (c.negative_root > 0)
    out.push_back("thesis formulas: " + std::to_string(c.negative_root) +
                  " guests below psi = " + format_g(model.psi()) +
                  " m/s got the thesis's squared negative root, a nonzero r_p for an elastic "
                  "impact (docs/errata.md I16)");
  if (!model.md_warning().empty()) out.push_back(model.md_warning());
  return out;
}

}  // namespace

Schema bonds_schema() {
  return bond_rows().schema("impact_bonds", "one row per selected collision: a guest on the host");
}

Schema bond_summary_schema() {
  return summary_rows().schema("impact_bond_summary",
                               "one row per coverage level and contact theory");
}

Schema histograms_schema() {
  return histogram_rows().schema(
      "impact_histograms",
      "long format, log-spaced bins (edges 10^(k/bins_per_decade)); zeros in a [0, 0] bin");
}

std::optional<GuestHostTables> guest_host_tables(const GuestHostInput& in,
                                                 const SelectedCollisions& selected,
                                                 const std::vector<GuestRow>& guests,
                                                 const std::function<bool(double)>& keep_going) {
  const std::size_t n = guests.size();
  double P_lo = std::numeric_limits<double>::infinity(), P_hi = 0;
  for (const GuestRow& g : guests)
    P_lo = std::min(P_lo, g.guest_load), P_hi = std::max(P_hi, g.guest_load);
  const GuestHostModel model(in, n ? P_lo : 0, n ? P_hi : 0, n);
  auto e = evaluate(model, selected, guests, keep_going);
  if (!e) return std::nullopt;
  GuestHostTables out;
  Table& b = out.bonds = std::move(e->bonds);
  const Validity v = validity(b, e->counts, in.guest_radius);
  out.summary = summary_table(model, b);
  out.histograms = histogram_table(b, in.bins_per_decade);
  out.warnings = warnings(model, e->counts, n, v, selected.rows.size());
  for (int t : {kHertz, kDmt, kJkr, kMd, kMp, kAuto})
    set_valid_range(b, radius_column(t), v.applied);
  set_valid_range(b, "H_p", {0.0, in.guest_radius, "m", "Rogers-Reed: H_p below the guest radius"});
  set_bonds_meta(b, in, model);
  set_counts_meta(b, e->counts, v, selected.rows.size());
  return out;
}

}  // namespace maic::impact_plugin
