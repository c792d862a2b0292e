// A LAMMPS input error inside a Session (test dem_lammps.error_is_reported): LAMMPS exits the
// process (Debian's build has no exceptions); the session's exit handler must print LAMMPS's
// error and the command that caused it on stderr. The ctest test matches that text.
#include <mpi.h>

#include "engine/lammps_session.hpp"

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  {
    maic::dem_lammps::Session s(MPI_COMM_WORLD);
    s.command("units si");
    s.command("bogus_command 1 2 3");  // LAMMPS: ERROR: Unknown command
  }
  MPI_Finalize();
  return 0;  // not reached
}
