#include "plugin/sticking_law.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "engine/vdw.hpp"
#include "maic/contact/elastic.hpp"
#include "maic/contact/spheres.hpp"
#include "maic/contact/sticking.hpp"
#include "maic/schemas/critical_velocity.hpp"
#include "maic/table_rows.hpp"
#include "maic/validity.hpp"
#include "plugin/materials.hpp"
#include "plugin/pair_params.hpp"
#include "plugin/sticking_fit.hpp"
#include "plugin/text.hpp"

namespace maic::impact_plugin {

namespace fs = std::filesystem;

namespace {

// --- the calibration this component ships (docs/sticking.md "The ladder") -----------------------
// FITTED, not theory: workflows/md_size_ladder.yaml's fit node (LJ argon, epsilon_12 = 0.1,
// cold, head-on, 2 lattice orientations at each of 7 sizes of 135-26000 molecules, D = 2.44-12.7
// nm; s = 207-1077), weighted least squares of ln(v_md/v_law) on ln s, errors scaled by
// sqrt(chi2/dof) only above 1 (chi2/dof = 0.31). 95 % intervals (Student t, dof 5): prefactor
// 0.588-1.567, exponent -1.833 to 0.039 (the law's -5/6 inside). Run of 2026-12-20.
constexpr double kAlpha = 0.960398, kLnAlphaSe = 0.190743, kBeta = -0.897149, kBetaSe = 0.364583;
constexpr double kSref = 395.165, kSmin = 207.398, kSmax = 1077.49;
constexpr int kDof = 5;
// Johnson, Contact Mechanics (1985) sec. 6.2: first yield of a Hertz contact at a peak pressure
// p0 = 1.60 Y (nu = 0.3; 1.61 at nu = 0.25, 1.58 at nu = 0.5 would need the body's nu, which the
// factor's spread does not justify).
constexpr double kFirstYieldFactor = 1.60;

struct Pair {
  Material guest, host;
};

Pair resolve(const Params& p, const std::optional<fs::path>& workflow_dir) {
  const auto file = materials_file(p, workflow_dir);
  if (!file) throw Error("impact.sticking_law: cannot locate the materials file");
  if (!fs::exists(*file)) {
    if (p.given("materials"))
      throw InputError(p.value("materials").where(), "materials: no such file: " + file->string());
    throw Error("the materials file shipped with the plugin is missing: " + file->string());
  }
  const MaterialLibrary lib = MaterialLibrary::load(*file);
  return {resolve_material(p.value("guest"), "guest", lib),
          resolve_material(p.value("host"), "host", lib)};
}

std::string materials_text(const Params& p, const fs::path& workflow_dir) {
  const auto file = materials_file(p, workflow_dir);
  if (!file) return {};
  std::ifstream in(*file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// The law's inputs for the pair (SI).
struct Contact {
  double w = 0, E_star = 0, R_star = 0, m_star = 0, s = 0, v_law = 0, p_y = 0, v_yield = 0;
  double tabor = 0;
  std::string yielding;
};

Contact contact_of(const Pair& pair, double r_g, double r_h, double z0) {
  const Material &g = pair.guest, &h = pair.host;
  Contact c;
  c.w = impact::work_of_adhesion(g.surface_energy_dispersive, g.surface_energy_polar,
                                 h.surface_energy_dispersive, h.surface_energy_polar);
  c.E_star = contact::reduced_modulus(g.youngs_modulus, g.poisson_ratio, h.youngs_modulus,
                                      h.poisson_ratio);
  c.R_star = contact::effective_radius(r_g, r_h);
  const double m_g = 4.0 / 3.0 * std::numbers::pi * g.density * r_g * r_g * r_g;
  const double m_h = 4.0 / 3.0 * std::numbers::pi * h.density * r_h * r_h * r_h;
  c.m_star = m_g * m_h / (m_g + m_h);
  c.s = contact::adhesion_size_parameter(c.w, c.R_star, c.E_star);
  c.v_law = contact::thornton_ning_sticking_velocity(c.w, c.R_star, c.E_star, c.m_star);
  const Material& soft = g.yield_stress <= h.yield_stress ? g : h;
  c.yielding = soft.name;
  c.p_y = kFirstYieldFactor * soft.yield_stress;
  c.v_yield = contact::thornton_ning_yield_velocity(c.p_y, c.R_star, c.E_star, c.m_star);
  c.tabor = contact::tabor_parameter(c.w, c.R_star, c.E_star, z0);
  return c;
}

// The calibration: from the parameters, or fitted on the ladder inputs.
struct Calibration {
  StickingFit fit;
  std::string source;
  std::vector<LadderPoint> points;
  std::vector<std::string> skipped;
};

const char* const kCalibrationParams[] = {
    "prefactor",           "prefactor_ln_error", "exponent",
    "exponent_error",      "reference_size",     "calibrated_size_min",
    "calibrated_size_max", "calibration_dof"};

Calibration calibration_from_params(const Params& p) {
  Calibration c;
  c.fit.alpha = p.real("prefactor");
  c.fit.ln_alpha_se = p.real("prefactor_ln_error");
  c.fit.beta = p.real("exponent");
  c.fit.beta_se = p.real("exponent_error");
  c.fit.s_ref = p.real("reference_size");
  c.fit.s_min = p.real("calibrated_size_min");
  c.fit.s_max = p.real("calibrated_size_max");
  c.fit.dof = static_cast<int>(p.integer("calibration_dof"));
  bool defaults = true;
  for (const char* k : kCalibrationParams) defaults = defaults && !p.given(k);
  c.source = defaults ? "the parameters' defaults: the fit on workflows/md_size_ladder.yaml "
                        "(docs/sticking.md)"
                      : "the parameters (prefactor, exponent, ...) as given";
  return c;
}

void check_sizes(const Params& p) {
  if (p.real("guest_radius") >= p.real("host_radius"))
    throw InputError(p.value("guest_radius").where(),
                     "guest_radius: " + format_g(p.real("guest_radius")) +
                         " m is not smaller than host_radius (" + format_g(p.real("host_radius")) +
                         " m); allowed range (0, host_radius)");
  if (!(p.real("calibrated_size_max") > p.real("calibrated_size_min")))
    throw InputError(p.value("calibrated_size_max").where(),
                     "calibrated_size_max: must exceed calibrated_size_min (" +
                         format_g(p.real("calibrated_size_min")) + "); allowed range (" +
                         format_g(p.real("calibrated_size_min")) + ", inf)");
}

// The guest diameter at which the pair's size parameter is s (R* = s w/E*, 1/R* = 1/r_g + 1/r_h).
double guest_diameter_at(double s, const Contact& c, double r_h) {
  const double R = s * c.w / c.E_star;
  return R < r_h ? 2.0 / (1.0 / R - 1.0 / r_h) : std::numeric_limits<double>::infinity();
}

ValidRange diameter_range(const StickingFit& f, const Contact& c, double r_h) {
  return {guest_diameter_at(f.s_min, c, r_h), std::numeric_limits<double>::infinity(), "m",
          "the continuum sticking law, calibrated by MD from adhesion size s = R* E*/w = " +
              format_g(f.s_min, 3) +
              " up (the ladder's smallest fitted size; larger s is the "
              "continuum side the law is made for)"};
}

struct Quantiles {
  std::vector<double> p, v;
  double median = 0, ln_sigma = 0, t95 = 0;
};

Quantiles quantiles(const StickingFit& f, const Contact& c) {
  Quantiles q;
  const double lx = std::log(c.s / f.s_ref);
  q.median = f.alpha * c.v_law * std::pow(c.s / f.s_ref, f.beta + 5.0 / 6.0);
  q.ln_sigma = std::sqrt(f.ln_alpha_se * f.ln_alpha_se + lx * lx * f.beta_se * f.beta_se);
  const double t50 = t_quantile(0.75, f.dof), t90 = t_quantile(0.95, f.dof);
  q.t95 = t_quantile(0.975, f.dof);
  q.p = {0.05, 0.25, 0.5, 0.75, 0.95};
  for (double t : {-t90, -t50, 0.0, t50, t90}) q.v.push_back(q.median * std::exp(t * q.ln_sigma));
  return q;
}

ValidRange velocity_range(const Contact& c, const Quantiles& q) {
  const double hi = std::max(c.v_yield, q.v.back());
  return {0.0, hi, "m/s",
          "elastic sticking law: impacts slower than max(V_y = " + format_g(c.v_yield, 3) +
              " m/s, the 95 % v_crit " + format_g(q.v.back(), 3) +
              " m/s); faster ones yield the contact (" + c.yielding +
              ") and may stick plastically (Thornton & Ning's plastic branch, not modelled)"};
}

Calibration calibrate(RunContext& ctx) {
  const Params& p = ctx.params();
  if (!ctx.has_input("ladder")) {
    if (ctx.has_input("ladder_seeds"))
      throw Error(
          "input 'ladder_seeds' is wired without 'ladder' (md.critical_velocity's "
          "critical_velocity of the same sweep)");
    return calibration_from_params(p);
  }
  for (const char* k : kCalibrationParams)
    if (p.given(k))
      throw InputError(p.value(k).where(),
                       std::string(k) +
                           ": the calibration is fitted on the wired 'ladder' input; give either "
                           "the input or the calibration parameters, not both");
  Calibration c;
  const Table* seeds = ctx.has_input("ladder_seeds") ? &ctx.table("ladder_seeds") : nullptr;
  c.points = ladder_points(ctx.table("ladder"), seeds, p.integer("fit_min_molecules"), &c.skipped);
  c.fit = fit_ladder(c.points);
  c.source = "fitted on the wired ladder (" + std::to_string(c.fit.points) + " sizes" +
             (seeds ? ", the seeds' spread" : ", the seed bands") + ")";
  for (const auto& s : c.skipped) ctx.warn("sticking law fit: left out " + s);
  return c;
}

Table calibration_table(const Calibration& c) {
  const StickingFit& f = c.fit;
  const double t95 = t_quantile(0.975, f.dof);
  const auto one = [](double x) { return std::vector<double>{x}; };
  Table t;
  t.add("prefactor", "1", one(f.alpha))
      .add("prefactor_ln_error", "1", one(f.ln_alpha_se))
      .add("prefactor_ci_low", "1", one(f.alpha * std::exp(-t95 * f.ln_alpha_se)))
      .add("prefactor_ci_high", "1", one(f.alpha * std::exp(t95 * f.ln_alpha_se)))
      .add("exponent", "1", one(f.beta))
      .add("exponent_error", "1", one(f.beta_se))
      .add("exponent_ci_low", "1", one(f.beta - t95 * f.beta_se))
      .add("exponent_ci_high", "1", one(f.beta + t95 * f.beta_se))
      .add("reference_size", "1", one(f.s_ref))
      .add("calibrated_size_min", "1", one(f.s_min))
      .add("calibrated_size_max", "1", one(f.s_max))
      .add("chi2_per_dof", "1", one(f.chi2_per_dof))
      .add("points", "1", std::vector<std::int64_t>{f.points})
      .add("dof", "1", std::vector<std::int64_t>{f.dof});
  t.meta["source"] = c.source;
  t.meta["law"] =
      "V = prefactor V_s (s/reference_size)^(exponent + 5/6), V_s Thornton & Ning (1998), s = R* "
      "E*/w; theory: prefactor 1, exponent -5/6";
  t.meta["columns"] =
      "prefactor_ln_error: standard error of ln(prefactor); *_ci_*: 95 % confidence intervals "
      "(Student t with dof = points - 2); errors scaled by sqrt(chi2_per_dof) when it exceeds 1";
  return t;
}

Table ladder_fit_table(const Calibration& c) {
  std::vector<std::int64_t> mol, seeds;
  std::vector<double> D, s, v, se, vl, ratio, vfit, res;
  for (const auto& p : c.points) {
    mol.push_back(p.molecules);
    seeds.push_back(p.seeds);
    D.push_back(p.diameter);
    s.push_back(p.s);
    v.push_back(p.v_md);
    se.push_back(p.ln_se);
    vl.push_back(p.v_law);
    ratio.push_back(p.v_md / p.v_law);
    const double f = c.fit.alpha * p.v_law * std::pow(p.s / c.fit.s_ref, c.fit.beta + 5.0 / 6.0);
    vfit.push_back(f);
    res.push_back(std::log(p.v_md / f) / p.ln_se);
  }
  Table t;
  t.add("molecules", "1", mol)
      .add("diameter", "m", D)
      .add("adhesion_size", "1", s)
      .add("v_md", "m/s", v)
      .add("v_md_ln_error", "1", se)
      .add("seeds", "1", seeds)
      .add("v_law", "m/s", vl)
      .add("ratio", "1", ratio)
      .add("v_fit", "m/s", vfit)
      .add("residual", "1", res);
  t.meta["columns"] =
      "v_md: geometric mean of the bracketed seeds' v_crit; v_md_ln_error: its standard error in "
      "ln (seeds' spread and bracket width); v_law: Thornton & Ning for the LJ spheres; ratio: "
      "v_md/v_law; v_fit: the calibrated law; residual: ln(v_md/v_fit)/v_md_ln_error";
  return t;
}

// A row of the critical_velocity output: the shared columns, then the law's own.
struct LawRow : schemas::CriticalVelocity {
  double quantile = 0, v_law = 0, v_yield = 0, adhesion_size = 0;
};

const TableRows<LawRow>& law_rows() {
  static const TableRows<LawRow> rows =
      TableRows<LawRow>()
          .add(schemas::critical_velocity_rows())
          .add("quantile", "1", "the row's probability in the propagated v_crit distribution",
               &LawRow::quantile)
          .add("v_law", "m/s", "Thornton & Ning uncalibrated", &LawRow::v_law)
          .add("v_yield", "m/s", "Thornton & Ning's yield velocity, p_y = 1.6 Y of the softer",
               &LawRow::v_yield)
          .add("adhesion_size", "1", "the pair's s = R* E*/w", &LawRow::adhesion_size);
  return rows;
}

void run(RunContext& ctx) {
  const Params& p = ctx.params();
  const Pair pair = resolve(p, ctx.workflow_dir());
  const double r_g = p.real("guest_radius"), r_h = p.real("host_radius");
  const Contact c = contact_of(pair, r_g, r_h, p.real("separation"));
  const Calibration cal = calibrate(ctx);
  const Quantiles q = quantiles(cal.fit, c);
  const ValidRange dr = diameter_range(cal.fit, c, r_h);
  const ValidRange vr = velocity_range(c, q);
  const double d = 2 * r_g;
  if (const auto o = count_out_of_range(dr, std::span<const double>(&d, 1)); o.outside())
    ctx.warn(out_of_range_message("guest diameters (guest_radius) are", o, dr) +
             ": the sticking law is extrapolated below the MD-calibrated sizes");
  if (c.s > cal.fit.s_max)
    ctx.warn("the guest's adhesion size s = " + format_g(c.s, 4) + " is " +
             format_g(c.s / cal.fit.s_max, 3) + "x above the largest calibrated size (" +
             format_g(cal.fit.s_max, 4) +
             "): the exponent's error carries the extrapolation into the band");
  if (c.v_yield < q.median)
    ctx.warn(
        "the contact yields below the law's sticking velocity (V_y = " + format_g(c.v_yield, 3) +
        " m/s < v_crit = " + format_g(q.median, 3) + " m/s, p_y = 1.6 Y of " + c.yielding +
        "): impacts up to v_crit stick in either model; faster ones may stick plastically, "
        "so the law's v_crit is a lower bound there");
  std::vector<LawRow> rows;
  for (std::size_t k = 0; k < q.v.size(); ++k)
    rows.push_back(
        {{0.0, 0, d, 0.0, 0.0, q.v[k], q.v[k], q.v[k]}, q.p[k], c.v_law, c.v_yield, c.s});
  Table t = law_rows().table(rows);
  t.meta["schema"] = "critical_velocity";
  t.meta["columns"] =
      "one row per quantile of the propagated v_crit distribution (5, 25, 50, 75, 95 %): "
      "coating.alonso_quality treats the rows as equally likely samples; epsilon, molecules, "
      "angle: 0 (a continuum law, not an LJ pair); offset 0 (head-on); v_stick = v_nonstick = "
      "v_crit (the law is sharp); v_law: Thornton & Ning uncalibrated; v_yield: Thornton & "
      "Ning's yield velocity with p_y = 1.6 Y of the softer material";
  t.meta["law"] =
      "v_crit = prefactor V_s (s/s_ref)^(exponent + 5/6); V_s = sqrt(2 W_s/m*), W_s = 7.09 (w^5 "
      "R*^4/E*^2)^(1/3) (Thornton & Ning, Powder Technol. 99 (1998) 154; libs/contact "
      "sticking.hpp); s = R* E*/w";
  t.meta["v_crit_median"] = format_g(q.median, 6);
  t.meta["v_crit_band_90"] = format_g(q.v.front(), 6) + " - " + format_g(q.v.back(), 6) + " m/s";
  t.meta["v_crit_ln_sigma"] = format_g(q.ln_sigma, 6);
  t.meta["calibration"] = cal.source + ": prefactor " + format_g(cal.fit.alpha, 5) + " (ln error " +
                          format_g(cal.fit.ln_alpha_se, 3) + "), exponent " +
                          format_g(cal.fit.beta, 4) + " +- " + format_g(cal.fit.beta_se, 3) +
                          ", s_ref " + format_g(cal.fit.s_ref, 5) + ", calibrated s " +
                          format_g(cal.fit.s_min, 4) + " - " + format_g(cal.fit.s_max, 4) +
                          ", dof " + std::to_string(cal.fit.dof);
  t.meta["pair"] =
      pair.guest.name + " guest (r = " + format_g(r_g, 4) + " m) on " + pair.host.name +
      " host (r = " + format_g(r_h, 4) + " m): w = " + format_g(c.w, 5) +
      " J/m^2 (Owens-Wendt), E* = " + format_g(c.E_star, 5) + " Pa, R* = " + format_g(c.R_star, 5) +
      " m, m* = " + format_g(c.m_star, 5) + " kg, s = " + format_g(c.s, 5) + ", Tabor parameter " +
      format_g(c.tabor, 3) + " (z0 = separation)";
  t.meta["yield"] = "V_y = " + format_g(c.v_yield, 5) +
                    " m/s at p_y = 1.6 Y = " + format_g(c.p_y, 4) + " Pa of " + c.yielding +
                    " (Thornton & Ning 1998; first yield of a Hertz contact at 1.6 Y, Johnson "
                    "1985 sec. 6.2)";
  set_valid_range(t, "diameter", dr);
  set_valid_range(t, "impact_velocity", vr);
  set_valid_range(t, "offset", {0.0, 0.0, "1", "head-on impacts (the law is for normal impact)"});
  ctx.set_output("critical_velocity", std::move(t));
  ctx.set_output("calibration", calibration_table(cal));
  ctx.set_output("ladder_fit", ladder_fit_table(cal));
}

std::map<std::string, Table> declare(const Params& p) {
  check_sizes(p);
  const auto dir = workflow_dir_of(p);
  const auto file = materials_file(p, dir);
  if (!file || !fs::exists(*file)) return {};
  const Pair pair = resolve(p, dir);
  const double r_h = p.real("host_radius");
  const Contact c = contact_of(pair, p.real("guest_radius"), r_h, p.real("separation"));
  const Calibration cal = calibration_from_params(p);
  Table t;
  set_valid_range(t, "diameter", diameter_range(cal.fit, c, r_h));
  set_valid_range(t, "impact_velocity", velocity_range(c, quantiles(cal.fit, c)));
  return {{"critical_velocity", std::move(t)}};
}

void validate(const Params& p) {
  check_sizes(p);
  const auto dir = workflow_dir_of(p);
  const auto file = materials_file(p, dir);
  if (file && fs::exists(*file)) resolve(p, dir);  // bad materials: an error at the value
}

}  // namespace

Component sticking_law() {
  Component c;
  c.name = "impact.sticking_law";
  c.version = "1";
  c.doc =
      "Critical sticking velocity of the real guest on the real host: Thornton & Ning's "
      "continuum law calibrated on the MD size ladder, as quantiles of its uncertainty in the "
      "critical_velocity schema, with its validity ranges";
  c.params = {
      guest_material_param(),
      host_material_param(),
      guest_radius_param(),
      Param::real("host_radius", dim::length, "Host radius")
          .positive()
          .def("100 um")
          .binds("host.radius"),
      materials_file_param(),
      Param::real("separation", dim::length,
                  "Equilibrium separation z0 of the Tabor parameter reported in the meta (as "
                  "impact.guest_host's vdw_separation)")
          .above(0)
          .at_most(10e-9)
          .def("0.4 nm"),
      Param::real("prefactor", dim::none,
                  "Calibration: v_crit / V_s at reference_size (default: fitted on "
                  "workflows/md_size_ladder.yaml, docs/sticking.md)")
          .positive()
          .at_most(1e3)
          .def(kAlpha),
      Param::real("prefactor_ln_error", dim::none, "Standard error of ln(prefactor) (fitted)")
          .non_negative()
          .at_most(10)
          .def(kLnAlphaSe),
      Param::real("exponent", dim::none,
                  "Calibration: exponent of v_crit in the size parameter s = R* E*/w (theory "
                  "-5/6; default: fitted)")
          .range(-5, 5)
          .def(kBeta),
      Param::real("exponent_error", dim::none, "Standard error of the exponent (fitted)")
          .non_negative()
          .at_most(10)
          .def(kBetaSe),
      Param::real("reference_size", dim::none,
                  "Size parameter s at which prefactor holds (the fit's weighted centre)")
          .positive()
          .def(kSref),
      Param::real("calibrated_size_min", dim::none,
                  "Smallest size parameter s of the calibration: the law's declared diameter "
                  "range starts at the guest diameter with this s")
          .positive()
          .def(kSmin),
      Param::real("calibrated_size_max", dim::none,
                  "Largest size parameter s of the calibration (a larger guest s is an "
                  "extrapolation, warned)")
          .positive()
          .def(kSmax),
      Param::integer("calibration_dof",
                     "Degrees of freedom of the calibration (sizes - 2) for the Student-t "
                     "quantiles; 0: normal quantiles")
          .range(0, 1000)
          .def(kDof),
      Param::integer("fit_min_molecules",
                     "With the ladder input: smaller ladder particles are left out of the fit (a "
                     "cluster of a few tens of molecules is mostly surface, not a continuum "
                     "sphere; docs/sticking.md)")
          .range(0, 1e9)
          .def(100),
  };
  c.inputs = {Port::any_table("ladder",
                              "Optional: md.critical_velocity's critical_velocity joined over a "
                              "sweep of molecules; fits the calibration instead of the "
                              "parameters"),
              Port::any_table("ladder_seeds",
                              "Optional: md.critical_velocity's seeds of the same sweep (the "
                              "seeds' spread weights the fit)")};
  for (PortSpec& in : c.inputs) in.optional().joins();  // a ladder is a sweep joined
  c.outputs = {Port::table("critical_velocity", schemas::critical_velocity(),
                           "Quantiles 5/25/50/75/95 % of v_crit for the guest on the host; "
                           "meta: law, calibration, valid ranges"),
               Port::any_table("calibration",
                               "One row: prefactor, exponent, their errors and "
                               "95 % intervals, the calibrated range"),
               Port::any_table("ladder_fit",
                               "Per ladder size (with the ladder input): MD, law, fit, residual; "
                               "no rows otherwise")};
  c.validate = validate;
  c.declare = declare;
  c.run = run;
  c.cache_extra = materials_text;
  return c;
}

}  // namespace maic::impact_plugin
