#include "mpi_pool.hpp"

#include <mpi.h>

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <thread>

#include "context.hpp"
#include "datum_bytes.hpp"
#include "maic/errors.hpp"

namespace maic::mpi {

namespace {

constexpr int kTask = 1, kResult = 2, kStop = 3, kProgress = 4;

bool launched_by_mpirun() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"})
    if (std::getenv(v)) return true;
  return false;
}

void send(const std::string& bytes, int to, int tag) {
  if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw Error("a node instance's data exceed 2 GB, more than one MPI message carries");
  MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD);
}

std::string receive(const MPI_Status& st) {
  int n = 0;
  MPI_Get_count(&st, MPI_BYTE, &n);
  std::string bytes(static_cast<std::size_t>(n), '\0');
  MPI_Recv(bytes.data(), n, MPI_BYTE, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return bytes;
}

std::string last_death_;  // how the last isolated child ended, when it did not exit cleanly

// The child's progress reports, as lines "fraction<TAB>message" on a pipe to its parent (at most
// two a second: the user sees them through rank 0's own throttled progress lines).
class PipeSink final : public ProgressSink {
 public:
  explicit PipeSink(int fd) : fd_(fd) {}
  void report(const std::string&, double fraction, std::string_view message) override {
    const auto now = std::chrono::steady_clock::now();
    if (fraction < 1.0 && now - last_ < std::chrono::milliseconds(500)) return;
    last_ = now;
    std::string line = std::to_string(fraction) + "\t" + std::string(message);
    for (char& c : line)
      if (c == '\n') c = ' ';
    line += '\n';
    if (write(fd_, line.data(), line.size()) < 0) return;  // a lost progress line is harmless
  }
  void warn(const std::string&, std::string_view) override {}  // warnings travel with the result

 private:
  int fd_;
  std::chrono::steady_clock::time_point last_{};
};

// Runs f in a forked child and returns the bytes it produced, or "" when the child died
// (last_death_ says how). f gets the child's progress sink; each line it reports reaches
// on_progress here. The child never calls MPI and leaves with _exit.
std::string run_isolated(const std::function<std::string(ProgressSink*)>& f,
                         const std::function<void(const std::string&)>& on_progress) {
  int fds[2], pfds[2];
  if (pipe(fds) != 0) return f(nullptr);  // no pipe: run here, unprotected
  if (pipe(pfds) != 0) {
    close(fds[0]);
    close(fds[1]);
    return f(nullptr);
  }
  const pid_t pid = fork();
  if (pid < 0) {
    for (int fd : {fds[0], fds[1], pfds[0], pfds[1]}) close(fd);
    return f(nullptr);
  }
  if (pid == 0) {
    close(fds[0]);
    close(pfds[0]);
    PipeSink sink(pfds[1]);
    const std::string out = f(&sink);
    close(pfds[1]);
    std::size_t done = 0;
    while (done < out.size()) {
      const ssize_t k = write(fds[1], out.data() + done, out.size() - done);
      if (k <= 0) _exit(3);
      done += static_cast<std::size_t>(k);
    }
    close(fds[1]);
    _exit(0);
  }
  close(fds[1]);
  close(pfds[1]);
  std::string out, partial;
  char buf[1 << 16];
  bool result_open = true, progress_open = true;
  while (result_open) {
    pollfd p[2] = {{fds[0], POLLIN, 0}, {pfds[0], POLLIN, 0}};
    if (poll(p, progress_open ? 2 : 1, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    if (progress_open && (p[1].revents & (POLLIN | POLLHUP))) {
      const ssize_t k = read(pfds[0], buf, sizeof buf);
      if (k <= 0) {
        progress_open = false;
      } else {
        partial.append(buf, static_cast<std::size_t>(k));
        for (std::size_t nl; (nl = partial.find('\n')) != std::string::npos;) {
          on_progress(partial.substr(0, nl));
          partial.erase(0, nl + 1);
        }
      }
    }
    if (p[0].revents & (POLLIN | POLLHUP)) {
      const ssize_t k = read(fds[0], buf, sizeof buf);
      if (k < 0 && errno == EINTR) continue;
      if (k <= 0)
        result_open = false;
      else
        out.append(buf, static_cast<std::size_t>(k));
    }
  }
  close(fds[0]);
  close(pfds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFSIGNALED(status)) {
    last_death_ = std::string("signal ") + std::to_string(WTERMSIG(status)) + ": " +
                  strsignal(WTERMSIG(status));
    return {};
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    last_death_ = "exit status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1);
    return {};
  }
  return out;
}

}  // namespace

Session::Session(int& argc, char**& argv) {
  if (!launched_by_mpirun()) return;
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_SERIALIZED, &provided);
  initialised_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Session::~Session() {
  if (initialised_) MPI_Finalize();
}

Pool::Pool(int size) : size_(size) {
  for (int r = size - 1; r >= 1; --r) idle_.push_back(r);
}

Pool::~Pool() {
  std::lock_guard lock(mpi_);
  for (int r = 1; r < size_; ++r) MPI_Send(nullptr, 0, MPI_BYTE, r, kStop, MPI_COMM_WORLD);
}

RemoteResult Pool::run(const Plan& plan, const RemoteTask& task) {
  (void)plan;
  int rank = 0;
  {
    std::unique_lock lock(idle_mu_);
    idle_cv_.wait(lock, [&] { return !idle_.empty(); });
    rank = idle_.back();  // the lowest idle rank (the list is kept descending)
    idle_.pop_back();
  }
  bytes::Writer w;
  w.u64(task.node);
  w.u64(task.instance);
  w.u64(task.seed);
  w.u64(static_cast<std::uint64_t>(task.threads));
  w.str(task.label);
  w.u64(task.inputs.size());
  for (const auto& [port, d] : task.inputs) {
    w.str(port);
    w.datum(*d);
  }
  {
    std::lock_guard lock(mpi_);
    send(w.data(), rank, kTask);
  }
  // Poll for the reply, so that the other executor threads can send meanwhile.
  std::string reply;
  for (;;) {
    {
      std::lock_guard lock(mpi_);
      int flag = 0;
      MPI_Status st;
      MPI_Iprobe(rank, kProgress, MPI_COMM_WORLD, &flag, &st);
      if (flag) {  // "fraction<TAB>message" from the instance
        const std::string line = receive(st);
        const auto tab = line.find('\t');
        if (task.on_progress && tab != std::string::npos)
          task.on_progress(std::atof(line.substr(0, tab).c_str()), line.substr(tab + 1));
        continue;
      }
      MPI_Iprobe(rank, kResult, MPI_COMM_WORLD, &flag, &st);
      if (flag) {
        reply = receive(st);
        break;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  {
    std::lock_guard lock(idle_mu_);
    idle_.push_back(rank);
    std::sort(idle_.rbegin(), idle_.rend());
  }
  idle_cv_.notify_one();
  RemoteResult out;
  out.rank = rank;
  bytes::Reader r(reply);
  out.error = r.str();
  out.warnings = r.strings();
  if (out.error.empty()) out.outputs = r.datums();
  return out;
}

int worker_loop(const Plan& plan, const std::filesystem::path& out_dir,
                const std::atomic<bool>& cancel) {
  for (;;) {
    MPI_Status st;
    MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &st);
    const std::string msg = receive(st);
    if (st.MPI_TAG == kStop) return 0;
    bytes::Reader r(msg);
    const auto node_index = static_cast<std::size_t>(r.u64());
    const auto instance = static_cast<std::size_t>(r.u64());
    const std::uint64_t seed = r.u64();
    const int threads = static_cast<int>(r.u64());
    const std::string label = r.str();
    h5::DatumMap held;
    std::map<std::string, const Datum*, std::less<>> inputs;
    for (std::uint64_t k = 0, n = r.u64(); k < n; ++k) {
      std::string port = r.str();
      held.emplace(port, r.datum());
    }
    for (const auto& [port, d] : held) inputs[port] = &d;
    // The instance runs in a child process, so that a plugin that crashes (a memory error, an
    // abort) loses that instance, not the rank and with it the whole MPI job.
    const PlanNode* node = node_index < plan.nodes.size() ? &plan.nodes[node_index] : nullptr;
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    auto forward = [&](const std::string& line) { send(line, 0, kProgress); };
    std::string reply = run_isolated(
        [&](ProgressSink* sink) {
          InstanceOutcome o;
          if (!node || instance >= node->instances.size()) {
            o.error = "rank 0 sent an instance this rank's plan does not have";
          } else {
            InstanceContext ctx(*node->ref.component, node->instances[instance], std::move(inputs),
                                seed, threads, plan.workflow.dir(), out_dir, label, sink, &cancel);
            o = run_instance(ctx);
          }
          bytes::Writer w;
          w.str(o.error.empty() ? o.error
                                : o.error + " (on MPI rank " + std::to_string(rank) + ")");
          w.strings(o.warnings);
          if (o.error.empty()) w.datums(h5::DatumMap(o.outputs.begin(), o.outputs.end()));
          return w.data();
        },
        forward);
    if (reply.empty()) {  // the child died: the instance is lost
      bytes::Writer w;
      w.str("lost: the process running " + label + " on MPI rank " + std::to_string(rank) +
            " died (" + last_death_ + ")");
      w.strings({});
      reply = w.data();
    }
    send(reply, 0, kResult);
  }
}

}  // namespace maic::mpi
