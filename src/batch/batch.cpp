#include "grasp/batch/batch.hpp"
#include "grasp/common/timing.hpp"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <map>
#include <mutex>
#include <unordered_set>

#include <fcntl.h>
#include <unistd.h>

#include "batch/batch_json.hpp"
#include "batch/workers.hpp"
#include "grasp/common/errors.hpp"
#include "grasp/common/parallel.hpp"
#include "grasp/io/atomic_file.hpp"

namespace grasp {
namespace {

// The output file, open for appending; closed when destroyed.
class RecordFile {
 public:
  RecordFile(const std::string& path, bool keep) : path_(path) {
    const int flags = O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | (keep ? 0 : O_TRUNC);
    fd_ = ::open(path.c_str(), flags, 0666);
    if (fd_ < 0) throw OutputError(path + ": cannot open for writing: " + std::strerror(errno));
  }
  RecordFile(const RecordFile&) = delete;
  RecordFile& operator=(const RecordFile&) = delete;
  ~RecordFile() { ::close(fd_); }
  int fd() const { return fd_; }

  // Appends the line and a newline, retrying only on EINTR.
  void append(const std::string& record_line) {
    const std::string line = record_line + "\n";
    size_t done = 0;
    while (done < line.size()) {
      const ssize_t w = ::write(fd_, line.data() + done, line.size() - done);
      if (w < 0) {
        if (errno == EINTR) continue;
        throw OutputError(path_ + ": cannot write: " + std::strerror(errno));
      }
      done += static_cast<size_t>(w);
    }
  }

  void sync() {
    if (::fsync(fd_) != 0) throw OutputError(path_ + ": fsync failed: " + std::strerror(errno));
  }

 private:
  std::string path_;
  int fd_{-1};
};

// The running totals.
class Tally {
 public:
  explicit Tally(int objects) { summary_.objects = objects; }
  void add(const BatchRecord& r) {
    if (r.status != "error") {
      ++(r.ok() ? summary_.ok : summary_.no_grasp);
      summary_.grasps += r.grasps;
    } else {
      ++summary_.failed;
      ++causes_[r.error_cause];
    }
  }
  void add_resumed(const BatchRecord& r) {
    ++summary_.resumed;
    add(r);
  }
  const BatchSummary& summary() const { return summary_; }
  BatchSummary finish(double seconds) {
    summary_.interrupted = summary_.ok + summary_.no_grasp + summary_.failed < summary_.objects;
    summary_.failures_by_cause.assign(causes_.begin(), causes_.end());
    summary_.seconds = seconds;
    return summary_;
  }

 private:
  BatchSummary summary_;
  std::map<std::string, int> causes_;
};

// Counts the complete records of the meshes in the list (the first one of each)
// and returns those meshes; the output's torn last line is cut. With retry_errors
// the error records of listed meshes are removed from the file (atomically), and
// those meshes are not done.
// One set of settings per output: the first planned record of a listed mesh must
// have been made with the request's (unless resume_any_settings).
void check_settings(const std::vector<BatchRecord>& records,
                    const std::unordered_set<std::string>& listed, const BatchOptions& options,
                    const std::string& output) {
  if (options.resume_any_settings) return;
  for (const BatchRecord& r : records) {
    if (r.status == "error" || !listed.count(r.mesh)) continue;
    const std::vector<std::string> diff = batch_json::settings_differences(r, options.plan);
    if (diff.empty()) return;
    std::string list;
    for (const std::string& d : diff) list += "\n  " + d;
    throw InputError(output + ": --resume: its records were planned with other settings (" +
                     r.mesh + "):" + list +
                     "\nrerun with the same options, write a new -o, or give "
                     "--resume-any-settings to mix them");
  }
}

std::unordered_set<std::string> resume(const std::vector<std::string>& meshes,
                                       const BatchOptions& options, Tally* tally) {
  const std::string& output = options.output;
  const std::unordered_set<std::string> listed(meshes.begin(), meshes.end());
  std::unordered_set<std::string> done;
  std::string kept;
  bool dropped = false;
  const std::vector<BatchRecord> records = read_complete_records(output, true);
  check_settings(records, listed, options, output);
  for (const BatchRecord& r : records) {
    if (options.retry_errors && r.status == "error" && listed.count(r.mesh)) {
      dropped = true;
      continue;
    }
    kept += r.line + "\n";
    if (listed.count(r.mesh) && done.insert(r.mesh).second) tally->add_resumed(r);
  }
  if (dropped) write_file_atomically(output, kept);
  return done;
}

}  // namespace

bool operator==(const BatchSummary& a, const BatchSummary& b) {
  return a.objects == b.objects && a.resumed == b.resumed && a.ok == b.ok &&
         a.no_grasp == b.no_grasp && a.failed == b.failed && a.grasps == b.grasps &&
         a.interrupted == b.interrupted && a.seconds == b.seconds &&
         a.failures_by_cause == b.failures_by_cause;
}

std::ostream& operator<<(std::ostream& os, const BatchSummary& s) {
  os << "BatchSummary{" << s.objects << " objects (" << s.resumed << " resumed), " << s.ok
     << " ok, " << s.no_grasp << " no grasp, " << s.failed << " failed, " << s.grasps << " grasps, "
     << s.seconds << " s";
  if (s.interrupted) os << ", interrupted";
  for (const auto& [cause, n] : s.failures_by_cause) os << ", " << n << " x " << cause;
  return os << "}";
}

BatchSummary run_batch(const std::vector<std::string>& meshes, const BatchOptions& options,
                       const std::atomic<bool>& stop, const BatchCallback& on_record) {
  const auto t0 = Clock::now();
  Tally tally(static_cast<int>(meshes.size()));
  std::unordered_set<std::string> done;
  if (options.resume) done = resume(meshes, options, &tally);
  RecordFile file(options.output, options.resume);

  std::vector<std::string> todo;
  for (const std::string& m : meshes)
    if (!done.count(m)) todo.push_back(m);

  std::mutex mutex;
  const auto write = [&](const BatchRecord& record) {
    std::lock_guard<std::mutex> lock(mutex);
    file.append(record.line);
    tally.add(record);
    if (on_record) on_record(record, tally.summary());
  };
  if (options.isolation == Isolation::kProcess) {
    BatchOptions workers = options;
    workers.threads = resolve_threads(options.threads);
    batch_workers::run_in_workers(todo, workers, stop, {file.fd()}, write);
  } else {
    parallel_for(todo.size(), options.threads, [&](std::size_t k) {
      if (stop.load()) return;
      PlanRequest request = options.plan;
      request.mesh_path = todo[k];
      request.plan.threads = 1;  // parallel over objects; each plan is then deterministic
      write(plan_record(request));
    });
  }
  file.sync();
  return tally.finish(seconds_since(t0));
}

std::string summary_json(const BatchSummary& s) { return batch_json::summary_text(s); }

}  // namespace grasp
