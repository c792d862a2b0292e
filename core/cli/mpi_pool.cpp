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

namespace fs = std::filesystem;

namespace maic::mpi {

namespace {

constexpr int kTask = 1, kResult = 2, kStop = 3, kProgress = 4;
constexpr int kGroupTag = 5;  // MPI_Comm_create_group's: the groups at one time are disjoint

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

int self_communicator() {
  return static_cast<int>(MPI_Comm_c2f(MPI_COMM_SELF));
}

std::vector<int> Pool::take(int k) {
  std::unique_lock lock(idle_mu_);
  const std::uint64_t ticket = next_ticket_++;
  waiting_.push_back(ticket);
  idle_cv_.wait(lock,
                [&] { return waiting_.front() == ticket && static_cast<int>(idle_.size()) >= k; });
  waiting_.pop_front();
  std::vector<int> ranks(idle_.end() - k, idle_.end());  // the lowest k (idle_ is descending)
  idle_.resize(idle_.size() - static_cast<std::size_t>(k));
  std::sort(ranks.begin(), ranks.end());
  lock.unlock();
  idle_cv_.notify_all();  // the next request may be served now
  return ranks;
}

void Pool::give_back(const std::vector<int>& ranks) {
  {
    std::lock_guard lock(idle_mu_);
    idle_.insert(idle_.end(), ranks.begin(), ranks.end());
    std::sort(idle_.rbegin(), idle_.rend());
  }
  idle_cv_.notify_all();
}

// Every rank of the group replies (its error and warnings; the first rank its outputs too);
// polled, so that the other executor threads can send meanwhile. The first rank's progress lines
// reach task.on_progress. Returns the first rank's reply; a failure on another rank replaces
// its (empty) error.
std::string Pool::poll_replies(const std::vector<int>& group, const RemoteTask& task) {
  std::vector<std::string> replies(group.size());
  std::vector<bool> got(group.size(), false);
  std::size_t left = group.size();
  while (left > 0) {
    bool any = false;
    {
      std::lock_guard lock(mpi_);
      for (std::size_t g = 0; g < group.size(); ++g) {
        if (got[g]) continue;
        int flag = 0;
        MPI_Status st;
        MPI_Iprobe(group[g], kProgress, MPI_COMM_WORLD, &flag, &st);
        if (flag) {  // "fraction<TAB>message" from the instance
          const std::string line = receive(st);
          const auto tab = line.find('\t');
          if (task.on_progress && tab != std::string::npos)
            task.on_progress(std::atof(line.substr(0, tab).c_str()), line.substr(tab + 1));
          any = true;
          continue;
        }
        MPI_Iprobe(group[g], kResult, MPI_COMM_WORLD, &flag, &st);
        if (flag) {
          replies[g] = receive(st);
          got[g] = true;
          --left;
          any = true;
        }
      }
    }
    if (!any) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  for (std::size_t g = 1; g < group.size(); ++g) {
    bytes::Reader r(replies[g]);
    if (std::string error = r.str(); !error.empty()) {
      bytes::Reader first(replies[0]);
      if (first.str().empty()) {
        bytes::Writer w;
        w.str(error);
        w.strings({});
        return w.data();
      }
    }
  }
  return replies[0];
}

RemoteResult Pool::run(const Plan& plan, const RemoteTask& task) {
  const bool parallel = plan.nodes[task.node].ref.component->mpi_parallel;
  const std::vector<int> group = take(parallel ? std::max(1, task.ranks) : 1);
  bytes::Writer w;
  w.u64(task.node);
  w.u64(task.instance);
  w.u64(task.seed);
  w.u64(static_cast<std::uint64_t>(task.threads));
  w.u64(group.size());
  for (int r : group) w.u64(static_cast<std::uint64_t>(r));
  w.str(task.label);
  w.u64(task.inputs.size());
  for (const auto& [port, d] : task.inputs) {
    w.str(port);
    w.datum(*d);
  }
  {
    std::lock_guard lock(mpi_);
    for (int r : group) send(w.data(), r, kTask);
  }
  const std::string reply = poll_replies(group, task);
  give_back(group);
  RemoteResult out;
  out.rank = group.front();
  bytes::Reader r(reply);
  out.error = r.str();
  out.warnings = r.strings();
  if (out.error.empty()) out.outputs = r.datums();
  return out;
}

namespace {

// One instance as rank 0 sent it (Pool::run's message).
struct WorkerTask {
  std::size_t node = 0, instance = 0;
  std::uint64_t seed = 0;
  int threads = 1;
  std::vector<int> group;  // the world ranks that run it, ascending
  std::string label;
  h5::DatumMap held;
  std::map<std::string, const Datum*, std::less<>> inputs;  // into held
};

WorkerTask read_task(const std::string& msg) {
  WorkerTask t;
  bytes::Reader r(msg);
  t.node = static_cast<std::size_t>(r.u64());
  t.instance = static_cast<std::size_t>(r.u64());
  t.seed = r.u64();
  t.threads = static_cast<int>(r.u64());
  for (std::uint64_t k = 0, n = r.u64(); k < n; ++k) t.group.push_back(static_cast<int>(r.u64()));
  t.label = r.str();
  for (std::uint64_t k = 0, n = r.u64(); k < n; ++k) {
    std::string port = r.str();
    t.held.emplace(port, r.datum());
  }
  for (const auto& [port, d] : t.held) t.inputs[port] = &d;
  return t;
}

std::string encode(const InstanceOutcome& o, int rank, bool with_outputs) {
  bytes::Writer w;
  w.str(o.error.empty() ? o.error : o.error + " (on MPI rank " + std::to_string(rank) + ")");
  w.strings(with_outputs ? o.warnings : std::vector<std::string>{});
  if (o.error.empty())
    w.datums(with_outputs ? h5::DatumMap(o.outputs.begin(), o.outputs.end()) : h5::DatumMap{});
  return w.data();
}

// The first rank's progress, sent to rank 0 as the isolated children's pipe lines are (at most
// two a second). Called on this rank's one thread, inside the component's run.
class MpiProgressSink final : public ProgressSink {
 public:
  void report(const std::string&, double fraction, std::string_view message) override {
    const auto now = std::chrono::steady_clock::now();
    if (fraction < 1.0 && now - last_ < std::chrono::milliseconds(500)) return;
    last_ = now;
    send(std::to_string(fraction) + "\t" + std::string(message), 0, kProgress);
  }
  void warn(const std::string&, std::string_view) override {}  // they travel with the result

 private:
  std::chrono::steady_clock::time_point last_{};
};

// An MPI-parallel instance: the group's ranks make a communicator (MPI_Comm_create_group is
// collective over the group alone, so the other workers go on) and run it here, in this process.
std::string run_in_group(const Plan& plan, const WorkerTask& t, const fs::path& out_dir,
                         const std::atomic<bool>& cancel, int rank) {
  MPI_Group world = MPI_GROUP_NULL, group = MPI_GROUP_NULL;
  MPI_Comm comm = MPI_COMM_NULL;
  MPI_Comm_group(MPI_COMM_WORLD, &world);
  MPI_Group_incl(world, static_cast<int>(t.group.size()), t.group.data(), &group);
  MPI_Comm_create_group(MPI_COMM_WORLD, group, kGroupTag, &comm);
  const bool first = rank == t.group.front();
  MpiProgressSink sink;
  const PlanNode& node = plan.nodes[t.node];
  InstanceContext ctx(*node.ref.component, node.instances[t.instance], t.inputs, t.seed, t.threads,
                      plan.workflow.dir(), out_dir, t.label, first ? &sink : nullptr, &cancel);
  ctx.set_communicator(static_cast<int>(MPI_Comm_c2f(comm)));
  const InstanceOutcome o = run_instance(ctx);
  MPI_Comm_free(&comm);
  MPI_Group_free(&group);
  MPI_Group_free(&world);
  return encode(o, rank, first);
}

// Any other instance runs in a child process, so that a plugin that crashes (a memory error, an
// abort) loses that instance, not the rank and with it the whole MPI job.
std::string run_alone(const Plan& plan, WorkerTask& t, const fs::path& out_dir,
                      const std::atomic<bool>& cancel, int rank) {
  auto forward = [&](const std::string& line) { send(line, 0, kProgress); };
  std::string reply = run_isolated(
      [&](ProgressSink* sink) {
        const PlanNode& node = plan.nodes[t.node];
        InstanceContext ctx(*node.ref.component, node.instances[t.instance], std::move(t.inputs),
                            t.seed, t.threads, plan.workflow.dir(), out_dir, t.label, sink,
                            &cancel);
        return encode(run_instance(ctx), rank, true);
      },
      forward);
  if (!reply.empty()) return reply;
  InstanceOutcome lost;  // the child died: the instance is lost
  lost.error = "lost: the process running " + t.label + " on MPI rank " + std::to_string(rank) +
               " died (" + last_death_ + ")";
  bytes::Writer w;
  w.str(lost.error);
  w.strings({});
  return w.data();
}

}  // namespace

int worker_loop(const Plan& plan, const std::filesystem::path& out_dir,
                const std::atomic<bool>& cancel) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  for (;;) {
    MPI_Status st;
    MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &st);
    const std::string msg = receive(st);
    if (st.MPI_TAG == kStop) return 0;
    WorkerTask t = read_task(msg);
    std::string reply;
    if (t.node >= plan.nodes.size() || t.instance >= plan.nodes[t.node].instances.size()) {
      InstanceOutcome o;
      o.error = "rank 0 sent an instance this rank's plan does not have";
      reply = encode(o, rank, true);
    } else if (plan.nodes[t.node].ref.component->mpi_parallel) {
      reply = run_in_group(plan, t, out_dir, cancel, rank);
    } else {
      reply = run_alone(plan, t, out_dir, cancel, rank);
    }
    send(reply, 0, kResult);
  }
}

}  // namespace maic::mpi
