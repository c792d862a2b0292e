// The workflow loader: YAML (yaml-cpp, with maic's depth and size limits) and the structure
// checks of a workflow file (keys, nodes, sweeps, definitions). Any bytes must end in a workflow
// or maic::Error / diagnostics, without a crash, a hang or unbounded memory.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "maic/errors.hpp"
#include "scratch_file.hpp"
#include "workflow.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file =
      maic::fuzz::write_scratch("workflow.yaml", reinterpret_cast<const char*>(data), size);
  try {
    maic::Diagnostics diag;
    maic::load_workflow(file, diag);
  } catch (const maic::Error&) {
  }
  try {
    maic::parse_yaml(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml");
  } catch (const maic::Error&) {
  }
  return 0;
}
