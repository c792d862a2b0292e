// The md library: Lennard-Jones collisions of two FCC nanoparticles (thesis chapter 2). This layer
// turns parameters into engine inputs and engine results into tables; the physics is in engine/
// (units.hpp: the SI conversion, collision.hpp: placement, observables, the outcome criterion and
// the critical-velocity bisection), the table building in plugin/tables.cpp.
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/adhesion.hpp"
#include "engine/builder.hpp"
#include "engine/collision.hpp"
#include "engine/relax.hpp"
#include "maic/contact/elastic.hpp"
#include "maic/contact/sticking.hpp"
#include "maic/format.hpp"
#include "maic/plugin.hpp"
#include "maic/schemas/critical_velocity.hpp"
#include "maic/validity.hpp"
#include "plugin/tables.hpp"

namespace {

using namespace maic;
using md_plugin::adhesion_table;
using md_plugin::critical_velocity_table;
using md_plugin::history_schema;
using md_plugin::history_table;
using md_plugin::outcome_schema;
using md_plugin::outcome_table;
using md_plugin::runs_table;

constexpr std::uint64_t kSecondParticle = 0x9E3779B97F4A7C15ull;

// --- shared parameters ------------------------------------------------------------------------

std::vector<ParamSpec> common_params() {
  return {
      Param::real("epsilon", dim::energy, "LJ binding energy (thesis Table 2.1, argon)")
          .positive()
          .def("1.725e-21 J"),
      Param::real("sigma", dim::length, "LJ length (Table 2.1 corrected, docs/errata.md I4)")
          .positive()
          .def("3.44e-10 m"),
      Param::real("mass", dim::mass, "Mass of one molecule").positive().def("6.624e-26 kg"),
      Param::integer("molecules", "Molecules of particle 1 (FCC sphere)").range(13, 1e6).def(336),
      Param::integer("molecules_2", "Molecules of particle 2; 0: the same as molecules")
          .range(0, 1e6)
          .def(0),
      Param::real("angle", dim::none,
                  "Lattice rotation of particle 1 about z [rad]; particle 2 gets -angle (a mirror "
                  "pair; 0: parallel planes)")
          .range(-6.3, 6.3)
          .def(0.0),
      Param::real("offset", dim::none,
                  "Impact parameter b as a fraction of D = (D1 + D2)/2, D = 2 R_max + sigma")
          .range(0, 3)
          .def(0.0),
      Param::real("gap_sigma", dim::none,
                  "Initial gap along x, in sigma: between the D/2 spheres (the closest atoms are "
                  "then at least gap + 1 sigma apart head-on), or in md.collision with "
                  "gap_between: atoms the distance of the closest atoms")
          .above(0)
          .at_most(20)
          .def(2.0),
      Param::real("target_ke", dim::none,
                  "Equilibration kinetic energy per molecule, in epsilon (thesis: 0.0125)")
          .positive()
          .at_most(1)
          .def(0.0125),
      Param::real("cutoff_sigma", dim::none, "LJ cutoff in sigma (truncated and shifted)")
          .range(1.5, 6)
          .def(2.5),
      Param::real("dt_tau", dim::none,
                  "Time step in tau = sigma sqrt(m/epsilon); too large a step stops the run with "
                  "the energy-drift error")
          .positive()
          .at_most(0.1)
          .def(0.005),
      Param::real("drift_limit", dim::none,
                  "Largest |dE/E0| per 1000 steps before the run stops (NVE check)")
          .positive()
          .def(1e-3),
      Param::integer("steps",
                     "Contact window: steps after the free-flight time to first contact (at the "
                     "impact velocity) before the outcome is first evaluated")
          .range(100, 1e9)
          .def(20000),
      Param::integer("max_approach_steps",
                     "Cap on the free-flight approach added before the contact window (a run "
                     "that never touches is reported no_contact)")
          .range(0, 1e10)
          .def(2000000),
      Param::integer("window_steps", "Steps at the end of the run the outcome is judged on")
          .range(1, 1e9)
          .def(5000),
      Param::integer("extension_steps", "Steps added when the outcome is unclear")
          .range(1, 1e9)
          .def(10000),
      Param::integer("max_extensions", "Most extensions before 'undecided'").range(0, 100).def(4),
      Param::integer("sample_every", "Steps between samples of the observables")
          .range(1, 1e6)
          .def(100),
      Param::integer("equilibration_steps",
                     "Steps of rescaled NVE in the equilibration (then 1000 free NVE steps)")
          .range(0, 1e8)
          .def(2000),
      // Optional without a default: absent, the parameter is not part of the node's canonical
      // parameters, so the cache keys of workflows that do not set it are unchanged.
      Param::real("epsilon_12", dim::none,
                  "Cross-particle well depth as a fraction of epsilon: pairs of molecules in "
                  "different particles interact with epsilon_12 epsilon (head-on bouncing needs "
                  "epsilon_12 < 1; Nietiadi & Urbassek, Sci. Rep. 12 (2022) 10486); absent: 1, "
                  "one material")
          .range(0.01, 1)
          .optional(),
  };
}

double epsilon_12(const Params& p) {
  return p.has("epsilon_12") ? p.real("epsilon_12") : 1.0;
}

void check_common(const Params& p) {
  const std::int64_t n2 = p.integer("molecules_2");
  if (n2 != 0 && n2 < 13)
    throw InputError(p.value("molecules_2").where(),
                     "molecules_2: " + std::to_string(n2) +
                         " molecules are too few for a sphere; allowed: 0 (same as molecules) or "
                         "[13, 1e6]");
  if (p.integer("window_steps") > p.integer("steps"))
    throw InputError(p.value("window_steps").where(),
                     "window_steps: " + std::to_string(p.integer("window_steps")) +
                         " is longer than steps (" + std::to_string(p.integer("steps")) +
                         "); allowed range [1, steps]");
  if (p.integer("sample_every") * 2 > p.integer("window_steps"))
    throw InputError(p.value("sample_every").where(),
                     "sample_every: " + std::to_string(p.integer("sample_every")) +
                         " leaves fewer than 2 samples in window_steps (" +
                         std::to_string(p.integer("window_steps")) +
                         "); allowed range [1, window_steps/2]");
}

md::Units units(const Params& p) {
  md::Units u;
  u.epsilon = p.real("epsilon");
  u.sigma = p.real("sigma");
  u.mass = p.real("mass");
  return u;
}

md::MDParams md_params(const Params& p, int threads) {
  md::MDParams m;
  m.cutoff = p.real("cutoff_sigma");
  m.dt = p.real("dt_tau");
  m.threads = std::max(1, threads);
  m.epsilon_12 = epsilon_12(p);
  return m;
}

md::EquilibrationParams eq_params(const Params& p) {
  md::EquilibrationParams e;
  e.ke_per_molecule = p.real("target_ke");
  e.rescale_steps = p.integer("equilibration_steps");
  return e;
}

md::CollisionParams collision_params(const Params& p, const md::Units& u) {
  md::CollisionParams c;
  c.steps = p.integer("steps");
  c.observe_interval = static_cast<int>(p.integer("sample_every"));
  c.window_steps = p.integer("window_steps");
  c.max_approach_steps = p.integer("max_approach_steps");
  c.extension_steps = p.integer("extension_steps");
  c.max_extensions = static_cast<int>(p.integer("max_extensions"));
  c.drift_limit = p.real("drift_limit");
  c.units = u;
  return c;
}

int molecules_2(const Params& p) {
  const auto n2 = p.integer("molecules_2");
  return static_cast<int>(n2 == 0 ? p.integer("molecules") : n2);
}

// Sites never within the cutoff: the closest approach of two sites on straight lines is at
// least b - R1 - R2 (R = R_max of the lattice sites).
void check_reach(const Params& p) {
  const md::LJ lj(p.real("cutoff_sigma"), true);
  const double a = md::fcc_equilibrium_lattice_constant(lj);
  const md::ParticleShape s1 = md::build_fcc_sphere(static_cast<int>(p.integer("molecules")), a);
  const md::ParticleShape s2 = md::build_fcc_sphere(molecules_2(p), a);
  const double d = 0.5 * (s1.diameter + s2.diameter);
  const double b = p.real("offset") * d;
  if (b - s1.r_max - s2.r_max > lj.rc)
    throw InputError(p.value("offset").where(),
                     "offset: " + format_short(p.real("offset")) + " D (b = " + format_short(b) +
                         " sigma) keeps every pair of molecules beyond the cutoff (" +
                         format_short(lj.rc) +
                         " sigma): the particles cannot interact; allowed up to " +
                         format_short((s1.r_max + s2.r_max + lj.rc) / d) + " D");
}

void set_meta(Table& t, const Params& p, const md::Units& u, const md::MDParams& m) {
  t.meta["units"] = "SI; engine in reduced LJ units: sigma = " + format_short(u.sigma) +
                    " m, epsilon = " + format_short(u.epsilon) + " J, m = " + format_short(u.mass) +
                    " kg, tau = sigma sqrt(m/epsilon) = " + format_short(u.time()) +
                    " s, velocity unit sqrt(epsilon/m) = " + format_short(u.velocity()) + " m/s";
  t.meta["cutoff"] =
      format_short(m.cutoff) + " sigma = " + format_short(m.cutoff * u.sigma) + " m (shifted)";
  t.meta["dt"] = format_short(m.dt) + " tau = " + format_short(m.dt * u.time()) + " s";
  t.meta["target_ke"] = format_short(p.real("target_ke")) + " epsilon per molecule";
  t.meta["diameter_definition"] = "D = 2 R_max + sigma, R_max of the FCC lattice sites";
  if (p.has("epsilon_12"))
    t.meta["epsilon_12"] = format_short(m.epsilon_12) +
                           " epsilon between molecules of different particles (epsilon within "
                           "each particle)";
}

// Engine std::invalid_argument / runtime_error carry their own explanation; name the node's
// parameters where the engine speaks of its own.
[[noreturn]] void rethrow_engine(const std::exception& e) {
  std::string m = e.what();
  if (m.find("overlapping placement") != std::string::npos) m += " (parameter gap_sigma)";
  if (m.find("energy drift") != std::string::npos) m += " (parameter dt_tau)";
  throw Error(m);
}

// --- md.collision ---------------------------------------------------------------------------

void run_collision(RunContext& ctx) {
  const Params& p = ctx.params();
  const md::Units u = units(p);
  const md::MDParams m = md_params(p, ctx.threads());
  const md::LJ lj(m.cutoff, m.shift);
  const double a = md::fcc_equilibrium_lattice_constant(lj);
  const double angle = p.real("angle");
  const md::ParticleShape s1 =
      md::build_fcc_sphere(static_cast<int>(p.integer("molecules")), a, angle);
  const md::ParticleShape s2 = md::build_fcc_sphere(molecules_2(p), a, -angle);
  md::EquilibrationParams e1 = eq_params(p), e2 = e1;
  e1.seed = ctx.seed();
  e2.seed = ctx.seed() + kSecondParticle;
  ctx.progress(0.0, "equilibrating");
  const md::Particle p1 = md::equilibrate_particle(s1, m, e1);
  if (ctx.cancelled()) throw Cancelled();
  const md::Particle p2 = md::equilibrate_particle(s2, m, e2);
  if (ctx.cancelled()) throw Cancelled();
  md::PairPlacement pl;
  pl.gap = p.real("gap_sigma");
  pl.offset_fraction = p.real("offset");
  pl.impact_velocity = u.to_reduced(p.real("velocity"), md::Units::Kind::Velocity);
  const bool atoms = p.string("gap_between") == "atoms";
  md::CollisionParams cp = collision_params(p, u);
  if (const auto every = p.integer("trajectory_every"); every > 0) {
    cp.xyz_interval = static_cast<int>(every);
    cp.xyz_path = (ctx.output_dir() / (ctx.instance_name() + ".xyz")).string();
  }
  double planned = 0.0;  // set once the pair is placed
  cp.on_block = [&](long k) {
    if (ctx.cancelled()) throw Cancelled();
    ctx.progress(std::min(1.0, k / planned), "step " + std::to_string(k));
  };
  md::PairSystem sys;
  md::CollisionResult r;
  double closest = 0.0;
  try {
    if (atoms) pl.gap = md::gap_for_closest_distance(p1, p2, pl, p.real("gap_sigma"));
    sys = md::place_pair(p1, p2, pl);
    closest = md::closest_distance(sys);
    planned = static_cast<double>(md::approach_steps(sys, m, cp) + cp.steps +
                                  static_cast<long>(cp.max_extensions) * cp.extension_steps);
    r = md::run_collision(sys, m, cp);
  } catch (const Cancelled&) {
    throw;
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    rethrow_engine(e);
  }
  if (r.outcome == md::Outcome::Undecided)
    ctx.warn("outcome undecided after " + std::to_string(r.steps) + " steps: " + r.reason);
  if (r.outcome == md::Outcome::NoContact)
    ctx.warn("the particles never touched in " + std::to_string(r.steps) + " steps" +
             (r.approach_capped ? " (free-flight approach cut at max_approach_steps)" : "") + ": " +
             r.reason);
  const md::NeckEstimate neck = md::neck_estimate(a, lj, sys.d1, sys.d2, u, m.epsilon_12);
  Table adh = adhesion_table(r, cp.window_steps, neck,
                             md::approach_summary(r.observations, closest, neck, u), u);
  set_meta(adh, p, u, m);
  Table hist = history_table(r, u);
  Table out = outcome_table(r, sys, u);
  set_meta(hist, p, u, m);
  set_meta(out, p, u, m);
  out.meta["seed"] = std::to_string(ctx.seed());
  out.meta["gap_between"] = atoms ? "atoms" : "spheres";
  out.meta["sphere_gap"] = format_short(pl.gap) + " sigma (between the D/2 spheres along x)";
  {
    std::ostringstream s;  // full precision: tests compare it to 1e-6 sigma
    s.precision(17);
    s << closest;
    out.meta["closest_distance"] = s.str();
    out.meta["closest_distance_unit"] = "sigma";
  }
  if (!cp.xyz_path.empty()) out.meta["trajectory"] = cp.xyz_path;
  ctx.set_output("history", std::move(hist));
  ctx.set_output("outcome", std::move(out));
  ctx.set_output("adhesion", std::move(adh));
}

Component collision() {
  Component c;
  c.name = "md.collision";
  c.version = "2";  // 2: adhesion output, contact-time-aware run length
  c.doc =
      "NVE Lennard-Jones collision of two equilibrated FCC nanoparticles (thesis ch. 2): "
      "observables over time and the outcome stick/bounce/pass/fragment";
  c.params = common_params();
  c.params.push_back(
      Param::real("velocity", dim::velocity,
                  "Relative impact speed along x, shared in the COM frame (default: the thesis's "
                  "1.816e11 read as sigma/s, docs/errata.md 5)")
          .non_negative()
          .def("62.5 m/s"));
  c.params.push_back(
      Param::integer("trajectory_every",
                     "Steps between frames of the extended-XYZ trajectory <output dir>/<instance>"
                     ".xyz (Angstrom, ps); 0: none. Written only when the node runs, not when "
                     "its result is reused from the cache")
          .range(0, 1e9)
          .def(0));
  c.params.push_back(
      Param::choice("gap_between", {"spheres", "atoms"},
                    "What gap_sigma measures: spheres, the gap along x between the D/2 spheres; "
                    "atoms, the initial distance of the closest atoms of the two particles (thesis "
                    "sec. 2.2, '4 Angstrom apart'), the sphere gap being solved for (usually "
                    "negative; at least 0.8 sigma)")
          .def("spheres"));
  c.outputs = {Port::table("history", history_schema(), "Observables per sample, SI"),
               Port::table("outcome", outcome_schema(), "One row; meta: criterion, units"),
               Port::any_table("adhesion",
                               "One row: measured neck and approach attraction next to the JKR, "
                               "DMT, Maugis-Dugdale necks and Hamaker's force; meta: sources")};
  c.validate = [](const Params& p) {
    check_common(p);
    check_reach(p);
    if (p.string("gap_between") == "atoms" && p.real("gap_sigma") < 0.8)
      throw InputError(p.value("gap_sigma").where(),
                       "gap_sigma: " + format_short(p.real("gap_sigma")) +
                           " sigma between the closest atoms (gap_between: atoms) overlaps the "
                           "particles; allowed range [0.8, 20] sigma");
  };
  c.run = run_collision;
  return c;
}

// --- md.critical_velocity -------------------------------------------------------------------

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

void add_law_columns(Table& t, const Params& p, const md::CriticalVelocitySpec& s,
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
  (void)p;
}

void run_critical(RunContext& ctx) {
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
    // the bracket guess as multiples of the law for these particles (lattice-sphere diameters,
    // the same the result reports)
    const md::LJ lj(s.md.cutoff, s.md.shift);
    const double a = md::fcc_equilibrium_lattice_constant(lj);
    const double d1 =
        s.units.to_si(md::build_fcc_sphere(s.molecules, a).diameter, md::Units::Kind::Length);
    const double d2 =
        s.units.to_si(md::build_fcc_sphere(s.molecules2, a).diameter, md::Units::Kind::Length);
    const double v = law_values(s, d1, d2).v;
    if (p.has("v_low_law")) s.v_low_si = p.real("v_low_law") * v;
    if (p.has("v_high_law")) s.v_high_si = p.real("v_high_law") * v;
  }
  s.rel_tol = p.real("tolerance");
  s.max_runs = static_cast<int>(p.integer("max_runs"));
  s.seeds.clear();
  for (std::int64_t k = 0; k < p.integer("seeds"); ++k)
    s.seeds.push_back(ctx.seed() + static_cast<std::uint64_t>(k));
  s.md = md_params(p, ctx.threads());
  s.eq = eq_params(p);
  s.collision = collision_params(p, s.units);
  // Worker threads only read the cancellation flag; progress is reported on this thread.
  s.collision.on_block = [&ctx](long) {
    if (ctx.cancelled()) throw Cancelled();
  };
  const double expected =
      static_cast<double>(s.seeds.size()) * (2.0 + std::ceil(std::log2(1.0 / s.rel_tol)) + 1.0);
  s.on_run = [&](int done) {
    ctx.progress(std::min(0.99, done / expected), std::to_string(done) + " runs");
  };
  md::CriticalVelocityResult r;
  try {
    r = md::critical_velocity(s);
  } catch (const Cancelled&) {
    throw;
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    rethrow_engine(e);
  }
  double vmin = 1e300, vmax = 0;
  for (const auto& e : r.per_seed)
    for (const auto& [v, o] : e.runs) vmin = std::min(vmin, v), vmax = std::max(vmax, v);
  int undecided = 0;
  for (const auto& e : r.per_seed) undecided += e.undecided;
  const bool report_open = p.has("open_brackets") && p.string("open_brackets") == "report";
  if (r.bracketed == 0) {
    // Say what is known: the fastest stick and the slowest decided non-stick; an undecided run
    // is reported as such, never as either end.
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
    const std::string m = std::string(
                              "md.critical_velocity: no seed found both a sticking and a decided "
                              "non-sticking (bounce, pass, fragment) run between ") +
                          format_short(vmin) + " and " + format_short(vmax) + " m/s" + known +
                          " (" +
                          (no_contact ? "a run never touched: raise max_approach_steps or v_low"
                           : undecided > 0     ? "raise max_extensions so runs decide, or v_high"
                           : fastest_stick > 0 ? "every run stuck: raise v_high"
                                               : "no run stuck: lower v_low") +
                          ", or raise max_runs)";
    if (!report_open) throw Error(m);
    // open_brackets: report (a size ladder): the open bracket is a result, v_crit NaN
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
  Table t = critical_velocity_table(r, s, s.offset_fraction, s.angle1);
  set_meta(t, p, s.units, s.md);
  t.meta["criterion"] =
      md_plugin::outcome_criterion() +
      "; not sticking = bounce, pass, fragment (decided outcomes only); an undecided run is no "
      "evidence either way: never a bracket end (the search goes on past it while bracketing, "
      "and the bisection stops at the decided bracket it has); a no_contact run (never touched) "
      "is no evidence either way and stops the seed's search";
  t.meta["undecided_runs"] = std::to_string(undecided);
  add_law_columns(t, p, s, r);
  t.meta["tolerance"] = format_short(s.rel_tol);
  t.meta["seeds"] = std::to_string(s.seeds.size()) + " from " + std::to_string(ctx.seed());
  t.meta["bracketed_seeds"] = std::to_string(r.bracketed);
  // What this v_crit is valid for (maic/validity.hpp): the particles, the interaction and the
  // impacts the runs sampled. Consumers count the values they apply it to outside these.
  const double dmin = std::min(r.diameter_si, r.diameter2_si);
  const double dmax = std::max(r.diameter_si, r.diameter2_si);
  set_valid_range(t, "diameter",
                  {dmin, dmax, "m",
                   "the LJ particle diameters simulated (" +
                       std::to_string(std::min(s.molecules, s.molecules2)) + "-" +
                       std::to_string(std::max(s.molecules, s.molecules2)) + " molecules)"});
  set_valid_range(t, "epsilon", {s.units.epsilon, s.units.epsilon, "J", "the LJ well depth run"});
  set_valid_range(
      t, "impact_velocity",
      {0.0, vmax, "m/s",
       "up to the fastest impact the MD ran (" + format_short(vmin) + "-" + format_short(vmax) +
           " m/s sampled); slower impacts stick as the slowest sticking run did"});
  set_valid_range(t, "offset",
                  {s.offset_fraction, s.offset_fraction, "1", "the impact offset run (b / D)"});
  ctx.set_output("critical_velocity", std::move(t));
  ctx.set_output("runs", runs_table(r));
  ctx.set_output("seeds", md_plugin::seeds_table(r));
}

Component critical() {
  Component c;
  c.name = "md.critical_velocity";
  // 3: undecided runs are no bracket end; the Thornton-Ning law columns
  c.version = "3";  // 2: seeds output, contact-time-aware run length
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

Library make_library() {
  return Library{"md", "0.1.0", {collision(), critical()}};
}

}  // namespace

MAIC_PLUGIN(make_library)
