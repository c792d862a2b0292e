// md.critical_velocity: the critical sticking velocity of two LJ nanoparticles by bisection
// per equilibration seed (engine/collision.hpp), next to Thornton & Ning's law for spheres of
// the LJ crystal's own constants.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "engine/adhesion.hpp"
#include "engine/builder.hpp"
#include "engine/collision.hpp"
#include "maic/contact/elastic.hpp"
#include "maic/contact/sticking.hpp"
#include "maic/format.hpp"
#include "maic/plugin.hpp"
#include "maic/schemas/critical_velocity.hpp"
#include "maic/validity.hpp"
#include "plugin/components.hpp"
#include "plugin/params.hpp"
#include "plugin/tables.hpp"

namespace maic::md_plugin {

namespace {

void validate_critical(const Params& p) {
  check_common(p);
  check_reach(p);
  const double lo = p.has("v_low_law") ? p.real("v_low_law") : -1,
               hi = p.has("v_high_law") ? p.real("v_high_law") : -1;
  if (lo > 0 && hi > 0 && !(hi > lo))
    throw InputError(p.value("v_high_law").where(),
                     "v_high_law: " + format_short(hi) + " must exceed v_low_law (" +
                         format_short(lo) + "); allowed range (v_low_law, 100]");
  if (lo > 0 || hi > 0) return;  // the law sets the bracket guess
  if (!(p.real("v_high") > p.real("v_low")))
    throw InputError(p.value("v_high").where(),
                     "v_high: " + format_short(p.real("v_high")) + " m/s must exceed v_low (" +
                         format_short(p.real("v_low")) + " m/s); allowed range (v_low, inf) m/s");
}

// Before the run: the particle sizes and the interaction this study will simulate (the lattice
// spheres' diameters; the run's table gives the relaxed ones, which differ by a few percent).
std::map<std::string, Table> declare_critical(const Params& p) {
  const md::LJ lj(p.real("cutoff_sigma"), true);
  const double a = md::fcc_equilibrium_lattice_constant(lj);
  const md::Units u = units(p);
  const double d1 =
      u.to_si(md::build_fcc_sphere(static_cast<int>(p.integer("molecules")), a).diameter,
              md::Units::Kind::Length);
  const double d2 =
      u.to_si(md::build_fcc_sphere(molecules_2(p), a).diameter, md::Units::Kind::Length);
  Table t;
  set_valid_range(t, "diameter",
                  {std::min(d1, d2), std::max(d1, d2), "m",
                   "the LJ particle diameters the MD will simulate (lattice spheres)"});
  set_valid_range(t, "epsilon", {u.epsilon, u.epsilon, "J", "the LJ well depth"});
  return {{"critical_velocity", std::move(t)}};
}

// The continuum law next to the MD (docs/sticking.md): Thornton & Ning's critical sticking
// velocity of two adhesive elastic spheres evaluated with the LJ crystal's own constants (the
// Voigt-Reuss-Hill E and nu, the (111) interface work of adhesion with epsilon_12, the crystal's
// density rho = 4 m/a^3) for spheres of the MD's diameters D (R = D/2, mass rho pi D^3/6), and
// their yield velocity is not given: the LJ crystal has no yield pressure of its own here.
struct LawValues {
  double v = 0, s = 0, w = 0, e_star = 0, rho = 0, R = 0, m_star = 0;  // SI
};
LawValues law_values(const md::CriticalVelocitySpec& s, double d1_si, double d2_si) {
  const md::LJ lj(s.md.cutoff, s.md.shift);
  const double a = md::fcc_equilibrium_lattice_constant(lj);
  const double d1 = s.units.to_reduced(d1_si, md::Units::Kind::Length);
  const double d2 = s.units.to_reduced(d2_si, md::Units::Kind::Length);
  const md::NeckEstimate e = md::neck_estimate(a, lj, d1, d2, s.units, s.md.epsilon_12);
  LawValues l;
  l.rho = 4.0 * s.units.mass / std::pow(a * s.units.sigma, 3);  // [kg/m^3]
  l.e_star = contact::reduced_modulus(e.youngs, e.poisson, e.youngs, e.poisson);
  const double m1 = l.rho * std::numbers::pi * std::pow(d1_si, 3) / 6.0;
  const double m2 = l.rho * std::numbers::pi * std::pow(d2_si, 3) / 6.0;
  l.m_star = m1 * m2 / (m1 + m2);
  l.w = e.work_of_adhesion;
  l.R = e.radius_eff;
  l.v = contact::thornton_ning_sticking_velocity(l.w, l.R, l.e_star, l.m_star);
  l.s = contact::adhesion_size_parameter(l.w, l.R, l.e_star);
  return l;
}

void add_law_columns(Table& t, const md::CriticalVelocitySpec& s,
                     const md::CriticalVelocityResult& r) {
  const LawValues l = law_values(s, r.diameter_si, r.diameter2_si);
  const auto one = [](double x) { return std::vector<double>{x}; };
  t.add("v_law", "m/s", one(l.v))
      .add("adhesion_size", "1", one(l.s))
      .add("work_of_adhesion", "J/m^2", one(l.w))
      .add("reduced_modulus", "Pa", one(l.e_star))
      .add("density", "kg/m^3", one(l.rho))
      .add("radius_eff", "m", one(l.R))
      .add("mass_eff", "kg", one(l.m_star));
  t.meta["law"] =
      "v_law: Thornton & Ning (1998) V_s = sqrt(2 W_s/m*), W_s = 7.09 (w^5 R*^4/E*^2)^(1/3) "
      "(libs/contact sticking.hpp), with the LJ crystal's own constants: E* = E/(2 (1 - nu^2)) "
      "of the Voigt-Reuss-Hill E, nu; w = epsilon_12 w(111) of rigid half-crystals; rho = 4 "
      "m/a^3; R* = D1 D2/(2 (D1 + D2)), m* of spheres rho pi D^3/6; adhesion_size s = R* E*/w";
}

// The lattice-sphere diameters [m] of the two particles the search runs (the same the result
// reports).
std::pair<double, double> lattice_diameters(const md::CriticalVelocitySpec& s) {
  const md::LJ lj(s.md.cutoff, s.md.shift);
  const double a = md::fcc_equilibrium_lattice_constant(lj);
  return {s.units.to_si(md::build_fcc_sphere(s.molecules, a).diameter, md::Units::Kind::Length),
          s.units.to_si(md::build_fcc_sphere(s.molecules2, a).diameter, md::Units::Kind::Length)};
}

// The engine's search for this node: the particles, placement and bracket guess (v_low, v_high,
// or multiples of the law's V_s for these particles), the seeds counted from the node's seed,
// cancellation and progress.
md::CriticalVelocitySpec search_spec(RunContext& ctx) {
  const Params& p = ctx.params();
  md::CriticalVelocitySpec s;
  s.units = units(p);
  s.molecules = static_cast<int>(p.integer("molecules"));
  s.molecules2 = molecules_2(p);
  s.angle1 = p.real("angle");
  s.angle2 = -s.angle1;
  s.offset_fraction = p.real("offset");
  s.gap = p.real("gap_sigma");
  s.v_low_si = p.real("v_low");
  s.v_high_si = p.real("v_high");
  s.md = md_params(p, ctx.threads());
  if (p.has("v_low_law") || p.has("v_high_law")) {
    const auto [d1, d2] = lattice_diameters(s);
    const double v = law_values(s, d1, d2).v;
    if (p.has("v_low_law")) s.v_low_si = p.real("v_low_law") * v;
    if (p.has("v_high_law")) s.v_high_si = p.real("v_high_law") * v;
  }
  s.rel_tol = p.real("tolerance");
  s.max_runs = static_cast<int>(p.integer("max_runs"));
  s.seeds.clear();
  for (std::int64_t k = 0; k < p.integer("seeds"); ++k)
    s.seeds.push_back(ctx.seed() + static_cast<std::uint64_t>(k));
  s.eq = eq_params(p);
  s.collision = collision_params(p, s.units);
  // Worker threads only read the cancellation flag; progress is reported on this thread.
  s.collision.on_block = [&ctx](long) {
    if (ctx.cancelled()) throw Cancelled();
  };
  const double expected =
      static_cast<double>(s.seeds.size()) * (2.0 + std::ceil(std::log2(1.0 / s.rel_tol)) + 1.0);
  s.on_run = [&ctx, expected](int done) {
    ctx.progress(std::min(0.99, done / expected), std::to_string(done) + " runs");
  };
  return s;
}

md::CriticalVelocityResult search(const md::CriticalVelocitySpec& s) {
  try {
    return md::critical_velocity(s);
  } catch (const Cancelled&) {
    throw;
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    rethrow_engine(e);
  }
}

// The impact speeds the runs of all seeds sampled [m/s], and how many of them were undecided.
struct RunSpan {
  double vmin = 1e300, vmax = 0;
  int undecided = 0;
};

RunSpan run_span(const md::CriticalVelocityResult& r) {
  RunSpan span;
  for (const auto& e : r.per_seed)
    for (const auto& [v, o] : e.runs)
      span.vmin = std::min(span.vmin, v), span.vmax = std::max(span.vmax, v);
  for (const auto& e : r.per_seed) span.undecided += e.undecided;
  return span;
}

// No seed bracketed v_crit: say what is known, the fastest stick and the slowest decided
// non-stick; an undecided run is reported as such, never as either end.
std::string open_bracket_message(const md::CriticalVelocityResult& r, const RunSpan& span) {
  double fastest_stick = 0.0, slowest_undecided = 0.0;
  bool no_contact = false;
  for (const auto& e : r.per_seed) {
    no_contact = no_contact || e.no_contact;
    fastest_stick = std::max(fastest_stick, e.v_stick_si);
    for (const auto& [v, o] : e.runs)
      if (o == md::Outcome::Undecided && v > fastest_stick)
        slowest_undecided = slowest_undecided > 0 ? std::min(slowest_undecided, v) : v;
  }
  std::string known;
  if (fastest_stick > 0)
    known = "; the bracket is open: stuck up to " + format_short(fastest_stick) + " m/s" +
            (slowest_undecided > 0 ? ", undecided at " + format_short(slowest_undecided) +
                                         " m/s (undecided is no evidence of not sticking)"
                                   : "") +
            ", no decided non-sticking run above";
  return std::string(
             "md.critical_velocity: no seed found both a sticking and a decided "
             "non-sticking (bounce, pass, fragment) run between ") +
         format_short(span.vmin) + " and " + format_short(span.vmax) + " m/s" + known + " (" +
         (no_contact           ? "a run never touched: raise max_approach_steps or v_low"
          : span.undecided > 0 ? "raise max_extensions so runs decide, or v_high"
          : fastest_stick > 0  ? "every run stuck: raise v_high"
                               : "no run stuck: lower v_low") +
         ", or raise max_runs)";
}

// An open bracket is an error unless open_brackets: report (a size ladder, where it is a
// result, v_crit NaN); seeds without a bracket and brackets wider than the tolerance are warned
// about.
void check_brackets(RunContext& ctx, const md::CriticalVelocityResult& r,
                    const md::CriticalVelocitySpec& s, const RunSpan& span) {
  const Params& p = ctx.params();
  const bool report_open = p.has("open_brackets") && p.string("open_brackets") == "report";
  if (r.bracketed == 0) {
    const std::string m = open_bracket_message(r, span);
    if (!report_open) throw Error(m);
    ctx.warn(m + "; reported with v_crit NaN (open_brackets: report)");
  }
  if (r.bracketed < static_cast<int>(r.per_seed.size()))
    ctx.warn(std::to_string(r.per_seed.size() - r.bracketed) + " of " +
             std::to_string(r.per_seed.size()) + " seeds found no bracket; v_crit is over " +
             std::to_string(r.bracketed));
  for (const auto& e : r.per_seed)
    if (e.bracketed && (e.v_nonstick_si - e.v_stick_si) / e.v_nonstick_si > s.rel_tol)
      ctx.warn(e.no_contact ? "a seed's bisection stopped at a run that never touched "
                              "(max_approach_steps), with a bracket wider than the tolerance"
               : e.stopped_undecided
                   ? "a seed's bisection stopped at an undecided run (no evidence either way): "
                     "its bracket [" +
                         format_short(e.v_stick_si) + ", " + format_short(e.v_nonstick_si) +
                         "] m/s is wider than the tolerance; raise max_extensions"
                   : "a seed stopped at max_runs with a bracket wider than the tolerance");
}

// What this v_crit is valid for (maic/validity.hpp): the particles, the interaction and the
// impacts the runs sampled. Consumers count the values they apply it to outside these.
void set_valid_ranges(Table& t, const md::CriticalVelocitySpec& s,
                      const md::CriticalVelocityResult& r, const RunSpan& span) {
  const double dmin = std::min(r.diameter_si, r.diameter2_si);
  const double dmax = std::max(r.diameter_si, r.diameter2_si);
  set_valid_range(t, "diameter",
                  {dmin, dmax, "m",
                   "the LJ particle diameters simulated (" +
                       std::to_string(std::min(s.molecules, s.molecules2)) + "-" +
                       std::to_string(std::max(s.molecules, s.molecules2)) + " molecules)"});
  set_valid_range(t, "epsilon", {s.units.epsilon, s.units.epsilon, "J", "the LJ well depth run"});
  set_valid_range(t, "impact_velocity",
                  {0.0, span.vmax, "m/s",
                   "up to the fastest impact the MD ran (" + format_short(span.vmin) + "-" +
                       format_short(span.vmax) +
                       " m/s sampled); slower impacts stick as the slowest sticking run did"});
  set_valid_range(t, "offset",
                  {s.offset_fraction, s.offset_fraction, "1", "the impact offset run (b / D)"});
}

// The critical_velocity output: the shared schema's row, the law's columns, the criterion and
// the search's settings in meta, and the valid ranges.
Table critical_table(const RunContext& ctx, const md::CriticalVelocitySpec& s,
                     const md::CriticalVelocityResult& r, const RunSpan& span) {
  Table t = critical_velocity_table(r, s, s.offset_fraction, s.angle1);
  set_meta(t, ctx.params(), s.units, s.md);
  t.meta["criterion"] =
      outcome_criterion() +
      "; not sticking = bounce, pass, fragment (decided outcomes only); an undecided run is no "
      "evidence either way: never a bracket end (the search goes on past it while bracketing, "
      "and the bisection stops at the decided bracket it has); a no_contact run (never touched) "
      "is no evidence either way and stops the seed's search";
  t.meta["undecided_runs"] = std::to_string(span.undecided);
  add_law_columns(t, s, r);
  t.meta["tolerance"] = format_short(s.rel_tol);
  t.meta["seeds"] = std::to_string(s.seeds.size()) + " from " + std::to_string(ctx.seed());
  t.meta["bracketed_seeds"] = std::to_string(r.bracketed);
  set_valid_ranges(t, s, r, span);
  return t;
}

void run_critical(RunContext& ctx) {
  const md::CriticalVelocitySpec s = search_spec(ctx);
  const md::CriticalVelocityResult r = search(s);
  const RunSpan span = run_span(r);
  check_brackets(ctx, r, s, span);
  ctx.set_output("critical_velocity", critical_table(ctx, s, r, span));
  ctx.set_output("runs", runs_table(r));
  ctx.set_output("seeds", seeds_table(r));
}

}  // namespace

Component critical_velocity_component() {
  Component c;
  c.name = "md.critical_velocity";
  // 2: seeds output, contact-time-aware run length; 3: undecided runs are no bracket end, the
  // Thornton-Ning law columns; 4: the kernel parameter (cluster-pair AVX2 kernel by default)
  c.version = "4";
  c.doc =
      "Critical sticking velocity of two LJ nanoparticles: bisection on the impact speed per "
      "equilibration seed, mean and spread over the seeds";
  c.params = common_params();
  c.params.push_back(
      Param::integer("seeds", "Equilibration seeds (v_crit is a band: report its spread)")
          .range(1, 64)
          .def(3));
  c.params.push_back(Param::real("tolerance", dim::none,
                                 "Relative bracket width (v_nonstick - v_stick)/v_nonstick")
                         .positive()
                         .at_most(0.5)
                         .def(0.05));
  c.params.push_back(
      Param::real("v_low", dim::velocity, "First velocity tried (halved while it does not stick)")
          .positive()
          .def("30 m/s"));
  c.params.push_back(
      Param::real("v_high", dim::velocity, "Upper bracket guess (doubled while it sticks)")
          .positive()
          .def("300 m/s"));
  c.params.push_back(
      Param::integer("max_runs", "Most collision runs per seed").range(2, 1000).def(30));
  // Optional without defaults (cache keys of workflows that do not set them are unchanged).
  c.params.push_back(Param::real("v_low_law", dim::none,
                                 "First velocity tried as a multiple of the Thornton-Ning law's "
                                 "V_s for these particles (the v_law column); overrides v_low")
                         .range(0.01, 100)
                         .optional());
  c.params.push_back(
      Param::choice("open_brackets", {"error", "report"},
                    "When no seed brackets v_crit: error (absent: the default), or report the row "
                    "with v_crit NaN and the fastest stick / slowest decided non-stick seen in "
                    "v_stick / v_nonstick (0: none), for ladders where an open bracket is a result")
          .optional());
  c.params.push_back(Param::real("v_high_law", dim::none,
                                 "Upper bracket guess as a multiple of the law's V_s; overrides "
                                 "v_high")
                         .range(0.01, 100)
                         .optional());
  c.outputs = {Port::table("critical_velocity", schemas::critical_velocity(),
                           "One row: the shared schema plus v_spread, runs; meta valid.*"),
               Port::any_table("runs", "Every run: seed_index, velocity, outcome"),
               Port::any_table("seeds", "Per seed: its bracket and v_crit (the spread)")};
  c.validate = validate_critical;
  c.declare = declare_critical;
  c.run = run_critical;
  return c;
}

}  // namespace maic::md_plugin
