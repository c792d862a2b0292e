#include "engine/lammps_session.hpp"

#define LAMMPS_LIB_MPI 1
#include <lammps/library.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace maic::dem_lammps {

namespace {

// The open session whose log an exit from inside LAMMPS is explained from (one at a time:
// LAMMPS's exit ends the process whichever session caused it).
std::string g_active_log;
std::string g_last_command;
bool g_handler_registered = false;

void report_lammps_exit() {
  if (g_active_log.empty()) return;
  std::ifstream in(g_active_log);
  std::string line, error, last;
  while (std::getline(in, line)) {
    if (line.rfind("ERROR", 0) == 0) error = line;
    if (line.rfind("Last command: ", 0) == 0) last = line.substr(14);
  }
  if (error.empty()) return;  // an exit that is not LAMMPS's
  std::fprintf(stderr, "dem.lammps: LAMMPS stopped the run: %s\n  LAMMPS command: %s\n  log: %s\n",
               error.c_str(), (last.empty() ? g_last_command : last).c_str(), g_active_log.c_str());
}

}  // namespace

Session::Session(MPI_Comm comm, std::string log_path) : log_path_(std::move(log_path)) {
  MPI_Comm_rank(comm, &rank_);
  MPI_Comm_size(comm, &ranks_);
  if (log_path_.empty()) {
    // one name on every rank: rank 0 writes the log, the others only read it on an error
    long stamp = rank_ == 0 ? static_cast<long>(getpid()) : 0;
    MPI_Bcast(&stamp, 1, MPI_LONG, 0, comm);
    log_path_ =
        (std::filesystem::temp_directory_path() / ("maic-lammps-" + std::to_string(stamp) + ".log"))
            .string();
    own_log_ = true;
  }
  std::vector<std::string> args = {"maic", "-screen", "none", "-echo",
                                   "none", "-nocite", "-log", log_path_};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  if (!g_handler_registered) {
    std::atexit(report_lammps_exit);
    g_handler_registered = true;
  }
  g_active_log = log_path_;
  lmp_ = lammps_open(static_cast<int>(argv.size()), argv.data(), comm, nullptr);
  if (!lmp_) throw std::runtime_error("dem.lammps: LAMMPS could not be started");
}

Session::~Session() {
  lammps_close(lmp_);
  if (g_active_log == log_path_) g_active_log.clear();
  if (own_log_ && rank_ == 0) {
    std::error_code ec;
    std::filesystem::remove(log_path_, ec);
  }
}

void Session::command(const std::string& line) {
  g_last_command = line;
  lammps_command(lmp_, line.c_str());
}

int Session::version() const {
  return lammps_version(lmp_);
}

}  // namespace maic::dem_lammps
