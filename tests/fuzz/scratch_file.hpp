// A scratch file per fuzzing process for readers that take a path, in memory where there is
// /dev/shm: each input is written there and read back.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace maic::fuzz {

inline std::filesystem::path write_scratch(const std::string& suffix, const char* data,
                                           std::size_t size) {
  static const std::filesystem::path dir = std::filesystem::exists("/dev/shm")
                                               ? std::filesystem::path("/dev/shm")
                                               : std::filesystem::temp_directory_path();
  const std::filesystem::path p = dir / ("maic-fuzz-" + std::to_string(::getpid()) + "-" + suffix);
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(data, static_cast<std::streamsize>(size));
  return p;
}

}  // namespace maic::fuzz
