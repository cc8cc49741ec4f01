#include "batch/workers.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "batch/batch_json.hpp"
#include "grasp/common/errors.hpp"
#include "grasp/common/timing.hpp"

namespace grasp::batch_workers {
namespace {

// ---- the worker's side ---------------------------------------------------------

// GRASP_BATCH_FAULT (a testing aid): "crash=NAME,hang=NAME,oom=NAME" makes the
// worker that plans a mesh whose file name is NAME crash (SIGSEGV), hang, or
// allocate until its memory limit stops it.
enum class Fault { kNone, kCrash, kHang, kOom };

Fault fault_for(const std::string& mesh) {
  const char* spec = std::getenv("GRASP_BATCH_FAULT");
  if (spec == nullptr) return Fault::kNone;
  const std::string name = mesh.substr(mesh.find_last_of('/') + 1);
  std::stringstream items(spec);
  std::string item;
  while (std::getline(items, item, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || item.substr(eq + 1) != name) continue;
    const std::string what = item.substr(0, eq);
    if (what == "crash") return Fault::kCrash;
    if (what == "hang") return Fault::kHang;
    if (what == "oom") return Fault::kOom;
  }
  return Fault::kNone;
}

[[noreturn]] void crash() {
  std::signal(SIGSEGV, SIG_DFL);
  std::raise(SIGSEGV);
  std::abort();
}

[[noreturn]] void hang() {
  for (;;) std::this_thread::sleep_for(std::chrono::hours(1));
}

// Allocates 64 MB blocks until an allocation fails (std::bad_alloc): address space,
// which is what --max-memory limits (each block is touched once, not filled, so
// that the test is quick).
void exhaust_memory() {
  std::vector<char*> blocks;
  try {
    for (;;) {
      volatile char* b = new char[64 << 20];
      b[0] = 1;
      blocks.push_back(const_cast<char*>(b));
    }
  } catch (...) {
    for (char* b : blocks) delete[] b;
    throw;
  }
}

bool write_all(int fd, const std::string& s) {
  std::size_t done = 0;
  while (done < s.size()) {
    const ssize_t w = ::write(fd, s.data() + done, s.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    done += static_cast<std::size_t>(w);
  }
  return true;
}

// Reads task numbers, one a line, from `in`; writes "K RECORD\n" to `out` for each.
[[noreturn]] void worker_loop(int in, int out, const std::vector<std::string>& todo,
                              const BatchOptions& options) {
  std::string buf;
  char chunk[256];
  for (;;) {
    std::size_t nl;
    while ((nl = buf.find('\n')) == std::string::npos) {
      const ssize_t r = ::read(in, chunk, sizeof chunk);
      if (r < 0 && errno == EINTR) continue;
      if (r <= 0) ::_exit(0);  // the parent closed the pipe: done
      buf.append(chunk, static_cast<std::size_t>(r));
    }
    const std::size_t k = std::stoul(buf.substr(0, nl));
    buf.erase(0, nl + 1);
    PlanRequest request = options.plan;
    request.mesh_path = todo[k];
    request.plan.threads = 1;
    BatchRecord record;
    switch (fault_for(todo[k])) {
      case Fault::kCrash:
        crash();
      case Fault::kHang:
        hang();
      case Fault::kOom: {
        const auto t0 = Clock::now();
        try {
          exhaust_memory();
        } catch (const std::bad_alloc&) {
          record = batch_json::out_of_memory_record(todo[k], seconds_since(t0));
        }
        break;
      }
      case Fault::kNone:
        record = plan_record(request);
        break;
    }
    if (!write_all(out, std::to_string(k) + " " + record.line + "\n")) ::_exit(0);
  }
}

// The process's address space now [bytes] (/proc/self/statm's first field).
rlim_t mapped_bytes() {
  unsigned long long pages = 0;
  if (FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%llu", &pages) != 1) pages = 0;
    std::fclose(f);
  }
  return static_cast<rlim_t>(pages) * static_cast<rlim_t>(::sysconf(_SC_PAGESIZE));
}

// ---- the parent's side ---------------------------------------------------------

struct Worker {
  pid_t pid{-1};
  int to{-1};    // the worker's task pipe
  int from{-1};  // its record pipe
  std::string buf;
  std::optional<std::size_t> task;
  Clock::time_point started;
};

class Pool {
 public:
  Pool(const std::vector<std::string>& todo, const BatchOptions& options,
       const std::vector<int>& close_in_worker, const RecordSink& sink)
      : todo_(todo), options_(options), close_(close_in_worker), sink_(sink) {}
  Pool(const Pool&) = delete;
  Pool& operator=(const Pool&) = delete;
  ~Pool() {
    for (Worker& w : workers_) retire(&w, /*kill_it=*/true);
  }

  void run(const std::atomic<bool>& stop) {
    const std::size_t n = std::min<std::size_t>(std::max(options_.threads, 1), todo_.size());
    workers_.resize(n);
    for (Worker& w : workers_) spawn(&w);
    std::size_t next = 0;
    for (;;) {
      if (stop.load()) return;  // the destructor kills the workers in flight
      for (Worker& w : workers_)
        if (!w.task && next < todo_.size() && w.pid > 0) assign(&w, next++);
      if (std::none_of(workers_.begin(), workers_.end(), [](const Worker& w) { return w.task; }))
        return;
      wait_for_records(stop);
      enforce_timeouts();
    }
  }

 private:
  void spawn(Worker* w) {
    int down[2], up[2];
    if (::pipe2(down, O_CLOEXEC) != 0 || ::pipe2(up, O_CLOEXEC) != 0)
      throw OutputError(std::string("grasp batch: cannot create a worker's pipes: ") +
                        std::strerror(errno));
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid < 0)
      throw OutputError(std::string("grasp batch: cannot start a worker: ") + std::strerror(errno));
    if (pid == 0) become_worker(down, up, parent);
    ::close(down[0]);
    ::close(up[1]);
    w->pid = pid;
    w->to = down[1];
    w->from = up[0];
    w->buf.clear();
    w->task.reset();
  }

  [[noreturn]] void become_worker(const int down[2], const int up[2], pid_t parent) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // dies with the batch, even by SIGKILL
    if (::getppid() != parent) ::_exit(0);
    std::signal(SIGINT, SIG_IGN);  // the parent decides: a Ctrl-C reaches the whole group
    std::signal(SIGTERM, SIG_IGN);
    for (int fd : close_) ::close(fd);
    for (const Worker& other : workers_) {
      if (other.to >= 0) ::close(other.to);
      if (other.from >= 0) ::close(other.from);
    }
    ::close(down[1]);
    ::close(up[0]);
    if (options_.max_memory_mb > 0) {
      // On top of what the worker has mapped at its start (the program and its
      // libraries; under AddressSanitizer, its shadow memory), so that the limit is
      // what one object may use.
      const rlim_t bytes = mapped_bytes() + (static_cast<rlim_t>(options_.max_memory_mb) << 20);
      const rlimit limit{bytes, bytes};
      ::setrlimit(RLIMIT_AS, &limit);
    }
    worker_loop(down[0], up[1], todo_, options_);
  }

  void assign(Worker* w, std::size_t k) {
    w->task = k;
    w->started = Clock::now();
    const std::string line = std::to_string(k) + "\n";
    if (::write(w->to, line.data(), line.size()) != static_cast<ssize_t>(line.size()))
      died(w);  // it is gone already: its exit status says how
  }

  // Waits (at most until the nearest time-out, and 0.2 s for `stop`) and takes every
  // complete record; a closed pipe means the worker died.
  void wait_for_records(const std::atomic<bool>& stop) {
    std::vector<pollfd> fds;
    std::vector<Worker*> who;
    double wait_s = 0.2;
    for (Worker& w : workers_) {
      if (!w.task) continue;
      fds.push_back({w.from, POLLIN, 0});
      who.push_back(&w);
      if (options_.timeout_s > 0)
        wait_s = std::min(wait_s, options_.timeout_s - seconds_since(w.started));
    }
    const int ms = static_cast<int>(std::max(wait_s, 0.0) * 1000) + 1;
    if (::poll(fds.data(), fds.size(), ms) <= 0 || stop.load()) return;  // EINTR: a signal
    char chunk[65536];
    for (std::size_t i = 0; i < fds.size(); ++i) {
      if (fds[i].revents == 0) continue;
      Worker* w = who[i];
      const ssize_t r = ::read(w->from, chunk, sizeof chunk);
      if (r < 0 && errno == EINTR) continue;
      if (r <= 0) {
        died(w);
        continue;
      }
      w->buf.append(chunk, static_cast<std::size_t>(r));
      take_record(w);
    }
  }

  void take_record(Worker* w) {
    const std::size_t nl = w->buf.find('\n');
    if (nl == std::string::npos) return;
    const std::size_t space = w->buf.find(' ');
    std::optional<BatchRecord> rec =
        batch_json::parse_record(w->buf.substr(space + 1, nl - space - 1));
    w->buf.erase(0, nl + 1);
    const std::string& mesh = todo_[*w->task];
    const double elapsed = seconds_since(w->started);
    w->task.reset();
    if (!rec)  // a bug, not the mesh's fault: say so rather than lose the object
      rec = batch_json::error_record(mesh,
                                     mesh +
                                         ": internal error: its worker's record is "
                                         "not a record",
                                     "internal", "internal", elapsed);
    sink_(*rec);
  }

  void enforce_timeouts() {
    if (options_.timeout_s <= 0) return;
    for (Worker& w : workers_) {
      if (!w.task || seconds_since(w.started) < options_.timeout_s) continue;
      const std::string& mesh = todo_[*w.task];
      std::ostringstream msg;
      msg << mesh << ": planning it took longer than --timeout " << options_.timeout_s
          << " s, so its worker was stopped; raise --timeout, or lower --max-triangles or "
             "--candidates";
      const double elapsed = seconds_since(w.started);
      retire(&w, /*kill_it=*/true);
      sink_(batch_json::error_record(mesh, msg.str(), "timeout", "timeout", elapsed));
      spawn(&w);
    }
  }

  // The worker's pipe closed: it exited or was killed. Its object gets a record.
  void died(Worker* w) {
    const std::size_t k = *w->task;
    const double elapsed = seconds_since(w->started);
    const int status = retire(w, /*kill_it=*/false);
    const std::string& mesh = todo_[k];
    std::string msg = mesh + ": the worker planning it ";
    std::string cause = "crashed";
    BatchRecord rec;
    if (WIFSIGNALED(status)) {
      const int sig = WTERMSIG(status);
      msg += "crashed with " + batch_json::signal_name(sig) + " (" + strsignal(sig) + ")";
      cause += " (" + batch_json::signal_name(sig) + ")";
      rec = batch_json::error_record(mesh,
                                     msg +
                                         "; the file may trip a bug in a mesh library, "
                                         "try another export of it; the rest of the batch went on",
                                     cause, "crashed", elapsed, sig);
    } else {
      msg += "exited with status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
             " before it wrote a record";
      rec = batch_json::error_record(mesh, msg, cause, "crashed", elapsed);
    }
    sink_(rec);
    spawn(w);
  }

  // Closes the worker's pipes and reaps it (killing it first if asked); its status.
  int retire(Worker* w, bool kill_it) {
    if (w->pid <= 0) return 0;
    if (kill_it) ::kill(w->pid, SIGKILL);
    ::close(w->to);
    ::close(w->from);
    int status = 0;
    while (::waitpid(w->pid, &status, 0) < 0 && errno == EINTR) {
    }
    w->pid = -1;
    w->to = w->from = -1;
    w->task.reset();
    return status;
  }

  const std::vector<std::string>& todo_;
  const BatchOptions& options_;
  const std::vector<int>& close_;
  const RecordSink& sink_;
  std::vector<Worker> workers_;
};

}  // namespace

void run_in_workers(const std::vector<std::string>& todo, const BatchOptions& options,
                    const std::atomic<bool>& stop, const std::vector<int>& close_in_worker,
                    const RecordSink& sink) {
  if (todo.empty()) return;
  // A write to a worker that has just died must not kill the batch.
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  struct sigaction old {};
  ::sigaction(SIGPIPE, &ignore, &old);
  {
    Pool pool(todo, options, close_in_worker, sink);
    pool.run(stop);
  }
  ::sigaction(SIGPIPE, &old, nullptr);
}

}  // namespace grasp::batch_workers
