// `mpirun -np N maic ARGS` from the MPI tests, with the output and exit status.
#pragma once

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include "plugin_test_support.hpp"

namespace maic_test {

// Caches into dir/.cache-mpi, apart from run_maic's dir/.cache: a parallel run compared with a
// serial one computes every instance itself (and no test reuses the user's ~/.cache/maic).
inline MaicRun run_mpi(const std::string& args, const std::filesystem::path& dir, int np = 3) {
  const std::string cmd = "cd '" + dir.string() + "' && MAIC_CACHE='" +
                          (dir / ".cache-mpi").string() +
                          "' mpirun --allow-run-as-root --oversubscribe -np " + std::to_string(np) +
                          " '" MAIC_EXE "' " + args + " 2>&1";
  MaicRun r;
  FILE* pipe = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf;
  while (pipe && std::fgets(buf.data(), static_cast<int>(buf.size()), pipe)) r.output += buf.data();
  const int rc = pipe ? pclose(pipe) : -1;
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  return r;
}

}  // namespace maic_test
