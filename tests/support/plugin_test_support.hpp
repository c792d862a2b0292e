// For the test_plugin_*.cpp files of any plugin: open a module as it ships (dlopen, as `maic`
// does) to run its components through maic::invoke, a temporary directory per test, and the
// built `maic` on workflow files. MAIC_EXE is defined by maic_plugin_test_suites().
#pragma once

#include <dlfcn.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <stdexcept>
#include <string>

#include "maic/invoke.hpp"

namespace maic_test {

namespace fs = std::filesystem;

// The library of the module at `path`. Never closed: the components' std::function objects live
// in the module.
// A file's whole text.
inline std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

// Replaces the one occurrence of `from` in a workflow's text (the test fails if it is not
// exactly one, so that a reduced copy of a shipped workflow cannot silently stop reducing).
inline void replace_once(std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << "workflow no longer contains: " << from;
  ASSERT_EQ(text.find(from, at + 1), std::string::npos) << "more than one: " << from;
  text.replace(at, from.size(), to);
}

inline const maic::Library& load_library(const char* path) {
  void* handle = dlopen(path, RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw std::runtime_error(dlerror());
  auto entry =
      reinterpret_cast<const maic_plugin_header* (*)()>(dlsym(handle, MAIC_PLUGIN_ENTRY_NAME));
  if (!entry) throw std::runtime_error(std::string("no " MAIC_PLUGIN_ENTRY_NAME " in ") + path);
  const maic_plugin_header* header = entry();
  if (header->abi_version != MAIC_ABI_VERSION) throw std::runtime_error("ABI mismatch");
  return *header->library();
}

inline const maic::Component& find_component(const maic::Library& lib, std::string_view name) {
  for (const auto& c : lib.components)
    if (c.name == name) return c;
  throw std::runtime_error("no component " + std::string(name));
}

// what() of the maic::Error that f throws, or "no error".
inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const maic::Error& e) {
    return e.what();
  }
  return "no error";
}

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// A fresh directory per test, removed afterwards.
class TempDir {
 public:
  explicit TempDir(const std::string& prefix) {
    path_ = fs::temp_directory_path() /
            (prefix + "_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }
  fs::path write(const std::string& name, const std::string& text) const {
    const fs::path p = path_ / name;
    std::ofstream(p) << text;
    return p;
  }

 private:
  fs::path path_;
};

struct MaicRun {
  int status = -1;
  std::string output;  // stdout and stderr
};

// Runs `maic ARGS` (a shell command line) in `dir`, caching into dir/.cache unless the test set
// MAIC_CACHE itself (not the user's ~/.cache/maic: a test sees only what its own runs left).
inline MaicRun run_maic(const std::string& args, const fs::path& dir) {
  const std::string cmd = "cd '" + dir.string() + "' && MAIC_CACHE=\"${MAIC_CACHE:-" +
                          (dir / ".cache").string() + "}\" '" MAIC_EXE "' " + args + " 2>&1";
  MaicRun r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf;
  while (std::fgets(buf.data(), static_cast<int>(buf.size()), pipe)) r.output += buf.data();
  const int rc = pclose(pipe);
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  return r;
}

}  // namespace maic_test
