#include "plugin/tables.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <vector>

#include "maic/schemas/critical_velocity.hpp"
#include "maic/table_rows.hpp"

namespace maic::md_plugin {

using K = md::Units::Kind;

namespace {

std::string sci(double x) {  // std::to_string prints 1.8e-10 as 0.000000
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

}  // namespace

std::string outcome_criterion() {
  return "evaluated on the last window_steps of the run, d_c = (D1 + D2)/2 + 1 sigma: fragment if "
         "either particle lost more than 10 % of its atoms (atoms outside both main 1.5-sigma "
         "clusters, evaporated atoms not counted); stick if connected at every sample of the "
         "window, |s| < d_c at the end and |d|s|/dt| < 0.01 sigma/tau; bounce if connected at no "
         "sample, |s| > d_c and growing, with the relative x velocity reversed (u_x > 0); pass as "
         "bounce but u_x < 0; otherwise the run is extended (extension_steps, at most "
         "max_extensions times) and then reported undecided; no_contact if never connected and not "
         "separating (a run that never touched, extended like undecided). The run is first "
         "judged after the free-flight time to first contact at the impact velocity "
         "(approach_steps, capped at max_approach_steps) plus steps. Evaporated atoms (no atom "
         "within "
         "the cutoff) are counted separately and never decide the outcome";
}

namespace {

// |V2 - V1| [the observation's units]
double speed(const md::Observation& o) {
  return std::sqrt(o.vrel[0] * o.vrel[0] + o.vrel[1] * o.vrel[1] + o.vrel[2] * o.vrel[2]);
}

// The columns of the history, from an observation in SI (md::to_si).
const TableRows<md::Observation>& history_rows() {
  using O = md::Observation;
  static const TableRows<O> rows =
      TableRows<O>()
          .add("time", "s", "sample time", &O::time)
          .add("separation", "m", "|R2 - R1| of the centres of mass", &O::distance)
          .add("relative_velocity", "m/s", "|V2 - V1|", speed)
          .add("temperature_1", "K", "2 KE_int/(3N - 3) k_B of particle 1",
               [](const O& o) { return o.temperature[0]; })
          .add("temperature_2", "K", "the same of particle 2",
               [](const O& o) { return o.temperature[1]; })
          .add("potential_energy", "J", "LJ energy of the pair", &O::potential)
          .add("kinetic_energy", "J", "kinetic energy of the pair", &O::kinetic)
          .add("total_energy", "J", "potential + kinetic", &O::total)
          .add("exchanged", "1",
               "atoms with most of their 1.5-sigma neighbours in the other particle", &O::exchanged)
          .add("neck_diameter", "m", "twice the contact atoms' largest distance from the neck axis",
               &O::neck_diameter)
          .add("force_x", "N", "x force on particle 1 from particle 2 (> 0: attraction)",
               [](const O& o) { return o.force12[0]; })
          .add("relative_velocity_x", "m/s", "V2x - V1x (initially -velocity)",
               [](const O& o) { return o.vrel[0]; })
          .add("evaporated", "1", "atoms with no atom within the cutoff", &O::evaporated);
  return rows;
}

struct OutcomeRow {
  std::string outcome;
  double final_relative_velocity = 0, restitution = 0, contact_time = 0;
  std::int64_t evaporated = 0;
  double diameter = 0, final_relative_velocity_x = 0, diameter_2 = 0;
  std::int64_t steps = 0, approach_steps = 0, extensions = 0;
  std::string reason;
};

const TableRows<OutcomeRow>& outcome_rows() {
  using O = OutcomeRow;
  static const TableRows<O> rows =
      TableRows<O>()
          .add("outcome", "1", "stick, bounce, pass, fragment, undecided or no_contact",
               &O::outcome)
          .add("final_relative_velocity", "m/s", "|V2 - V1| at the last sample",
               &O::final_relative_velocity)
          .add("restitution", "1", "its ratio to the initial |V2 - V1| (NaN from rest)",
               &O::restitution)
          .add("contact_time", "s", "first to last sample with the particles connected",
               &O::contact_time)
          .add("evaporated", "1", "evaporated atoms at the last sample", &O::evaporated)
          .add("diameter", "m", "particle 1's D = 2 R_max + sigma", &O::diameter)
          .add("final_relative_velocity_x", "m/s", "V2x - V1x at the last sample",
               &O::final_relative_velocity_x)
          .add("diameter_2", "m", "particle 2's D", &O::diameter_2)
          .add("steps", "1", "steps run", &O::steps)
          .add("approach_steps", "1", "free-flight steps before the judged run", &O::approach_steps)
          .add("extensions", "1", "extensions of the run", &O::extensions)
          .add("reason", "1", "why the outcome was decided", &O::reason);
  return rows;
}

}  // namespace

Schema history_schema() {
  return history_rows().schema("md_history", "observables of a two-particle collision");
}

Schema outcome_schema() {
  return outcome_rows().schema("md_outcome", "outcome of a two-particle collision");
}

Table history_table(const md::CollisionResult& r, const md::Units& u) {
  std::vector<md::Observation> rows;
  rows.reserve(r.observations.size());
  for (const md::Observation& o : r.observations) rows.push_back(md::to_si(o, u));
  Table tab = history_rows().table(rows);
  tab.meta["columns"] =
      "separation: |R2 - R1| of the centres of mass; relative_velocity: |V2 - V1|; "
      "relative_velocity_x: V2x - V1x (initially -velocity); force_x: x component of the LJ force "
      "on particle 1 from particle 2 (> 0: attraction); temperature_i = 2 KE_int/(3N - 3) k_B; "
      "exchanged: atoms with most of their 1.5-sigma neighbours in the other particle; "
      "neck_diameter: twice the largest distance, perpendicular to R2 - R1, of a contact atom "
      "from the contact atoms' centroid; evaporated: atoms with no atom within the cutoff";
  return tab;
}

Table outcome_table(const md::CollisionResult& r, const md::PairSystem& sys, const md::Units& u) {
  const md::Observation& first = r.observations.front();
  const md::Observation& last = r.observations.back();
  const double v0 = speed(first), v1 = speed(last);
  double t_on = -1, t_off = -1;
  for (const auto& o : r.observations)
    if (o.connected) {
      if (t_on < 0) t_on = o.time;
      t_off = o.time;
    }
  const double contact = t_on < 0 ? 0.0 : t_off - t_on;
  Table tab = outcome_rows().table(
      {{md::to_string(r.outcome), u.to_si(v1, K::Velocity),
        v0 > 0 ? v1 / v0 : std::numeric_limits<double>::quiet_NaN(), u.to_si(contact, K::Time),
        last.evaporated, u.to_si(sys.d1, K::Length), u.to_si(last.vrel[0], K::Velocity),
        u.to_si(sys.d2, K::Length), r.steps, r.approach_steps, r.extensions, r.reason}});
  tab.meta["criterion"] = outcome_criterion();
  tab.meta["columns"] =
      "final_relative_velocity: |V2 - V1| at the last sample; restitution: its ratio to the "
      "initial |V2 - V1| (NaN for a start at rest); contact_time: from the first to the last "
      "sample at which the particles are connected (one 1.5-sigma cluster); diameter: D = 2 "
      "R_max + sigma of particle 1's lattice sites";
  return tab;
}

Table adhesion_table(const md::CollisionResult& r, long window_steps, const md::NeckEstimate& e,
                     const md::ApproachSummary& a, const md::Units& u) {
  const md::Observation& last = r.observations.back();
  double neck = 0.0;
  int n = 0;
  for (const auto& o : r.observations)
    if (o.step >= last.step - window_steps) neck += o.neck_diameter, ++n;
  const auto one = [](double x) { return std::vector<double>{x}; };
  Table tab;
  tab.add("neck_diameter", "m", one(u.to_si(last.neck_diameter, K::Length)))
      .add("neck_diameter_mean", "m", one(u.to_si(neck / n, K::Length)))
      .add("jkr_neck_diameter", "m", one(2.0 * e.jkr_radius))
      .add("dmt_neck_diameter", "m", one(2.0 * e.dmt_radius))
      .add("maugis_dugdale_neck_diameter", "m", one(2.0 * e.maugis_dugdale_radius))
      .add("tabor_parameter", "1", one(e.tabor))
      .add("radius_eff", "m", one(e.radius_eff))
      .add("youngs_modulus", "Pa", one(e.youngs))
      .add("poisson_ratio", "1", one(e.poisson))
      .add("contact_modulus", "Pa", one(e.contact_modulus))
      .add("work_of_adhesion", "J/m^2", one(e.work_of_adhesion))
      .add("work_of_adhesion_100", "J/m^2", one(e.work_of_adhesion_100))
      .add("hamaker_constant", "J", one(e.hamaker))
      .add("approach_time", "s", one(a.duration))
      .add("approach_samples", "1", std::vector<std::int64_t>{a.samples})
      .add("closest_distance", "m", one(a.closest_start))
      .add("mean_attraction", "N", one(a.mean_force))
      .add("hamaker_force_start", "N", one(a.hamaker_start))
      .add("hamaker_force_mean", "N", one(a.hamaker_mean));
  tab.meta["columns"] =
      "neck_diameter: at the last sample; neck_diameter_mean: over the last window_steps; "
      "*_neck_diameter: 2a at zero load, JKR a^3 = 6 pi w R_eff^2/K (thesis eq 2.6), DMT a^3 = 2 "
      "pi w R_eff^2/K, Maugis-Dugdale at lambda = 1.157 tabor_parameter (libs/contact); "
      "tabor_parameter: (R_eff w^2/(E*^2 z0^3))^(1/3), z0 = (111) plane spacing = " +
      sci(e.z0) +
      " m; radius_eff: R1 R2/(R1 + R2), R = D/2; approach: the samples from the start to the "
      "largest "
      "approach speed before the first closest approach of the centres of mass; mean_attraction: "
      "mean x "
      "force on particle 1 from particle 2 over "
      "them (> 0: attraction); hamaker_force_*: A R1 R2/(6 D^2 (R1 + R2)) (thesis eq 2.4) with D "
      "the closest-molecule distance, at the start and averaged with D(t) = D(0) - (|s(0)| - "
      "|s(t)|) floored at sqrt(A/(12 pi w))";
  tab.meta["material"] =
      "zero-temperature LJ FCC crystal of the engine's potential and lattice constant: C11, C12, "
      "C44 from Born's lattice sums (Born & Huang 1954; Wallace 1972), E and nu their "
      "Voigt-Reuss-Hill average (Hill 1952); w = 2 gamma of rigid (111) half-crystals, the "
      "pairs across the plane summed (work_of_adhesion_100: the (100) facet); A = pi^2 C rho^2, "
      "C = 4 epsilon sigma^6 (Hamaker 1937), without the cutoff (plugins/md/engine/lj_solid.hpp)";
  tab.meta["c11_c12_c44"] = sci(e.c11) + ", " + sci(e.c12) + ", " + sci(e.c44) + " Pa";
  tab.meta["bulk_shear"] = sci(e.bulk) + ", " + sci(e.shear) + " Pa";
  tab.meta["hamaker_floor"] =
      sci(a.separation_floor) + " m, reached by " + std::to_string(a.floored) + " approach samples";
  return tab;
}

namespace {

// md.critical_velocity's row: the shared columns, then the seeds' spread and the runs.
struct CriticalRow : schemas::CriticalVelocity {
  double v_spread = 0;
  std::int64_t runs = 0;
};

const TableRows<CriticalRow>& critical_rows() {
  static const TableRows<CriticalRow> rows =
      TableRows<CriticalRow>()
          .add(schemas::critical_velocity_rows())
          .add("v_spread", "m/s", "max - min of the seeds' v_crit", &CriticalRow::v_spread)
          .add("runs", "1", "collision runs, all seeds", &CriticalRow::runs);
  return rows;
}

}  // namespace

Table critical_velocity_table(const md::CriticalVelocityResult& r,
                              const md::CriticalVelocitySpec& s, double offset, double angle) {
  double lo = 1e300, hi = 0.0;
  for (const auto& e : r.per_seed)
    if (e.bracketed) {
      lo = std::min(lo, e.v_stick_si);
      hi = std::max(hi, e.v_nonstick_si);
    }
  double v_crit = r.mean_si;
  if (r.bracketed == 0) {
    // an open bracket (reported on request): no v_crit; what is known in the band columns
    v_crit = std::numeric_limits<double>::quiet_NaN();
    lo = 0.0;
    hi = 0.0;
    for (const auto& e : r.per_seed) {
      lo = std::max(lo, e.v_stick_si);
      if (e.v_nonstick_si > 0) hi = hi > 0 ? std::min(hi, e.v_nonstick_si) : e.v_nonstick_si;
    }
  }
  Table tab = critical_rows().table(
      {{{s.units.epsilon, s.molecules, r.diameter_si, offset, angle, v_crit, lo, hi},
        r.max_si - r.min_si,
        r.runs}});
  tab.meta["schema"] = "critical_velocity";
  tab.meta["columns"] =
      "v_crit: mean over the bracketed seeds of each seed's bisection midpoint; v_stick: the "
      "lowest sticking end and v_nonstick the highest non-sticking end of the seeds' final "
      "brackets (the band holds every seed's bracket); v_spread: max - min of the seeds' v_crit; "
      "runs: collision runs, all seeds; with no bracketed seed (open_brackets: report) v_crit is "
      "NaN, v_stick the fastest stick and v_nonstick the slowest decided non-stick seen (0: "
      "none)";
  return tab;
}

Table runs_table(const md::CriticalVelocityResult& r) {
  std::vector<std::int64_t> seed;
  std::vector<double> v;
  std::vector<std::string> outcome;
  for (std::size_t k = 0; k < r.per_seed.size(); ++k)
    for (const auto& [vel, o] : r.per_seed[k].runs) {
      seed.push_back(static_cast<std::int64_t>(k));
      v.push_back(vel);
      outcome.push_back(md::to_string(o));
    }
  Table tab;
  tab.add("seed_index", "1", seed).add("velocity", "m/s", v).add("outcome", outcome);
  return tab;
}

Table seeds_table(const md::CriticalVelocityResult& r) {
  std::vector<std::int64_t> seed, bracketed, runs, no_contact, undecided, stopped;
  std::vector<double> vc, vs, vn;
  for (const auto& e : r.per_seed) {
    seed.push_back(static_cast<std::int64_t>(e.seed));
    bracketed.push_back(e.bracketed ? 1 : 0);
    vc.push_back(e.v_crit_si);
    vs.push_back(e.v_stick_si);
    vn.push_back(e.v_nonstick_si);
    runs.push_back(static_cast<std::int64_t>(e.runs.size()));
    no_contact.push_back(e.no_contact ? 1 : 0);
    undecided.push_back(e.undecided);
    stopped.push_back(e.stopped_undecided ? 1 : 0);
  }
  Table tab;
  tab.add("seed", "1", seed)
      .add("bracketed", "1", bracketed)
      .add("v_crit", "m/s", vc)
      .add("v_stick", "m/s", vs)
      .add("v_nonstick", "m/s", vn)
      .add("runs", "1", runs)
      .add("no_contact", "1", no_contact)
      .add("undecided", "1", undecided)
      .add("stopped_undecided", "1", stopped);
  tab.meta["columns"] =
      "seed: equilibration seed of particle 1 (particle 2: seed + 0x9E3779B97F4A7C15); v_crit: "
      "midpoint of the seed's final bracket [v_stick, v_nonstick] (0 if not bracketed); "
      "no_contact: 1 if a run never touched and cut the search short; undecided: the seed's "
      "undecided runs (never a bracket end); stopped_undecided: 1 if its bisection stopped at "
      "an undecided midpoint (the bracket is then wider than the tolerance); v_stick, v_nonstick "
      "of an unbracketed seed: the fastest stick and slowest decided non-stick seen (0: none)";
  return tab;
}

}  // namespace maic::md_plugin
