// A test-only plugin for the core's MPI-parallel nodes (Component::mpi_parallel): its one
// component reports the communicator the core gave it, through a collective on it, so that a test
// sees how many ranks ran the instance and that they all took part. No physics.
#include <mpi.h>

#include <mutex>
#include <stdexcept>
#include <string>

#include "maic/plugin.hpp"

namespace {

using namespace maic;

// ranks: the communicator's size (1 without one); sum: the sum over its ranks of
// value * (rank + 1), by MPI_Allreduce (every rank must join it, or the run hangs: the test's
// timeout catches that); first: 1 on the rank whose outputs the core keeps.
void run_ranks(RunContext& ctx) {
  const double value = ctx.real("value");
  int size = 1, rank = 0;
  double sum = value;
  if (ctx.mpi_communicator() != RunContext::kNoCommunicator) {
    // under mpirun -np 1 two instances may run at once on the executor's threads, and MPI is
    // initialised MPI_THREAD_SERIALIZED
    static std::mutex mpi;
    std::lock_guard lock(mpi);
    MPI_Comm comm = MPI_Comm_f2c(ctx.mpi_communicator());
    MPI_Comm_size(comm, &size);
    MPI_Comm_rank(comm, &rank);
    const double mine = value * (rank + 1);
    MPI_Allreduce(&mine, &sum, 1, MPI_DOUBLE, MPI_SUM, comm);
  }
  ctx.progress(0.5, "reduced");
  // after the collective, so that the other ranks are not left waiting in it
  if (rank == ctx.integer("fail_on_rank"))
    throw std::runtime_error("testmpi.ranks fails on its rank " + std::to_string(rank));
  if (rank > 0) ctx.warn("a warning from rank " + std::to_string(rank) + ", not kept");
  ctx.set_output("ranks", Scalar{static_cast<double>(size), "1"});
  ctx.set_output("sum", Scalar{sum, "1"});
  ctx.set_output("first", Scalar{rank == 0 ? 1.0 : 0.0, "1"});
}

Library make_library() {
  Component c{
      "testmpi.ranks",
      "1",
      "Reports the ranks of its communicator (MPI-parallel)",
      {Param::real("value", dim::none, "Summed over the ranks, times rank + 1").def(1.0),
       Param::integer("fail_on_rank", "Throws on this rank of the group (-1: none)").def(-1)},
      {},
      {Port::scalar("ranks", dim::none, "ranks in the communicator"),
       Port::scalar("sum", dim::none, "sum of value * (rank + 1)"),
       Port::scalar("first", dim::none, "1 on the group's first rank")},
      run_ranks,
      nullptr};
  c.mpi_parallel = true;
  return Library{"testmpi", "1.0.0", {c}};
}

}  // namespace

MAIC_PLUGIN(make_library)
