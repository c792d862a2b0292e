// Every rank's doubles on every rank, in rank order (a collective over comm): how the contact
// tracker shares its events at each step and the device its ended contacts after a run.
#pragma once

#include <mpi.h>

#include <vector>

namespace maic::dem_lammps {

inline std::vector<double> all_gather(MPI_Comm comm, const std::vector<double>& mine) {
  int ranks = 1;
  MPI_Comm_size(comm, &ranks);
  const int n = static_cast<int>(mine.size());
  std::vector<int> counts(ranks), offsets(ranks, 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  for (int r = 1; r < ranks; ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
  std::vector<double> all(static_cast<std::size_t>(offsets.back() + counts.back()));
  MPI_Allgatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE,
                 comm);
  return all;
}

}  // namespace maic::dem_lammps
