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
  // Only the communicator's first rank writes side files (every rank of an MPI-parallel node
  // runs the loop, into the same output folder).
  bool writes_files() const override;

 private:
  MPI_Comm comm_;
  std::unique_ptr<dem_lammps::Device> device_;
};

// The communicator LAMMPS runs on. Under mpirun the core gives it (core_comm, the Fortran
// handle of RunContext::mpi_communicator: the node's group of ranks). In a process that maic did
// not start under mpirun there is none: MPI is initialised here on first use (serialised: one
// LAMMPS run at a time in a process), finalised at exit, and LAMMPS runs on MPI_COMM_SELF.
MPI_Comm lammps_comm(int core_comm);

}  // namespace maic::dem_lammps_plugin
