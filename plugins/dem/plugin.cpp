// The dem library: the MAIC device as a discrete element model (thesis sec. 4.3, 4.4). This layer
// runs the engine: parameters -> engine inputs (plugin/parse.hpp: species.cpp, device_params.cpp),
// the time loop with progress, engine results -> tables (plugin/tables.cpp). Every formula
// (contacts, dipoles, fields, integration, diagnostics) is in engine/.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/diagnostics.hpp"
#include "engine/insertion.hpp"
#include "engine/params.hpp"
#include "engine/system.hpp"
#include "maic/plugin.hpp"
#include "maic/schemas/collisions.hpp"
#include "maic/schemas/granular_state.hpp"
#include "plugin/parse.hpp"
#include "plugin/run_state.hpp"
#include "plugin/tables.hpp"
#include "plugin/trajectory.hpp"

namespace {

using namespace maic;
using namespace maic::dem_plugin;

// The snapshot of every particle's speed for speed_distributions.
SpeedSnapshot speed_snapshot(const dem::System& sys, double t) {
  SpeedSnapshot s;
  s.t = t;
  for (int k = 0; k < static_cast<int>(sys.params().species.size()); ++k) {
    s.v.push_back(dem::species_speeds(sys, k, false));
    s.w.push_back(dem::species_speeds(sys, k, true));
  }
  return s;
}

// Every output time counts from the field's switch-on (t_on = the settling time); the box and
// the particle counts after any scale-up.
void stamp(Table& t, const dem::System& sys, double t_on) {
  t.meta["time"] = "after the field is switched on; settle = " + format_g(t_on) +
                   " s before (field off, negative times)";
  const auto& p = sys.params();
  const Eigen::Vector3d L = p.box_hi - p.box_lo;
  t.meta["box"] = format_g(L.x()) + " x " + format_g(L.y()) + " x " + format_g(L.z()) + " m";
  std::vector<int> n(p.species.size(), 0);
  for (int i = 0; i < sys.size(); ++i) ++n[sys.species_of(i)];
  std::string c;
  for (std::size_t k = 0; k < n.size(); ++k) {
    if (k) c += ", ";
    c += p.species[k].name;
    c += " ";
    c += std::to_string(n[k]);
  }
  t.meta["particles"] = c;
}

void run_device(RunContext& ctx) {
  std::vector<int> counts;
  std::vector<dem::ParticleInit> placed;
  dem::Params e = engine_params(ctx.params(), ctx.threads(), counts, placed);
  // The field is switched on after the settling (engine: zero field before t_on, its phase
  // counted from t_on); a whole number of steps so that t_on is a step time.
  const long n_settle = std::lround(ctx.real("settle") / e.dt);
  const double t_on = static_cast<double>(n_settle) * e.dt;
  e.field.t_on = t_on;
  std::unique_ptr<dem::System> sys;
  try {
    sys = std::make_unique<dem::System>(e);
  } catch (const std::invalid_argument& err) {
    throw_engine_error(ctx.params(), err);
  }
  const std::string& restart = ctx.string("restart_from");
  if (restart.empty()) {
    try {
      dem::insert_random_below(*sys, placed, counts, ctx.seed(), ctx.real("insert_height"));
    } catch (const std::runtime_error& err) {
      throw Error(std::string("insertion (box, insert_height, species counts): ") + err.what());
    }
  }
  const double duration = ctx.real("duration");
  const long total = n_settle + std::max(1L, std::lround(std::ceil(duration / e.dt - 1e-9)));
  const double every = ctx.real("sample_every") > 0 ? ctx.real("sample_every") : duration / 10;
  const long interval = std::max(1L, std::lround(every / e.dt));
  const int ncells = static_cast<int>(ctx.integer("density_cells"));
  std::vector<long> snap_steps;
  for (double t : parse_speed_times(ctx.params()))
    snap_steps.push_back(std::clamp(n_settle + std::lround(t / e.dt), 0L, total));

  // The run stops at every diagnostic sample (every `interval` steps on either side of the
  // switch-on), speed snapshot, trajectory frame, checkpoint and progress report; the stops do
  // not change the results (the engine's steps are the same however the run is cut).
  RunState st;
  auto take_snapshots = [&](long step) {
    for (; st.next_snap < snap_steps.size() && snap_steps[st.next_snap] == step; ++st.next_snap)
      st.snaps.push_back(speed_snapshot(*sys, static_cast<double>(step - n_settle) * e.dt));
  };
  auto next_sample = [&](long step) {  // the first step > step with (s - n_settle) % interval == 0
    const long r = ((step - n_settle) % interval + interval) % interval;
    return step + interval - r;
  };
  auto steps_of = [&](const char* name) {  // an interval parameter in steps (0: off)
    const double v = ctx.real(name);
    return v > 0 ? std::max(1L, std::lround(v / e.dt)) : 0L;
  };
  const long traj_every = steps_of("trajectory_every"), ckpt_every = steps_of("checkpoint_every");
  auto next_multiple = [](long step, long every) {
    return every > 0 ? (step / every + 1) * every : std::numeric_limits<long>::max();
  };
  // The granular state is averaged over the diagnostic samples of the statistics window.
  const double window = ctx.real("stats_window") > 0 ? ctx.real("stats_window") : duration;
  const double stats_from = std::max(t_on, static_cast<double>(total) * e.dt - window);
  dem::GranularStateAverage granular(sys->params(),
                                     static_cast<int>(ctx.integer("granular_cells")));
  const std::filesystem::path base = ctx.output_dir() / ctx.instance_name();
  const std::filesystem::path ckpt_file = base.string() + ".checkpoint";
  const std::string key = checkpoint_key(ctx.params());
  if (!restart.empty()) {
    read_checkpoint(resolve_path(ctx.workflow_dir(), restart), key,
                    ctx.params().value("restart_from").where(), st, granular, *sys);
    ctx.warn("restarted from " + restart + " at t = " + format_g(sys->time() - t_on) +
             " s after switch-on (step " + std::to_string(st.step) + " of " +
             std::to_string(total) + ")");
  }
  std::unique_ptr<TrajectoryWriter> traj;
  if (traj_every > 0) {
    traj = std::make_unique<TrajectoryWriter>(base.string() + ".trajectory", *sys, t_on,
                                              !restart.empty());
    if (restart.empty()) {
      traj->write(0, *sys);
      st.frames.push_back(0);
    }
  }
  if (restart.empty()) take_snapshots(0);
  const int mcells = static_cast<int>(ctx.integer("mixing_cells"));
  if (restart.empty() && n_settle == 0) {
    mixing_reference(st.mixing, *sys);
    mixing_sample(st.mixing, *sys, 0.0, mcells);
  }
  double ckpt_time = std::numeric_limits<double>::quiet_NaN();
  const long chunk = std::max(1L, total / 100);
  for (long& step = st.step; step < total;) {
    if (ctx.cancelled()) throw Cancelled();
    long next = std::min({total, step + chunk, next_sample(step), next_multiple(step, traj_every),
                          next_multiple(step, ckpt_every)});
    if (st.next_snap < snap_steps.size()) next = std::min(next, snap_steps[st.next_snap]);
    try {
      sys->run(next - step);
    } catch (const std::runtime_error& err) {
      std::string msg = err.what();
      if (!std::isnan(ckpt_time))
        msg += "; the last checkpoint, " + ckpt_file.string() + " (t = " + format_g(ckpt_time) +
               " s after switch-on), is intact: restart_from resumes from it";
      throw Error(msg);
    }
    step = next;
    if ((step - n_settle) % interval == 0)
      st.samples.push_back(dem::DiagnosticSample{static_cast<double>(step - n_settle) * e.dt,
                                                 sys->number_density(ncells), sys->mean_speed(),
                                                 sys->mean_omega()});
    if ((step - n_settle) % interval == 0 && sys->time() >= stats_from - 0.5 * e.dt)
      granular.sample(*sys);
    if (step == n_settle) mixing_reference(st.mixing, *sys);
    if (step >= n_settle && (step - n_settle) % interval == 0)
      mixing_sample(st.mixing, *sys, static_cast<double>(step - n_settle) * e.dt, mcells);
    take_snapshots(step);
    if (traj && step % traj_every == 0) {
      traj->write(st.frames.size(), *sys);
      st.frames.push_back(step);
    }
    if (ckpt_every > 0 && step % ckpt_every == 0 && step < total) {
      write_checkpoint(ckpt_file, key, st, granular, *sys);
      ckpt_time = sys->time() - t_on;
    }
    ctx.progress(static_cast<double>(step) / total,
                 "t = " + format_g(sys->time() - t_on) + " s after switch-on, " +
                     std::to_string(sys->collisions().size()) + " collisions");
  }
  const auto& samples = st.samples;
  const auto& snaps = st.snaps;
  // Collisions starting in the last stats_window of the duration (never during the settling).
  const Window w{t_on, std::max(t_on, sys->time() - window), sys->time() + e.dt};
  const auto& species = sys->params().species;
  Table density = number_density_table(species, samples, ncells);
  Table speeds = mean_speeds_table(species, samples);
  Table dist =
      speed_distributions_table(species, snaps, static_cast<int>(ctx.integer("speed_bins")),
                                ctx.real("speed_max"), ctx.real("spin_max"));
  Table col = collisions_table(*sys, w, ctx.params());
  Table counts_t = collision_counts_table(*sys, w);
  Table gran = granular_state_table(species, granular, w);
  for (Table* t : {&col, &counts_t, &density, &speeds, &dist, &gran}) stamp(*t, *sys, t_on);
  if (traj) {
    col.meta["trajectory"] = traj->xdmf_path().string() + " (ParaView), " +
                             traj->h5_path().string() + ", " + std::to_string(st.frames.size()) +
                             " frames";
  }
  if (!restart.empty()) col.meta["restarted_from"] = restart;
  ctx.set_output("collisions", std::move(col));
  ctx.set_output("collision_counts", std::move(counts_t));
  ctx.set_output("number_density", std::move(density));
  ctx.set_output("mean_speeds", std::move(speeds));
  ctx.set_output("speed_distributions", std::move(dist));
  ctx.set_output("field", field_table(e.field, e.box_hi, 11));
  Table disp = displacement_table(species, st.mixing), mix = mixing_index_table(st.mixing, mcells);
  Table disp_dist = displacement_distribution_table(
      *sys, st.mixing, static_cast<int>(ctx.integer("displacement_bins")));
  for (Table* t : {&disp, &mix, &disp_dist}) stamp(*t, *sys, t_on);
  ctx.set_output("displacement", std::move(disp));
  ctx.set_output("mixing_index", std::move(mix));
  ctx.set_output("displacement_distribution", std::move(disp_dist));
  ctx.set_output("granular_state", std::move(gran));
}

Component device() {
  Component c;
  c.name = "dem.device";
  c.version = "4";  // 2: unbiased granular temperature (n - 1); 3: force-time durations, walls;
                    // 4: host_radius, window_duration in meta at full precision with units
                    // under stiffness_scale
  c.doc =
      "DEM of the MAIC device (thesis sec. 4.3, 4.4): spheres of several species inserted at "
      "random in a closed box, settling under gravity, then magnets driven by the coil's field; "
      "collision log, collision counts, number density, mean speeds, speed histograms, "
      "displacements and mixing index, and the field";
  c.params = device_param_specs();
  c.outputs = {
      Port::table("collisions", schemas::collisions(),
                  "One row per contact in the window, plus rebound_velocity, id_1, id_2, "
                  "reduced_mass, effective_radius; duration: the time of non-zero normal force "
                  "(a Walton-Braun contact ends at its residual overlap; a re-contact inside the "
                  "dent belongs to the same row); meta: contact_model, stiffness/E, time_step"),
      Port::table("collision_counts", counts_schema(), "Collisions per pair in the window"),
      Port::table("number_density", density_schema(), "Fraction of each species per cell"),
      Port::table("mean_speeds", speeds_schema(), "Mean translational and rotational speeds"),
      Port::table("granular_state", schemas::granular_state(),
                  "Per species and slab over the statistics window: number density, solid "
                  "fraction, granular temperature"),
      Port::table("speed_distributions", distributions_schema(),
                  "Histograms of |v| and |omega| per species at speed_times"),
      Port::any_table("displacement",
                      "Per species and diagnostic sample after the switch-on: the mean distance "
                      "from the position at the switch-on in particle diameters (thesis Fig 4.7)"),
      Port::any_table("mixing_index",
                      "Per diagnostic sample: Lacey's mixing index of the magnets among all "
                      "particles over mixing_cells^3 cells (0 segregated, ~1 random)"),
      Port::any_table("displacement_distribution",
                      "Per species at the end: the histogram of the displacement since the "
                      "switch-on in diameters (thesis Fig 4.8)"),
      Port::any_table("field",
                      "The external field at the box centre and on its vertical x-z mid-plane "
                      "(11 x 11 points): amplitude B_peak (largest |B| over a period), B at the "
                      "instant of the largest |B| at the centre, |grad B_peak|; meta "
                      "B_peak_at_centre, current"),
  };
  c.validate = validate_device;
  c.advise = advise_device;
  // the particles_file's and field_map's contents join the cache key: editing a file reruns the
  // node (and so do the checkpoint's, when the run restarts from one)
  c.cache_extra = [](const Params& p, const std::filesystem::path& dir) -> std::string {
    std::string out;
    for (const std::string& file : {particles_file_path(p), field_map_path(p),
                                    p.string("restart_from").empty()
                                        ? std::string()
                                        : resolve_path(dir, p.string("restart_from")).string()}) {
      if (file.empty()) continue;
      std::ifstream in(file, std::ios::binary);
      out.append(std::istreambuf_iterator<char>(in), {});
    }
    return out;
  };
  c.run = run_device;
  return c;
}

Library make_library() {
  // The shared materials file (libs/materials): a species bound to a particle of the workflow
  // takes its material's density from it.
  return Library{
      "dem", MAIC_VERSION_STRING, {device()}, {{"materials", "materials/materials.yaml"}}};
}

}  // namespace

MAIC_PLUGIN(make_library)
