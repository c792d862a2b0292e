#include "report_command.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <set>
#include <string_view>
#include <thread>

#include "maic/errors.hpp"
#include "seal.hpp"

extern char** environ;

namespace fs = std::filesystem;

namespace maic::cli {

namespace {

// The modules the report program imports, each with the Debian package that provides it.
struct Module {
  const char* name;
  const char* debian_package;
};
constexpr Module kModules[] = {
    {"numpy", "python3-numpy"}, {"matplotlib", "python3-matplotlib"}, {"h5py", "python3-h5py"}};

// Prints the modules it cannot import, space-separated, and exits 3 if there are any.
constexpr const char* kProbe =
    "import sys\n"
    "m = []\n"
    "for n in sys.argv[1:]:\n"
    "    try:\n"
    "        __import__(n)\n"
    "    except Exception:\n"
    "        m.append(n)\n"
    "print(' '.join(m))\n"
    "sys.exit(3 if m else 0)\n";

fs::path exe_dir() {
  std::error_code ec;
  fs::path exe = fs::canonical("/proc/self/exe", ec);
  return ec ? fs::path{} : exe.parent_path();
}

struct ChildResult {
  bool started = false;
  std::string spawn_error;  // why it did not start
  int status = 0;           // waitpid status, when started
  std::string out;          // its stdout, when captured
};

// Runs argv (argv[0] searched on PATH when it has no '/'). With `capture`, stdout is collected
// and stderr discarded; otherwise the child shares maic's terminal. A cancel request (Ctrl-C or
// SIGTERM to maic) is passed on as SIGINT. `env`: the child's environment (null: this one's).
ChildResult run_child(const std::vector<std::string>& argv, bool capture,
                      const std::atomic<bool>& cancel,
                      const std::vector<std::string>* env = nullptr) {
  ChildResult r;
  std::vector<char*> args, envp;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  if (env)
    for (const auto& e : *env) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);

  int pipe_fd[2] = {-1, -1};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (capture) {
    if (pipe(pipe_fd) != 0) {
      r.spawn_error = std::strerror(errno);
      posix_spawn_file_actions_destroy(&actions);
      return r;
    }
    posix_spawn_file_actions_addclose(&actions, pipe_fd[0]);
    posix_spawn_file_actions_adddup2(&actions, pipe_fd[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, pipe_fd[1]);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  }
  pid_t pid = 0;
  const int err =
      posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), env ? envp.data() : environ);
  posix_spawn_file_actions_destroy(&actions);
  if (capture) close(pipe_fd[1]);
  if (err != 0) {
    if (capture) close(pipe_fd[0]);
    r.spawn_error = std::strerror(err);
    return r;
  }
  r.started = true;
  if (capture) {
    char buf[4096];
    for (ssize_t n; (n = read(pipe_fd[0], buf, sizeof buf)) != 0;) {
      if (n < 0) {
        if (errno == EINTR) continue;
        break;
      }
      r.out.append(buf, static_cast<std::size_t>(n));
    }
    close(pipe_fd[0]);
  }
  // Polled rather than blocking: maic's signal handler restarts waitpid, so a blocking wait
  // would never see the cancel flag. A Ctrl-C at the terminal reaches the child itself; the
  // grace period keeps a second SIGINT from cutting its clean-up short.
  using clock = std::chrono::steady_clock;
  std::optional<clock::time_point> cancelled_at;
  bool forwarded = false;
  for (;;) {
    const pid_t w = waitpid(pid, &r.status, WNOHANG);
    if (w == pid) break;
    if (w < 0 && errno != EINTR) {
      r.status = -1;
      break;
    }
    if (cancel.load() && !cancelled_at) cancelled_at = clock::now();
    if (cancelled_at && !forwarded && clock::now() - *cancelled_at > std::chrono::seconds(1)) {
      kill(pid, SIGINT);
      forwarded = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return r;
}

// The file `name` resolves to on PATH (for messages and to skip duplicates), or empty.
fs::path on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (!path) return {};
  std::string all(path);
  for (std::size_t start = 0; start <= all.size();) {
    std::size_t end = all.find(':', start);
    if (end == std::string::npos) end = all.size();
    fs::path candidate =
        fs::path(all.substr(start, end - start).empty() ? "." : all.substr(start, end - start)) /
        name;
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
    start = end + 1;
  }
  return {};
}

struct PythonChoice {
  std::string interpreter;  // empty when none is usable
  std::string problems;     // one line per rejected interpreter
  std::set<std::string> missing_packages;
  bool any_found = false;
};

// The interpreter to run the report with: the one asked for (--python, then MAIC_PYTHON), or
// else the first of python3 on PATH and Debian's /usr/bin/python3 that imports every module.
// Both are tried because a python3 earlier on PATH (pyenv, a venv) often lacks Debian's modules.
PythonChoice choose_python(const std::string& requested, const std::atomic<bool>& cancel) {
  std::vector<std::string> candidates;
  std::string asked = requested;
  if (asked.empty() && std::getenv("MAIC_PYTHON") && *std::getenv("MAIC_PYTHON"))
    asked = std::getenv("MAIC_PYTHON");
  if (!asked.empty()) {
    candidates.push_back(asked);
  } else {
    std::set<fs::path> seen;
    for (const fs::path& p : {on_path("python3"), fs::path("/usr/bin/python3")}) {
      std::error_code ec;
      if (p.empty() || access(p.c_str(), X_OK) != 0) continue;
      fs::path canonical = fs::canonical(p, ec);
      if (!seen.insert(ec ? p : canonical).second) continue;
      candidates.push_back(p.string());
    }
  }
  PythonChoice choice;
  for (const auto& py : candidates) {
    std::vector<std::string> argv = {py, "-c", kProbe};
    for (const auto& m : kModules) argv.emplace_back(m.name);
    ChildResult r = run_child(argv, true, cancel);
    if (!r.started) {
      choice.problems += fmt::format("  {}: cannot run it ({})\n", py, r.spawn_error);
      continue;
    }
    choice.any_found = true;
    if (WIFEXITED(r.status) && WEXITSTATUS(r.status) == 0) {
      choice.interpreter = py;
      return choice;
    }
    std::string missing = r.out.substr(0, r.out.find('\n'));
    if (WIFEXITED(r.status) && WEXITSTATUS(r.status) == 3 && !missing.empty()) {
      choice.problems += fmt::format("  {}: cannot import {}\n", py, missing);
      for (const auto& m : kModules)
        if ((" " + missing + " ").find(std::string(" ") + m.name + " ") != std::string::npos)
          choice.missing_packages.insert(m.debian_package);
    } else {
      choice.problems += fmt::format("  {}: does not run Python code (is it Python 3?)\n", py);
    }
  }
  return choice;
}

// The Python module of this maic's own build (python/, docs/python.md), through which the report
// reads results.h5 with the core's reader: the build tree's for a maic run from its build tree,
// else <libdir>/maic/python beside the running binary. Empty when the build has none (the report
// then reads the file with h5py).
fs::path python_module_dir() {
  const fs::path bin = exe_dir();
  std::error_code ec;
  if (bin.empty()) return {};
  std::vector<fs::path> dirs;
  if (fs::equivalent(bin, MAIC_BUILD_BIN_DIR, ec))
    dirs.push_back(fs::path(MAIC_BUILD_BIN_DIR) / "python");
  dirs.push_back((bin / MAIC_INSTALL_PYTHON_SUBDIR).lexically_normal());
  for (const fs::path& d : dirs)
    if (fs::is_regular_file(d / "maic" / "__init__.py", ec)) return d;
  return {};
}

// This process's environment with `dir` (if any) first on PYTHONPATH.
std::vector<std::string> report_environment(const fs::path& dir) {
  std::vector<std::string> env;
  std::string old;
  for (char** e = environ; *e; ++e) {
    const std::string_view v(*e);
    if (v.starts_with("PYTHONPATH="))
      old = v.substr(std::string_view("PYTHONPATH=").size());
    else
      env.emplace_back(v);
  }
  const std::string first = dir.empty() ? std::string() : dir.string();
  const std::string path = first.empty() || old.empty() ? first + old : first + ":" + old;
  if (!path.empty()) env.push_back("PYTHONPATH=" + path);
  return env;
}

}  // namespace

std::vector<fs::path> report_program_candidates() {
  std::vector<fs::path> out;
  const fs::path bin = exe_dir();
  std::error_code ec;
  // A maic run from its build tree uses the source tree's program, so edits take effect
  // without a rebuild; an installed maic never looks into the tree it was built from.
  if (!bin.empty() && fs::equivalent(bin, MAIC_BUILD_BIN_DIR, ec))
    out.push_back(fs::path(MAIC_SOURCE_DIR) / "report" / "maic_report.py");
  if (!bin.empty())
    out.push_back((bin / MAIC_INSTALL_REPORT_SUBDIR / "maic_report.py").lexically_normal());
  return out;
}

int cmd_report(const ReportOptions& opts, const std::atomic<bool>& cancel) {
  std::error_code ec;
  const fs::path dir(opts.dir);
  if (!fs::is_directory(dir, ec)) {
    fmt::print(stderr,
               "error: no such directory '{}' (give the output directory of `maic run FILE -o "
               "DIR`)\n",
               opts.dir);
    return 2;
  }
  if (!fs::is_regular_file(dir / "results.h5", ec)) {
    fmt::print(stderr, "error: '{}' not found: write it with `maic run FILE -o {}`\n",
               (dir / "results.h5").string(), opts.dir);
    return 2;
  }
  try {  // a damaged file is refused here, before h5py parses it
    h5::verify_sealed(dir / "results.h5");
  } catch (const Error& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 2;
  }

  fs::path program;
  std::string looked;
  for (const auto& p : report_program_candidates()) {
    if (fs::is_regular_file(p, ec)) {
      program = p;
      break;
    }
    looked += (looked.empty() ? "" : ", ") + p.string();
  }
  if (program.empty()) {
    fmt::print(stderr,
               "error: the report program maic_report.py is not installed with this maic "
               "(looked for {})\n",
               looked.empty() ? std::string("it next to the maic binary") : looked);
    return 1;
  }

  PythonChoice py = choose_python(opts.python, cancel);
  if (cancel.load()) return 130;
  if (py.interpreter.empty()) {
    std::string packages = "python3-matplotlib python3-h5py";
    if (!py.missing_packages.empty()) {
      packages.clear();
      for (const auto& p : py.missing_packages) packages += (packages.empty() ? "" : " ") + p;
    }
    if (!py.any_found) packages = "python3 " + packages;
    fmt::print(stderr,
               "error: maic report needs Python 3 with numpy, matplotlib and h5py{}\n{}"
               "On Debian: apt-get install {} (or point --python or MAIC_PYTHON at a Python 3 "
               "that has them)\n",
               py.problems.empty() ? "; found no python3 on PATH or at /usr/bin/python3" : ":",
               py.problems, packages);
    return 1;
  }

  // -B: no __pycache__ written into the source tree or the install prefix.
  std::vector<std::string> argv = {py.interpreter, "-B", program.string(), opts.dir};
  if (!opts.output.empty()) {
    argv.emplace_back("-o");
    argv.push_back(opts.output);
  }
  const std::vector<std::string> env = report_environment(python_module_dir());
  ChildResult r = run_child(argv, false, cancel, &env);
  if (!r.started) {
    fmt::print(stderr, "error: cannot run {}: {}\n", py.interpreter, r.spawn_error);
    return 1;
  }
  if (WIFSIGNALED(r.status)) {
    if (WTERMSIG(r.status) == SIGINT || cancel.load()) return 130;
    fmt::print(stderr, "error: the report program was killed by signal {}\n", WTERMSIG(r.status));
    return 1;
  }
  if (!WIFEXITED(r.status)) return 1;
  const int code = WEXITSTATUS(r.status);
  if (cancel.load()) return 130;
  return code == 0 ? 0 : code == 2 ? 2 : 1;
}

}  // namespace maic::cli
