// dem.device's run loop (dem_plugin::DeviceRun) stepped by LAMMPS: a Stepper that builds a
// dem_lammps::Device from the placed particles and, at every stop of the loop, hands LAMMPS's
// state and the contacts that ended to the loop's dem::System (System::adopt_state).
#pragma once

#include <memory>

#include "engine/device.hpp"
#include "plugin/device_run.hpp"

namespace maic::dem_lammps_plugin {

class LammpsStepper : public dem_plugin::Stepper {
 public:
  explicit LammpsStepper(MPI_Comm comm) : comm_(comm) {}
  void start(const dem::System& placed) override;
  void run(long nsteps, dem::System& sys) override;
  int lammps_version() const { return device_ ? device_->lammps_version() : 0; }
  int ranks() const { return device_ ? device_->ranks() : 0; }

 private:
  MPI_Comm comm_;
  std::unique_ptr<dem_lammps::Device> device_;
  std::size_t handed_ = 0;  // collisions already given to the loop's System
};

// MPI for a run in a process that maic did not start under mpirun: initialised on first use
// (serialised: one LAMMPS run at a time in a process), finalised at exit. Under mpirun the
// core's pool owns MPI, and a node on several ranks is issue 19 part 2: refused for now.
MPI_Comm lammps_comm();

}  // namespace maic::dem_lammps_plugin
