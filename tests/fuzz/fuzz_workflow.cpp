// The workflow loader: YAML (yaml-cpp, with maic's depth and size limits) and the structure
// checks of a workflow file (keys, nodes, sweeps, definitions). Any bytes must end in a workflow
// or maic::Error / diagnostics, without a crash, a hang or unbounded memory.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "maic/errors.hpp"
#include "workflow.hpp"

namespace {

// One scratch file per process, in memory where there is /dev/shm.
const std::filesystem::path& scratch() {
  static const std::filesystem::path p = [] {
    std::filesystem::path dir = std::filesystem::exists("/dev/shm")
                                    ? std::filesystem::path("/dev/shm")
                                    : std::filesystem::temp_directory_path();
    return dir / ("maic-fuzz-workflow-" + std::to_string(::getpid()) + ".yaml");
  }();
  return p;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  {
    std::ofstream out(scratch(), std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    maic::Diagnostics diag;
    maic::load_workflow(scratch(), diag);
  } catch (const maic::Error&) {
  }
  try {
    maic::parse_yaml(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml");
  } catch (const maic::Error&) {
  }
  return 0;
}
