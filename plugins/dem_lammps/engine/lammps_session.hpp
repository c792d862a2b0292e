// One LAMMPS instance through its C library interface (library.h), on a communicator.
//
// Why the error handling looks as it does: Debian's LAMMPS is built without LAMMPS_EXCEPTIONS,
// so an input error makes LAMMPS write "ERROR: ..." and "Last command: ..." to its log, close
// the log and call exit(1) (Error::all) or MPI_Abort (Error::one); the process cannot recover.
// The engine therefore refuses everything it can before LAMMPS sees it (device.hpp), and a
// session registers an exit handler that prints LAMMPS's error and the command that caused it
// on stderr, so that an exit from inside LAMMPS does not pass in silence.
#pragma once

#include <mpi.h>

#include <string>

namespace maic::dem_lammps {

class Session {
 public:
  // log_path: LAMMPS's log file (its errors are read from it); "" writes one in the system's
  // temporary folder, removed when the session closes.
  Session(MPI_Comm comm, std::string log_path = "");
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  void* handle() const { return lmp_; }
  // Runs one LAMMPS command (a line of an input script); remembered for the error report.
  void command(const std::string& line);
  int rank() const { return rank_; }
  int ranks() const { return ranks_; }
  const std::string& log_path() const { return log_path_; }
  int version() const;  // LAMMPS's date as YYYYMMDD

 private:
  void* lmp_ = nullptr;
  std::string log_path_;
  bool own_log_ = false;
  int rank_ = 0, ranks_ = 1;
};

}  // namespace maic::dem_lammps
