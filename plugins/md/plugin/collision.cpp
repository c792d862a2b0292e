// md.collision: one NVE collision of two equilibrated LJ nanoparticles (engine/collision.hpp),
// its observables over time, its outcome and the adhesion estimates next to the measured neck.
#include <algorithm>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

#include "engine/adhesion.hpp"
#include "engine/builder.hpp"
#include "engine/collision.hpp"
#include "engine/relax.hpp"
#include "maic/format.hpp"
#include "maic/plugin.hpp"
#include "plugin/components.hpp"
#include "plugin/params.hpp"
#include "plugin/tables.hpp"

namespace maic::md_plugin {

namespace {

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

}  // namespace

Component collision_component() {
  Component c;
  c.name = "md.collision";
  // 2: adhesion output, contact-time-aware run length; 3: the kernel parameter (cluster-pair
  // AVX2 kernel by default: other round-off)
  c.version = "3";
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

}  // namespace maic::md_plugin
