#include "plugin/device_run.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/diagnostics.hpp"
#include "engine/insertion.hpp"
#include "maic/schemas/meta.hpp"
#include "plugin/parse.hpp"
#include "plugin/tables.hpp"

namespace maic::dem_plugin {

namespace {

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

long next_multiple(long step, long every) {
  return every > 0 ? (step / every + 1) * every : std::numeric_limits<long>::max();
}

}  // namespace

DeviceRun::DeviceRun(RunContext& ctx, Stepper* stepper)
    : ctx_(ctx), stepper_(stepper), restart_(ctx.string("restart_from")) {
  build_system();
  if (stepper_) {
    if (!restart_.empty()) throw Error("restart_from: this component cannot restart a run");
    stepper_->start(*sys_);
  }
  plan_stops();
  start_or_restart();
}

void DeviceRun::build_system() {
  std::vector<int> counts;
  std::vector<dem::ParticleInit> placed;
  e_ = engine_params(ctx_.params(), ctx_.threads(), counts, placed);
  // The field is switched on after the settling (engine: zero field before t_on, its phase
  // counted from t_on); a whole number of steps so that t_on is a step time.
  s_.n_settle = std::lround(ctx_.real("settle") / e_.dt);
  s_.t_on = static_cast<double>(s_.n_settle) * e_.dt;
  e_.field.t_on = s_.t_on;
  try {
    sys_ = std::make_unique<dem::System>(e_);
  } catch (const std::invalid_argument& err) {
    throw_engine_error(ctx_.params(), err);
  }
  if (!restart_.empty()) return;
  try {
    dem::insert_random_below(*sys_, placed, counts, ctx_.seed(), ctx_.real("insert_height"));
  } catch (const std::runtime_error& err) {
    throw Error(std::string("insertion (box, insert_height, species counts): ") + err.what());
  }
}

void DeviceRun::plan_stops() {
  const double duration = ctx_.real("duration"), dt = e_.dt;
  s_.total = s_.n_settle + std::max(1L, std::lround(std::ceil(duration / dt - 1e-9)));
  const double every = ctx_.real("sample_every") > 0 ? ctx_.real("sample_every") : duration / 10;
  s_.interval = std::max(1L, std::lround(every / dt));
  s_.ncells = static_cast<int>(ctx_.integer("density_cells"));
  s_.mcells = static_cast<int>(ctx_.integer("mixing_cells"));
  for (double t : parse_speed_times(ctx_.params()))
    s_.snap_steps.push_back(std::clamp(s_.n_settle + std::lround(t / dt), 0L, s_.total));
  auto steps_of = [&](const char* name) {  // an interval parameter in steps (0: off)
    const double v = ctx_.real(name);
    return v > 0 ? std::max(1L, std::lround(v / dt)) : 0L;
  };
  s_.traj_every = steps_of("trajectory_every");
  s_.ckpt_every = steps_of("checkpoint_every");
  // The granular state is averaged over the diagnostic samples of the statistics window.
  s_.window = ctx_.real("stats_window") > 0 ? ctx_.real("stats_window") : duration;
  s_.stats_from = std::max(s_.t_on, static_cast<double>(s_.total) * dt - s_.window);
}

void DeviceRun::start_or_restart() {
  granular_ = std::make_unique<dem::GranularStateAverage>(
      sys_->params(), static_cast<int>(ctx_.integer("granular_cells")));
  const std::filesystem::path base = ctx_.output_dir() / ctx_.instance_name();
  ckpt_file_ = base.string() + ".checkpoint";
  key_ = checkpoint_key(ctx_.params());
  const bool fresh = restart_.empty();
  if (!fresh) {
    read_checkpoint(resolve_path(ctx_.workflow_dir(), restart_), key_,
                    ctx_.params().value("restart_from").where(), st_, *granular_, *sys_);
    ctx_.warn("restarted from " + restart_ + " at t = " + format_g(sys_->time() - s_.t_on) +
              " s after switch-on (step " + std::to_string(st_.step) + " of " +
              std::to_string(s_.total) + ")");
  }
  streaming_ = ctx_.boolean("collision_stream");
  if (streaming_ && (!stepper_ || stepper_->writes_files()))
    stream_ = std::make_unique<TableStream>(base.string() + ".collisions.h5", "collisions",
                                            collision_rows_table({}, Window{}));
  if (s_.traj_every > 0) {
    traj_ =
        std::make_unique<TrajectoryWriter>(base.string() + ".trajectory", *sys_, s_.t_on, !fresh);
    if (fresh) {
      traj_->write(0, *sys_);
      st_.frames.push_back(0);
    }
  }
  if (fresh) take_snapshots(0);
  if (fresh && s_.n_settle == 0) {
    mixing_reference(st_.mixing, *sys_);
    mixing_sample(st_.mixing, *sys_, 0.0, s_.mcells);
  }
}

void DeviceRun::take_snapshots(long step) {
  for (; st_.next_snap < s_.snap_steps.size() && s_.snap_steps[st_.next_snap] == step;
       ++st_.next_snap)
    st_.snaps.push_back(speed_snapshot(*sys_, static_cast<double>(step - s_.n_settle) * e_.dt));
}

// The next stop after `step`: a diagnostic sample (the first s > step with (s - n_settle) %
// interval == 0), a frame, a checkpoint, a snapshot, or a hundredth of the run for progress.
long DeviceRun::next_stop(long step) const {
  const long r = ((step - s_.n_settle) % s_.interval + s_.interval) % s_.interval;
  const long chunk = std::max(1L, s_.total / 100);
  long next = std::min({s_.total, step + chunk, step + s_.interval - r,
                        next_multiple(step, s_.traj_every), next_multiple(step, s_.ckpt_every)});
  if (st_.next_snap < s_.snap_steps.size()) next = std::min(next, s_.snap_steps[st_.next_snap]);
  return next;
}

void DeviceRun::advance(long next) {
  try {
    if (stepper_)
      stepper_->run(next - st_.step, *sys_);
    else
      sys_->run(next - st_.step);
  } catch (const std::runtime_error& err) {
    std::string msg = err.what();
    if (!std::isnan(ckpt_time_))
      msg += "; the last checkpoint, " + ckpt_file_.string() + " (t = " + format_g(ckpt_time_) +
             " s after switch-on), is intact: restart_from resumes from it";
    throw Error(msg);
  }
  st_.step = next;
}

void DeviceRun::record(long step) {
  const bool sample = (step - s_.n_settle) % s_.interval == 0;
  const double t = static_cast<double>(step - s_.n_settle) * e_.dt;  // after the switch-on
  if (sample)
    st_.samples.push_back(dem::DiagnosticSample{t, sys_->number_density(s_.ncells),
                                                sys_->mean_speed(), sys_->mean_omega()});
  if (sample && sys_->time() >= s_.stats_from - 0.5 * e_.dt) granular_->sample(*sys_);
  if (step == s_.n_settle) mixing_reference(st_.mixing, *sys_);
  if (step >= s_.n_settle && sample) mixing_sample(st_.mixing, *sys_, t, s_.mcells);
  take_snapshots(step);
  if (traj_ && step % s_.traj_every == 0) {
    traj_->write(st_.frames.size(), *sys_);
    st_.frames.push_back(step);
  }
  if (s_.ckpt_every > 0 && step % s_.ckpt_every == 0 && step < s_.total) {
    write_checkpoint(ckpt_file_, key_, st_, *granular_, *sys_);
    ckpt_time_ = sys_->time() - s_.t_on;
  }
}

void DeviceRun::run() {
  while (st_.step < s_.total) {
    if (ctx_.cancelled()) throw Cancelled();
    advance(next_stop(st_.step));
    if (streaming_) stream_collisions();
    record(st_.step);
    ctx_.progress(static_cast<double>(st_.step) / s_.total,
                  "t = " + format_g(sys_->time() - s_.t_on) + " s after switch-on, " +
                      std::to_string(streamed_ + sys_->collisions().size()) + " collisions");
  }
}

// collision_stream: the collisions table keeps its meta and no rows; the file gets the meta too.
void DeviceRun::finish_stream(Table& col) {
  long rows = 0;
  for (const auto& [pair, n] : streamed_counts_) rows += n;
  const std::string file = (ctx_.output_dir() / ctx_.instance_name()).string() + ".collisions.h5";
  col.meta[schemas::meta::kStreamedTo] = file;
  col.meta["streamed_rows"] = std::to_string(rows);
  if (stream_) stream_->finish(col.meta);
}

// The statistics window is known before the run (plan_stops), so each stretch's rows can be
// kept or dropped as they come: the same rows, in the same order, as the table would hold.
void DeviceRun::stream_collisions() {
  const std::vector<dem::CollisionRecord> ended = sys_->take_collisions();
  streamed_ += ended.size();
  const Window w{s_.t_on, s_.stats_from, std::numeric_limits<double>::infinity()};
  for (const auto& r : ended)
    if (r.t_start >= w.t0) ++streamed_counts_[r.pair_type];
  if (stream_) stream_->append(collision_rows_table(ended, w));
}

void DeviceRun::set_outputs() {
  const double t_on = s_.t_on;
  // Collisions starting in the last stats_window of the duration (never during the settling).
  Window w{t_on, std::max(t_on, sys_->time() - s_.window), sys_->time() + e_.dt};
  if (streaming_) w.t0 = s_.stats_from;  // the window the stream kept its rows by
  const auto& species = sys_->params().species;
  Table density = number_density_table(species, st_.samples, s_.ncells);
  Table speeds = mean_speeds_table(species, st_.samples);
  Table dist =
      speed_distributions_table(species, st_.snaps, static_cast<int>(ctx_.integer("speed_bins")),
                                ctx_.real("speed_max"), ctx_.real("spin_max"));
  Table col = collisions_table(*sys_, w, ctx_.params());
  Table counts =
      streaming_ ? collision_counts_table(streamed_counts_, w) : collision_counts_table(*sys_, w);
  Table gran = granular_state_table(species, *granular_, w);
  Table disp = displacement_table(species, st_.mixing);
  Table mix = mixing_index_table(st_.mixing, s_.mcells);
  Table disp_dist = displacement_distribution_table(
      *sys_, st_.mixing, static_cast<int>(ctx_.integer("displacement_bins")));
  for (Table* t : {&col, &counts, &density, &speeds, &dist, &gran, &disp, &mix, &disp_dist})
    stamp(*t, *sys_, t_on);
  if (traj_)
    col.meta["trajectory"] = traj_->xdmf_path().string() + " (ParaView), " +
                             traj_->h5_path().string() + ", " + std::to_string(st_.frames.size()) +
                             " frames";
  if (!restart_.empty()) col.meta["restarted_from"] = restart_;
  if (streaming_) finish_stream(col);
  ctx_.set_output("collisions", std::move(col));
  ctx_.set_output("collision_counts", std::move(counts));
  ctx_.set_output("number_density", std::move(density));
  ctx_.set_output("mean_speeds", std::move(speeds));
  ctx_.set_output("speed_distributions", std::move(dist));
  ctx_.set_output("field", field_table(e_.field, e_.box_hi, 11));
  ctx_.set_output("displacement", std::move(disp));
  ctx_.set_output("mixing_index", std::move(mix));
  ctx_.set_output("displacement_distribution", std::move(disp_dist));
  ctx_.set_output("granular_state", std::move(gran));
}

}  // namespace maic::dem_plugin
