// One dem.device run: the engine built from the parameters, the particles inserted (or the run
// restarted from a checkpoint), the time loop with its stops, and the output tables. The stops
// (diagnostic samples, speed snapshots, trajectory frames, checkpoints, progress reports) do not
// change the results: the engine's steps are the same however the run is cut.
#pragma once

#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/granular_state.hpp"
#include "engine/params.hpp"
#include "engine/system.hpp"
#include "maic/plugin.hpp"
#include "plugin/run_state.hpp"
#include "plugin/table_stream.hpp"
#include "plugin/trajectory.hpp"

namespace maic::dem_plugin {

// What steps the device when dem::System does not (dem_lammps: LAMMPS): it starts from the
// particles placed in `placed`, and each run() advances n steps and leaves the state in sys
// (System::adopt_state), which the diagnostics and tables then read.
class Stepper {
 public:
  virtual ~Stepper() = default;
  virtual void start(const dem::System& placed) = 0;
  virtual void run(long nsteps, dem::System& sys) = 0;
  // False on the ranks of a run spread over several that must not write side files (a streamed
  // log): all but the first.
  virtual bool writes_files() const { return true; }
};

class DeviceRun {
 public:
  // Builds the engine and inserts the particles, or restores the checkpoint of restart_from;
  // with a stepper, the particles are placed in the engine and handed to it.
  explicit DeviceRun(RunContext& ctx, Stepper* stepper = nullptr);
  // Steps to the end, stopping at every sample, snapshot, frame, checkpoint and report.
  void run();
  // Sets every output port of the component.
  void set_outputs();

 private:
  // When the run stops, in steps counted from the start of the settling.
  struct Schedule {
    long n_settle = 0;  // settling steps; the field is switched on at t_on = n_settle dt
    double t_on = 0;
    long total = 0;     // settling + duration
    long interval = 1;  // diagnostic samples, every `interval` steps either side of t_on
    long traj_every = 0, ckpt_every = 0;  // 0: off
    std::vector<long> snap_steps;         // speed snapshots
    double window = 0, stats_from = 0;    // the statistics window and its start [s]
    int ncells = 0, mcells = 0;           // density and mixing cells per side
  };

  void build_system();
  void plan_stops();
  void start_or_restart();
  long next_stop(long step) const;
  void advance(long next);
  void record(long step);
  void take_snapshots(long step);
  void stream_collisions();  // collision_stream: the log so far to the file, out of memory
  void finish_stream(Table& collisions);

  RunContext& ctx_;
  Stepper* stepper_ = nullptr;
  dem::Params e_;
  Schedule s_;
  std::unique_ptr<dem::System> sys_;
  std::unique_ptr<dem::GranularStateAverage> granular_;
  std::unique_ptr<TrajectoryWriter> traj_;
  std::unique_ptr<TableStream> stream_;  // collision_stream (on the writing rank)
  bool streaming_ = false;
  std::map<std::string, long> streamed_counts_;  // per pair type, in the statistics window
  std::size_t streamed_ = 0;                     // every ended collision taken (progress)
  RunState st_;
  std::string restart_, key_;
  std::filesystem::path ckpt_file_;
  double ckpt_time_ = std::numeric_limits<double>::quiet_NaN();  // after the switch-on [s]
};

}  // namespace maic::dem_plugin
