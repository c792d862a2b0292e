// coating.coverage: the one coverage answer (issue 13 part 3). The projected coverage theta(t) of
// the hosts by bonded guests from the n-guest population balance (engine/coverage.hpp): the
// device's host-host collision rate, the guests each collision presses (the loaded disc of
// impact.guest_host, the batch's dose), the probability that a pressed guest bonds (the bonds at
// each coverage level) and sticks (the sticking criterion's v_crit rows), and the saturation of
// a surface that guests cover once. The band comes from resampling the collisions (their force
// and speed distribution and their number) and the sticking criterion's rows.
// The inputs are read in plugin/coverage_inputs.cpp; the transfer curve, the fit of phi and the
// band are computed in plugin/coverage_statistics.cpp; run() below builds the balance and writes
// the tables.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "engine/alonso.hpp"
#include "engine/coverage.hpp"
#include "maic/record.hpp"
#include "maic/schemas/collisions.hpp"
#include "maic/schemas/critical_velocity.hpp"
#include "maic/schemas/meta.hpp"
#include "maic/units.hpp"
#include "maic/validity.hpp"
#include "plugin/common.hpp"
#include "plugin/components.hpp"
#include "plugin/coverage_inputs.hpp"
#include "plugin/coverage_statistics.hpp"
#include "plugin/range_checks.hpp"

namespace maic::coating_plugin {
namespace {

using namespace coverage_detail;
using coating::CoverageCurve;
using coating::CoverageModel;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Declared (the core checks each item), kept here for maic::reals.
const ParamSpec& times_spec() {
  static const ParamSpec s =
      times_param("Process times at which theta is reported",
                  {Value("1 min"), Value("3 min"), Value("5 min"), Value("7 min"), Value("10 min"),
                   Value("30 min"), Value("1 h")});
  return s;
}

const ParamSpec& targets_spec() {
  static const ParamSpec s =
      Param::list("targets",
                  Param::real("target", dim::none, "A coverage theta whose time is reported")
                      .above(0)
                      .below(1),
                  "Coverages whose times are reported (fractions), e.g. [0.5, 0.9]")
          .at_least_items(1)
          .def(Value(Value::List{Value(0.5)}));
  return s;
}

// What the run found, step by step, for the tables and their meta.
struct Prediction {
  CoverageModel m;
  std::string dose_source;   // which of dose / guests_per_host / guest_mass_fraction, and its value
  std::vector<double> used;  // the coverage levels of the bonds the balance applies
  std::vector<std::pair<std::string, std::string>> ranges;  // (quantity@level, message)
  Measured measured;
  std::optional<PhiFit> fit;  // when phi is fitted to the measured input
  std::string fitted = "nothing fitted";
  // theta is evaluated at the requested times, then at the measured ones (from n_times on).
  std::vector<double> times;
  std::size_t n_times = 0;
  std::vector<double> targets;  // coverages whose times are reported
};

// The balance's coefficients (engine/coverage.hpp, docs/coating-model.md): gamma the host-host
// collisions per host per second [1/s], eps_g = d^2 / (4 D^2) one guest's projected fraction of
// the host surface (Hersey 1975), the dose's coverage theta_dose, phi, the saturation and
// theta_sites = N eps_g (Alonso, eq 4.50, with N the hexagonal sites).
CoverageModel balance(RunContext& ctx, const CoverageInputs& in, std::string& dose_source) {
  const CollisionWindow& w = in.window;
  const double d = in.d, D = in.D;
  CoverageModel m;
  m.gamma = coating::per_host_collision_rate(w.rows.size(), w.hosts, w.window);
  m.eps_g = d * d / (4 * D * D);
  m.theta_dose = dose_coverage(ctx, *in.bonds, D, d, dose_source);
  if (!(m.theta_dose > 0) || !std::isfinite(m.theta_dose))
    throw InputError(ctx.value("dose").where(), "dose: the guest dose must be > 0");
  m.phi = ctx.real("loose_in_gap");
  m.saturation = saturation(ctx.string("saturation"));
  m.theta_sites = coating::sites_hexagonal(D, d) * m.eps_g;
  if (m.theta_dose > 1)
    ctx.warn("the guest dose is " + format_short(m.theta_dose) +
             " Hersey monolayers: its projected area exceeds the host surface, so at least the "
             "excess cannot bond to the host and stays loose");
  return m;
}

// The coverage in the gap runs from phi theta_dose (no guest bonded yet) to theta_dose (or 1):
// the bonds at the levels that bracket that range are the ones the balance applies.
std::vector<double> levels_used(RunContext& ctx, const CoverageModel& m, const BondGrid& grid) {
  const double gap_lo = std::min(1.0, m.phi * m.theta_dose), gap_hi = std::min(1.0, m.theta_dose);
  if (gap_hi > grid.levels.back() + 1e-12 || gap_lo < grid.levels.front() - 1e-12)
    ctx.warn("the guests in the gap span coverage " + format_short(gap_lo) + "-" +
             format_short(gap_hi) + " but the bonds were evaluated at " +
             format_short(grid.levels.front()) + "-" + format_short(grid.levels.back()) +
             ": P_t is held at the end levels beyond");
  std::vector<double> used;
  for (std::size_t l = 0; l < grid.levels.size(); ++l) {
    const bool below_next = l + 1 < grid.levels.size() && grid.levels[l + 1] <= gap_lo;
    const bool above_prev = l > 0 && grid.levels[l - 1] >= gap_hi;
    if (!below_next && !above_prev) used.push_back(grid.levels[l]);
  }
  return used;
}

// The validity ranges, checked at every level used; each quantity warns once, with the level of
// most values outside.
std::vector<std::pair<std::string, std::string>> check_levels(RunContext& ctx,
                                                              const CoverageInputs& in,
                                                              const std::vector<double>& used) {
  const std::string& theory = in.theory;
  std::vector<std::pair<std::string, std::string>> ranges;
  std::map<std::string, std::pair<std::string, int>> worst;  // quantity -> (message, levels)
  // the messages begin with their count ("9 of 4128 ...", maic/validity.hpp)
  auto count = [](const std::string& m) { return std::strtoull(m.c_str(), nullptr, 10); };
  for (double level : used) {
    const auto r =
        check_ranges(ctx,
                     rows_at_coverage(*in.bonds, level,
                                      {"normal_velocity", theory == "rp" ? "H_p" : "a_" + theory}),
                     theory, in.d, false);
    for (const auto& [q, msg] : r) {
      ranges.emplace_back(q + "@" + format_short(level), msg);
      if (msg.find(" outside the valid range") == std::string::npos) continue;
      auto& w = worst[q];
      if (w.first.empty() || count(msg) > count(w.first)) w.first = msg;
      ++w.second;
    }
  }
  for (const auto& [q, w] : worst)
    ctx.warn(w.first + (w.second > 1 ? " (the worst of " + std::to_string(w.second) +
                                           " coverage levels used with values outside)"
                                     : ""));
  return ranges;
}

// With fit: loose_in_gap, phi fitted to the measured input (and warned about: a fit, not a
// prediction).
void fit_if_asked(RunContext& ctx, Prediction& p) {
  if (ctx.string("fit") != "loose_in_gap") return;
  const Measured& measured = p.measured;
  if (measured.t.empty())
    throw InputError(ctx.value("fit").where(),
                     "fit: loose_in_gap needs the input 'measured' wired (t, coverage, "
                     "uncertainty)");
  ctx.progress(0, "fitting loose_in_gap");
  const PhiFit fit = fit_phi(p.m, measured);
  p.fit = fit;
  p.m.phi = fit.phi;
  p.fitted = "loose_in_gap = " + format_short(fit.phi) + " (68 % interval " + format_short(fit.lo) +
             "-" + format_short(fit.hi) + ", chi^2 " + format_short(fit.chi2) + " for " +
             std::to_string(measured.t.size() - 1) +
             " degrees of freedom) FITTED to the measured input of this node";
  ctx.warn("loose_in_gap is fitted to the measured coverage (" + p.fitted +
           "): this node's comparison is a fit, not a prediction");
}

// The requested times, then the measured input's, and the target coverages (the core checked
// them against their declarations: times >= 0, targets in (0, 1)).
void evaluation_points(RunContext& ctx, Prediction& p) {
  p.times = reals(times_spec(), ctx.value("times"));
  p.n_times = p.times.size();
  p.times.insert(p.times.end(), p.measured.t.begin(), p.measured.t.end());
  p.targets = reals(targets_spec(), ctx.value("targets"));
}

// theta at every evaluation time: the central curve's and its band (NaN without replicates).
struct Thetas {
  std::vector<double> th, lo, hi;
};

Thetas thetas(const CoverageCurve& central, const Bands& b, const std::vector<double>& times) {
  Thetas out;
  for (std::size_t i = 0; i < times.size(); ++i) {
    out.th.push_back(central.coverage_at(times[i]));
    out.lo.push_back(b.replicates ? b.theta.low[i] : NAN);
    out.hi.push_back(b.replicates ? b.theta.high[i] : NAN);
  }
  return out;
}

std::vector<double> part(const std::vector<double>& v, std::size_t a, std::size_t b) {
  return std::vector<double>(v.begin() + a, v.begin() + b);
}

// theta at the requested times with its band.
Table coverage_table(const Prediction& p, const Thetas& c) {
  const std::size_t n = p.n_times;
  Table cov;
  cov.add("t", "s", part(p.times, 0, n)).add("theta", "1", part(c.th, 0, n));
  cov.add("theta_low", "1", part(c.lo, 0, n)).add("theta_high", "1", part(c.hi, 0, n));
  return cov;
}

// theta at the measured input's times beside the measurement (no rows without one).
Table comparison_table(const Prediction& p, const Thetas& c) {
  const Measured& measured = p.measured;
  const std::size_t n_times = p.n_times, e = p.times.size();
  Table cmp;
  std::vector<double> diff;
  double worst = 0;
  for (std::size_t i = n_times; i < e; ++i) {
    diff.push_back(c.th[i] - measured.theta[i - n_times]);
    worst = std::max(worst, std::abs(diff.back()));
  }
  cmp.add("t", "s", measured.t).add("measured", "1", measured.theta);
  cmp.add("uncertainty", "1", measured.sigma).add("theta", "1", part(c.th, n_times, e));
  cmp.add("theta_low", "1", part(c.lo, n_times, e)).add("theta_high", "1", part(c.hi, n_times, e));
  cmp.add("difference", "1", std::move(diff));
  cmp.meta["max_abs_difference"] = measured.t.empty() ? "no measured input" : format_short(worst);
  cmp.meta["fitted"] = p.fitted;
  return cmp;
}

// The time to each target and to 90 % of the attainable coverage, then the attainable coverage.
Table headline_table(const Prediction& p, const CoverageCurve& central, const Bands& b) {
  const std::vector<double>& targets = p.targets;
  const bool B = b.replicates != 0;
  Table head;
  std::vector<std::string> what;
  std::vector<double> value, t_c, t_lo, t_hi;
  for (std::size_t i = 0; i <= targets.size(); ++i) {
    const bool att = i == targets.size();
    const double target = att ? 0.9 * central.attainable() : targets[i];
    what.push_back(att ? "90 % of the attainable coverage"
                       : format_short(100 * target) + " % coverage");
    value.push_back(target);
    t_c.push_back(central.time_to(target));
    t_lo.push_back(B ? b.time.low[i] : NAN);
    t_hi.push_back(B ? b.time.high[i] : NAN);
  }
  what.push_back("attainable coverage (t -> infinity)");
  value.push_back(central.attainable());
  t_c.push_back(kInf);
  t_lo.push_back(B ? b.attainable.low[0] : NAN);  // for this row: the coverage band, not times
  t_hi.push_back(B ? b.attainable.high[0] : NAN);
  head.add("quantity", std::move(what)).add("coverage", "1", std::move(value));
  head.add("t", "s", std::move(t_c))
      .add("t_low", "s", std::move(t_lo))
      .add("t_high", "s", std::move(t_hi));
  head.meta["last_row"] =
      "the attainable coverage; its t_low/t_high hold the coverage's 5-95 % band";
  return head;
}

Table transfer_table(const coating::TransferCurve& t) {
  Table curve;
  curve.add("coverage_in_gap", "1", t.coverage).add("P_t", "1", t.p);
  curve.add("P_t_disc_guests", "1", t.p_disc);
  return curve;
}

// The coverage table's meta: the model, its coefficients and where each came from.
void describe_model(const RunContext& ctx, const CoverageInputs& in, const Prediction& p,
                    const CoverageCurve& central, int B, std::map<std::string, std::string>& meta) {
  const CoverageModel& m = p.m;
  meta["model"] =
      "d theta/dt = 2 gamma eps_g <P_t n> S(theta), n = 1 + phi (theta_dose - theta) rho_l^2 / "
      "(2 r_g^2), theta_gap = theta + phi (theta_dose - theta) (engine/coverage.hpp); Alonso's "
      "eq 4.50 for n = 1, S = 1 - theta/theta_sites";
  meta["gamma_t"] = format_short(m.gamma) + " 1/s: " + describe(in.window, in.collisions->rows());
  meta["eps_g"] = format_short(m.eps_g);
  meta["dose"] = p.dose_source + ": theta_dose " + format_short(m.theta_dose);
  meta["loose_in_gap"] = format_short(m.phi);
  meta["saturation"] = ctx.string("saturation") + " (limit " +
                       format_short(coating::saturation_limit(m.saturation, m.theta_sites)) + ")";
  meta["attainable"] = format_short(central.attainable());
  meta["theory"] = in.theory;
  meta["fitted"] = p.fitted;
  meta["levels_used"] = std::to_string(p.used.size()) + " coverage level(s) of the bonds, " +
                        format_short(p.used.front()) + "-" + format_short(p.used.back());
  meta["band"] = B ? std::to_string(B) +
                         " bootstrap replicates of the collisions (count varied as Poisson), one "
                         "sticking threshold per replicate; 5-95 %"
                   : "none (replicates: 0)";
  for (const auto& [q, msg] : p.ranges) meta["out_of_range:" + q] = msg;
}

// What it reads, what it computes, what it writes (the order of the checks and warnings is the
// order the user sees them in).
void run(RunContext& ctx) {
  const CoverageInputs in = read_inputs(ctx);
  Prediction p;
  p.m = balance(ctx, in, p.dose_source);
  p.used = levels_used(ctx, p.m, in.grid);
  p.ranges = check_levels(ctx, in, p.used);
  const std::vector<double> all(in.grid.collisions.size(), 1.0);
  p.m.transfer = transfer_curve(in.grid, all, in.v_crit);
  p.measured = read_measured(ctx);
  fit_if_asked(ctx, p);
  const CoverageCurve central(p.m);
  evaluation_points(ctx, p);
  const Bands bands = replicate_bands(ctx, p.m, in, p.fit ? &*p.fit : nullptr, p.times, p.targets);

  const Thetas c = thetas(central, bands, p.times);
  ctx.set_output("comparison", comparison_table(p, c));
  Table cov = coverage_table(p, c);
  describe_model(ctx, in, p, central, bands.replicates, cov.meta);
  ctx.set_output("coverage", std::move(cov));
  ctx.set_output("headline", headline_table(p, central, bands));
  ctx.set_output("transfer_curve", transfer_table(p.m.transfer));
}

// Before the run: a guest far outside the particle sizes behind the sticking criterion. The
// guest's size is impact.guest_host's; its declaration is not available here, so the bonds'
// guest radius is known only at run time; the advice uses the declared bonds meta when present.
std::vector<std::string> advise(const Params&, const std::map<std::string, Table>& declared) {
  std::vector<std::string> out = schemas::meta::advise_rows(declared, "collisions");
  auto vc = declared.find("critical_velocity");
  auto bonds = declared.find("bonds");
  if (vc == declared.end() || bonds == declared.end()) return out;
  auto r = bonds->second.meta.find("guest_radius");
  if (r == bonds->second.meta.end()) return out;
  if (auto range = valid_range(vc->second, "diameter")) {
    const double d = 2 * parse_si(r->second, dim::length);
    const std::string msg =
        out_of_range_message("guest diameters are, for the sticking criterion,",
                             count_out_of_range(*range, std::span<const double>(&d, 1)), *range);
    if (!msg.empty()) out.push_back(msg);
  }
  return out;
}

void validate(const Params& p) {
  int given = p.given("dose") + p.given("guests_per_host") + p.given("guest_mass_fraction");
  if (given > 1)
    throw InputError(p.value(p.given("dose") ? "dose" : "guests_per_host").where(),
                     "give at most one of dose, guests_per_host and guest_mass_fraction");
}

// The collision window's parameters (plugin/collision_window.hpp), then the model's.
std::vector<ParamSpec> coverage_params() {
  std::vector<ParamSpec> params = collision_window_params();
  params.push_back(Param::choice("theory", {"hertz", "dmt", "jkr", "md", "mp", "rp", "auto"},
                                 "Which bonded_<theory> column decides a bond: auto (the larger "
                                 "of the Maugis-Dugdale and the plastic Maugis-Pollock contact)")
                       .def("auto"));
  params.push_back(Param::choice("saturation", {"rsa", "alonso", "hexagonal", "overlap"},
                                 "rsa (default): guests bond only on bare host surface and do "
                                 "not move, jamming at 0.547; alonso: 1 - theta/theta_hex; "
                                 "hexagonal: close packing 0.907; overlap: guests bond where "
                                 "they land, on host or guest (theta = 1 - exp(-dose used))")
                       .def("rsa"));
  params.push_back(Param::real("dose", dim::none,
                               "Guest dose in Hersey monolayers (4 D^2/d^2 guests per host "
                               "cover it once); or give guests_per_host or guest_mass_fraction")
                       .positive()
                       .at_most(100)
                       .def(1.0));
  params.push_back(Param::real("guests_per_host", dim::none, "Guest dose as guests per host")
                       .positive()
                       .optional());
  params.push_back(Param::real("guest_mass_fraction", dim::none,
                               "Guest dose as the guests' mass fraction of the mixture")
                       .above(0)
                       .below(1)
                       .optional());
  params.push_back(Param::real("loose_in_gap", dim::none,
                               "phi: fraction of the loose guests spread over the host "
                               "surfaces (pressed in each collision's loaded disc) rather than "
                               "held in agglomerates; 0 is Alonso's one guest per collision")
                       .range(0, 1)
                       .def(1.0));
  params.push_back(times_spec());
  params.push_back(targets_spec());
  params.push_back(Param::choice("fit", {"none", "loose_in_gap"},
                                 "none (default): a prediction; loose_in_gap: fit phi to the "
                                 "measured input by weighted least squares (reported as "
                                 "fitted, with its 68 % interval, and warned about)")
                       .def("none"));
  params.push_back(Param::integer("replicates", "Bootstrap replicates of the band (0: none)")
                       .range(0, 10000)
                       .def(200));
  return params;
}

}  // namespace

Component coverage() {
  Component c;
  c.name = "coating.coverage";
  c.version = "1";
  c.doc =
      "The coverage theta(t) of the hosts by bonded guests: Alonso's population balance with n "
      "guests per collision (the loaded disc of impact.guest_host), the batch's dose as supply "
      "and the surface's saturation (RSA jamming by default); the time to reach stated "
      "coverages, with a band from the collisions and the sticking criterion";
  c.params = coverage_params();
  c.inputs = {
      Port::table("collisions", schemas::collisions(),
                  "Collision log; host-host rows give gamma_t"),
      Port::table("bonds",
                  Schema{"bonds",
                         {{"normal_velocity", ColumnType::Float64, "m/s", "impact speed"},
                          {"coverage", ColumnType::Float64, "1", "coverage level"},
                          {"loaded_disc_area", ColumnType::Float64, "m^2", "loaded disc"}},
                         "impact.guest_host bonds"},
                  "impact.guest_host's bonds at every coverage level"),
      Port::table("critical_velocity", schemas::critical_velocity(),
                  "The sticking criterion's v_crit rows (impact.sticking_law or md)")
          .joins(),  // a sweep over the geometries is the point
      Port::table("measured",
                  Schema{"measured",
                         {{"t", ColumnType::Float64, "s", "processing time"},
                          {"coverage", ColumnType::Float64, "1", "measured coverage"},
                          {"uncertainty", ColumnType::Float64, "1", "its standard error"}},
                         "a measured coverage curve"},
                  "Measured coverage to compare with (e.g. io.read_csv of an experiment)"),
  };
  c.inputs[2].is_optional = true;
  c.inputs[3].is_optional = true;
  c.outputs = {Port::any_table("coverage", "theta at each requested time with its 5-95 % band"),
               Port::any_table("headline",
                               "time to each target, to 90 % of the attainable coverage, and "
                               "the attainable coverage"),
               Port::any_table("transfer_curve", "P_t against the coverage in the gap"),
               Port::any_table("comparison",
                               "measured and predicted coverage at the measured input's times "
                               "and their difference (no rows without `measured`)")};

  c.validate = validate;
  c.advise = advise;
  c.run = run;
  return c;
}

}  // namespace maic::coating_plugin
