// Helpers for the core tests: run the maic command, make scratch directories, read results.
#pragma once

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace maic::test {

namespace fs = std::filesystem;

struct Result {
  int status = -1;
  std::string out;  // stdout and stderr together
};

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// Runs a shell command with stderr merged into stdout; status -1 when it died from a signal.
inline Result shell(const std::string& command) {
  const std::string cmd = command + " 2>&1";
  Result r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  while (std::size_t n = fread(buf.data(), 1, buf.size(), p)) r.out.append(buf.data(), n);
  int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

// Runs `maic <args>` with stderr merged into stdout; returns its exit status.
inline Result maic(const std::string& args, const std::string& env = {}) {
  return shell(env + (env.empty() ? "" : " ") + std::string(MAIC_EXE) + " " + args);
}

inline std::string plugins_arg() {
  return std::string("--plugin-path ") + MAIC_TEST_PLUGIN_DIR;
}

// A fresh directory under the system temp dir, removed at the end of the test. While it exists,
// `maic run` caches into <dir>/out/.cache (MAIC_CACHE): the tests' runs share no cache with each
// other or with the user's (~/.cache/maic), so a test sees what its own runs left.
class ScratchDir {
 public:
  ScratchDir() {
    std::random_device rd;
    path_ = fs::temp_directory_path() /
            ("maic-test-" + std::to_string(rd()) + "-" + std::to_string(rd()));
    fs::create_directories(path_);
    setenv("MAIC_CACHE", (path_ / "out" / ".cache").c_str(), 1);
  }
  ~ScratchDir() {
    unsetenv("MAIC_CACHE");
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }
  fs::path write(const std::string& name, const std::string& text) const {
    fs::path p = path_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p;
  }

 private:
  fs::path path_;
};

}  // namespace maic::test
