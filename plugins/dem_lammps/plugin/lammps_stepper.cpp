#include "plugin/lammps_stepper.hpp"

#include <cstdlib>
#include <stdexcept>

#include "maic/plugin.hpp"

namespace maic::dem_lammps_plugin {

void LammpsStepper::start(const dem::System& placed) {
  std::vector<dem::ParticleInit> parts(static_cast<std::size_t>(placed.size()));
  for (int i = 0; i < placed.size(); ++i) {
    const Eigen::Vector3d m = placed.dipole(i);  // a magnet's moment, placed by dem.device
    parts[i] = {placed.species_of(i), placed.position(i), placed.velocity(i), placed.omega(i),
                m.norm() > 0.0 ? Eigen::Vector3d(m.normalized()) : Eigen::Vector3d(0, 0, 1)};
  }
  try {
    device_ = std::make_unique<dem_lammps::Device>(placed.params(), comm_);
  } catch (const std::invalid_argument& e) {
    throw Error(e.what());
  }
  device_->insert(parts);
}

void LammpsStepper::run(long nsteps, dem::System& sys) {
  device_->run(nsteps);
  // moved out: the run's log lives in sys (or in a streamed file), not twice
  const std::vector<dem::CollisionRecord> ended = device_->take_collisions();
  sys.adopt_state(device_->positions(), device_->velocities(), device_->omegas(), device_->time(),
                  device_->steps(), ended);
}

bool LammpsStepper::writes_files() const {
  int rank = 0;
  MPI_Comm_rank(comm_, &rank);
  return rank == 0;
}

namespace {

bool g_we_initialised = false;

void finalise_mpi() {
  int done = 0;
  MPI_Finalized(&done);
  if (!done) MPI_Finalize();
}

}  // namespace

MPI_Comm lammps_comm(int core_comm) {
  if (core_comm != RunContext::kNoCommunicator) return MPI_Comm_f2c(core_comm);
  int up = 0;
  MPI_Initialized(&up);
  if (up && !g_we_initialised)  // MPI started by someone else, who gave no communicator
    throw Error(
        "dem_lammps.device: MPI is running, but maic gave this node no communicator (a maic "
        "core built without MPI, started under mpirun?); run the workflow without mpirun, or "
        "with a maic built with MPI (MAIC_WITH_MPI)");
  if (!up) {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
    g_we_initialised = true;
    std::atexit(finalise_mpi);
  }
  return MPI_COMM_SELF;
}

}  // namespace maic::dem_lammps_plugin
