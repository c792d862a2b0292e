// End-to-end runs of the maic command on test plugins when something goes wrong: a failing node
// stops only its descendants, outputs that break their declaration fail it, an interrupt keeps
// what finished, a busy or unwritable output folder is refused before anything runs, a dead
// run's temporaries are removed, a full disk and refused worker threads end cleanly.
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <string>
#include <thread>

#include "hdf5_store.hpp"
#include "support.hpp"

namespace maic::test {

TEST(Run, AFailedNodeStopsOnlyItsDescendants) {
  ScratchDir d;
  auto wf = d.write("fail.yaml", R"(maic: 1
nodes:
  bad:
    plugin: testkit.fail
    params: {message: "the detector melted"}
  after_bad:
    plugin: testkit.fail
    params: {fail: false}
    inputs: {in: bad.out}
  fine:
    plugin: testkit.source
)");
  Result r =
      maic("run " + wf.string() + " -o " + (d.path() / "out").string() + " " + plugins_arg());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("'bad' (testkit.fail): the detector melted"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("after_bad"), std::string::npos);
  const fs::path res = d.path() / "out" / "results.h5";
  ASSERT_TRUE(fs::exists(res));
  EXPECT_EQ(h5::read_node(res, "fine").count("samples"), 1u);
  EXPECT_THROW(h5::read_node(res, "after_bad"), Error);
}

TEST(Run, OutputsThatBreakTheirDeclarationFailTheNode) {
  ScratchDir d;
  for (std::string how : {"missing", "non_si", "schema"}) {
    auto wf = d.write(
        "bad.yaml",
        "maic: 1\nnodes:\n  b:\n    plugin: testkit.bad_output\n    params: {how: " + how + "}\n");
    Result r =
        maic("run " + wf.string() + " -o " + (d.path() / how).string() + " " + plugins_arg());
    EXPECT_EQ(r.status, 1) << r.out;
    const char* want = how == "missing"  ? "did not set its output 'samples'"
                       : how == "non_si" ? "unit 'mm' is not SI"
                                         : "missing column 'x' [m]";
    EXPECT_NE(r.out.find(want), std::string::npos) << r.out;
  }
}

TEST(Run, InterruptKeepsFinishedNodes) {
  ScratchDir d;
  auto wf = d.write("slow.yaml", R"(maic: 1
nodes:
  quick:
    plugin: testkit.source
  slow:
    plugin: testkit.slow
    params: {steps: 400, pause: 25 ms}
)");
  const fs::path out = d.path() / "out";
  std::string cmd = std::string(MAIC_EXE) + " run " + wf.string() + " -o " + out.string() +
                    " -j 2 " + plugins_arg() + " > " + (d.path() / "log").string() +
                    " 2>&1 & echo $!";
  FILE* p = popen(cmd.c_str(), "r");
  int pid = 0;
  ASSERT_EQ(fscanf(p, "%d", &pid), 1);
  pclose(p);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  kill(pid, SIGINT);
  for (int i = 0; i < 100 && kill(pid, 0) == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const std::string log = slurp(d.path() / "log");
  EXPECT_NE(log.find("interrupted"), std::string::npos) << log;
  ASSERT_TRUE(fs::exists(out / "results.h5")) << log;
  EXPECT_EQ(h5::read_node(out / "results.h5", "quick").count("samples"), 1u);
  EXPECT_THROW(h5::read_node(out / "results.h5", "slow"), Error);
}

// Issue 16: `validate` ignored the first SIGTERM (the graceful handler of a run only sets a
// flag that nothing read while validating). Before a run starts an interrupt ends the process at
// once with 130; `run` on a workflow still being validated writes no output directory.
TEST(Run, AnInterruptDuringValidationEndsItAtOnce) {
  ScratchDir d;
  auto wf = d.write("v.yaml", R"(maic: 1
nodes:
  slow:
    plugin: testkit.slow
    params: {validate_pause: 30 s}
)");
  for (const char* sub : {"validate", "run"}) {
    SCOPED_TRACE(sub);
    const fs::path out = d.path() / (std::string("out-") + sub);
    const std::string cmd = std::string("exec ") + MAIC_EXE + " " + sub + " " + wf.string() +
                            (std::string(sub) == "run" ? " -o " + out.string() : "") + " " +
                            plugins_arg() + " > " + (d.path() / "log").string() + " 2>&1";
    const auto start = std::chrono::steady_clock::now();
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(700));
    kill(pid, SIGTERM);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ASSERT_TRUE(WIFEXITED(status)) << slurp(d.path() / "log");
    EXPECT_EQ(WEXITSTATUS(status), 130) << slurp(d.path() / "log");
    EXPECT_LT(seconds, 10.0);
    EXPECT_NE(slurp(d.path() / "log").find("interrupted; nothing was run"), std::string::npos);
    EXPECT_FALSE(fs::exists(out));
  }
}

// Issue 16 item 12: kill -9 while results.h5 was written left results.h5.tmp-<pid> forever. The
// next run into the folder removes the temporaries of processes that no longer exist, and
// leaves a live writer's alone.
TEST(Run, StaleTemporariesOfDeadRunsAreRemoved) {
  ScratchDir d;
  auto wf = d.write("q.yaml", "maic: 1\nnodes:\n  src: {plugin: testkit.source}\n");
  const fs::path out = d.path() / "out";
  fs::create_directories(out);
  const fs::path dead =
      out / "results.h5.tmp-4194303";  // the largest pid Linux can give: never this test's
  const fs::path live = out / ("results.h5.tmp-" + std::to_string(getpid()));
  d.write("out/" + dead.filename().string(), "partial");
  d.write("out/" + live.filename().string(), "partial");
  ASSERT_EQ(maic("run " + wf.string() + " -o " + out.string() + " -q " + plugins_arg()).status, 0);
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fs::exists(out / "results.h5"));
}

// Issue 16 item 13: two runs into one output folder both exited 0 and one results.h5 was lost.
// The second is refused while the first runs (naming its pid), and runs once the first is done.
TEST(Run, ASecondRunIntoABusyOutputFolderIsRefused) {
  ScratchDir d;
  auto slow = d.write("slow.yaml", R"(maic: 1
nodes:
  slow:
    plugin: testkit.slow
    params: {steps: 30, pause: 50 ms}
)");
  auto quick = d.write("quick.yaml", "maic: 1\nnodes:\n  src: {plugin: testkit.source}\n");
  const fs::path out = d.path() / "out";
  const std::string cmd = std::string(MAIC_EXE) + " run " + slow.string() + " -o " + out.string() +
                          " -q " + plugins_arg() + " > /dev/null 2>&1 & echo $!";
  FILE* p = popen(cmd.c_str(), "r");
  int pid = 0;
  ASSERT_EQ(fscanf(p, "%d", &pid), 1);
  pclose(p);
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  const Result busy = maic("run " + quick.string() + " -o " + out.string() + " " + plugins_arg());
  EXPECT_EQ(busy.status, 2) << busy.out;
  EXPECT_NE(busy.out.find("is in use by another maic run (pid " + std::to_string(pid) + ")"),
            std::string::npos)
      << busy.out;
  for (int i = 0; i < 200 && kill(pid, 0) == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(maic("run " + quick.string() + " -o " + out.string() + " -q " + plugins_arg()).status,
            0);
}

// Issue 16 item 7: an output folder that cannot be written was found only after the whole DAG
// had run. Now it is refused before anything runs (exit 2): here a path through a regular
// file, which root cannot create either, and an impossible cache folder.
TEST(Run, AnUnwritableOutputOrCacheFolderIsRefusedBeforeAnythingRuns) {
  ScratchDir d;
  auto wf = d.write("s.yaml", R"(maic: 1
nodes:
  slow:
    plugin: testkit.slow
    params: {steps: 100, pause: 50 ms}
)");
  const fs::path file = d.write("a_file", "x");
  for (const std::string& args :
       {" -o " + (file / "out").string(),
        " -o " + (d.path() / "ok").string() + " --cache " + (file / "cache").string()}) {
    const auto start = std::chrono::steady_clock::now();
    const Result r = maic("run " + wf.string() + args + " " + plugins_arg());
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_NE(r.out.find("cannot create the folder"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("nothing was run"), std::string::npos) << r.out;
    // an unwritable cache says how to move or skip it; an unwritable output folder does not
    EXPECT_EQ(r.out.find("--no-cache") != std::string::npos,
              args.find("--cache") != std::string::npos)
        << r.out;
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
              3.0);  // the 5 s node never started
  }
}

// Issue 16 item 6: on a full disk a failed HDF5 close printed an error and maic then died in
// HDF5's exit handler (SIGSEGV, exit 139), also when only a cache entry failed. The disk is
// filled here by a file-size limit (ulimit -f, with SIGXFSZ ignored: writes fail with EFBIG as
// they would with ENOSPC). Now: exit 1 with the system's reason, no results.h5 and no
// temporary left, a cache entry that did not fit is a counted warning, the entries that did
// fit are kept and reused by the next run.
TEST(Run, AFullDiskIsAnErrorNotACrashAndKeepsWhatFits) {
  ScratchDir d;
  auto wf = d.write("wf.yaml", R"(maic: 1
nodes:
  small: {plugin: testkit.source, params: {rows: 3}}
  big: {plugin: testkit.source, params: {rows: 200000}}
)");
  const fs::path out = d.path() / "out";
  const std::string cmd = "bash -c \"trap '' XFSZ; ulimit -f 200; exec " + std::string(MAIC_EXE) +
                          " run " + wf.string() + " -o " + out.string() + " -j 1 " + plugins_arg() +
                          "\"";
  const Result r = shell(cmd);
  ASSERT_NE(r.status, -1) << "maic died from a signal\n" << r.out;
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("cannot write results file"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("File too large"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("[big] warning: its outputs were not stored in the cache"),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(out / "results.h5"));
  for (const auto& e : fs::recursive_directory_iterator(out))
    EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
  // with room again, the small node comes from the cache the full disk left
  const auto again = maic("run " + wf.string() + " -o " + out.string() + " -j 1 " + plugins_arg());
  ASSERT_EQ(again.status, 0) << again.out;
  EXPECT_NE(again.out.find("[small] reused"), std::string::npos) << again.out;
  EXPECT_TRUE(fs::exists(out / "results.h5"));
}

// Issue 16 item 11: `-j 1000` under a memory cap ended in "terminate called" (exit 134). When
// the system refuses a worker thread the run now goes on with the workers it has, says so, and
// gives the same results; with none at all it fails with a message (exit 1). The refusal is made
// real by RLIMIT_NPROC, which counts threads but does not bind root: the run is started as the
// user nobody with `ulimit -u`.
TEST(Run, RefusedWorkerThreadsDegradeOrFailCleanly) {
  if (::geteuid() != 0 || std::system("id nobody > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "needs root and the user nobody to set a thread limit that binds";
  ScratchDir d;
  fs::permissions(d.path(), fs::perms::all);
  auto wf = d.write("wf.yaml", R"(maic: 1
nodes:
  a: {plugin: testkit.slow, params: {steps: 5, pause: 20 ms}}
  b: {plugin: testkit.slow, params: {steps: 5, pause: 20 ms}}
  c: {plugin: testkit.slow, params: {steps: 5, pause: 20 ms}}
)");
  auto run_as_nobody = [&](int nproc, const std::string& out) {
    const std::string cmd = "su nobody -s /bin/bash -c \"ulimit -u " + std::to_string(nproc) +
                            "; exec " + std::string(MAIC_EXE) + " run " + wf.string() + " -o " +
                            (d.path() / out).string() + " -j 8 " + plugins_arg() + "\"";
    return shell(cmd);
  };
  // the main thread and one worker: the second worker is refused
  const Result some = run_as_nobody(2, "some");
  EXPECT_EQ(some.status, 0) << some.out;
  EXPECT_NE(some.out.find("note: the system refused worker threads: 1 node instances at a time "
                          "instead of 8"),
            std::string::npos)
      << some.out;
  const Result all =
      maic("run " + wf.string() + " -o " + (d.path() / "all").string() + " -j 8 " + plugins_arg());
  ASSERT_EQ(all.status, 0) << all.out;
  for (const char* node : {"a", "b", "c"})
    EXPECT_EQ(h5::read_node(d.path() / "some" / "results.h5", node),
              h5::read_node(d.path() / "all" / "results.h5", node))
        << node;
  // no worker at all
  const Result none = run_as_nobody(1, "none");
  EXPECT_EQ(none.status, 1) << none.out;
  EXPECT_NE(none.out.find("error: cannot start a worker thread (the system refused it)"),
            std::string::npos)
      << none.out;
  EXPECT_EQ(none.out.find("terminate called"), std::string::npos) << none.out;
}

}  // namespace maic::test
