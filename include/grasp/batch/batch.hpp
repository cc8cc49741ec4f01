#pragma once
/// @file
/// `grasp batch`: the plan pipeline over many meshes, with threads, resumable
/// JSON Lines output and clean stops. No scheduler: stable shards (shard.hpp) and
/// resume are what GNU parallel, Slurm job arrays and the like need. The meshes
/// come from inputs.hpp, the records are record.hpp's.

#include <atomic>
#include <functional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "grasp/batch/record.hpp"
#include "grasp/plan/plan_mesh.hpp"

namespace grasp {

/// How objects are kept apart.
enum class Isolation {
  kProcess,  ///< each object in a worker process: a crash, hang or overrun is its own
  kNone,     ///< threads in this process: a crash inside a library ends the run
};

struct BatchOptions {
  PlanRequest plan;    ///< every plan option; mesh_path is set per object
  int threads{1};      ///< objects planned at once (each plan uses one thread); 0: all cores
  std::string output;  ///< the .jsonl file
  bool resume{false};  ///< keep the complete records already in `output`, plan the rest
  /// With resume: plan again the objects whose records are errors (their old records
  /// are removed first); without it error records are final, like ok ones.
  bool retry_errors{false};
  /// With resume: take an output whose records were planned with other settings
  /// (by default that is refused, with the differences listed).
  bool resume_any_settings{false};
  Isolation isolation{Isolation::kProcess};
  /// kProcess: a worker planning one object longer than this is killed and the object
  /// gets a "timeout" record [s]; 0: no limit. The default is some 20 times what a
  /// 1M-triangle mesh takes on one core.
  double timeout_s{120};
  /// kProcess: the address space each worker may add to what it has mapped at its
  /// start (RLIMIT_AS) [MiB]; an allocation beyond it gives an "out_of_memory"
  /// record; 0: no limit. A 1M-triangle plan peaks near 0.4 GB resident.
  std::size_t max_memory_mb{4096};
};

struct BatchSummary {
  int objects{0};           ///< in this run's list, including those resumed
  int resumed{0};           ///< records already in the output
  int ok{0};                ///< planned, and a grasp holds (this run and resumed)
  int no_grasp{0};          ///< planned, but no returned grasp holds (a failure for the exit code)
  int failed{0};            ///< error records (this run and resumed)
  int grasps{0};            ///< in all ok records
  bool interrupted{false};  ///< stopped before every object had a record
  double seconds{0};        ///< [s] wall clock of run_batch
  std::vector<std::pair<std::string, int>> failures_by_cause;  ///< by error_cause, sorted
};
bool operator==(const BatchSummary& a, const BatchSummary& b);
std::ostream& operator<<(std::ostream& os, const BatchSummary& s);

/// Called after each new record is written, under a lock, with the totals so far.
using BatchCallback = std::function<void(const BatchRecord&, const BatchSummary&)>;

/// Plans every mesh not yet recorded in options.output (all of them unless
/// options.resume) and appends one record a line, each line written whole with
/// one write(2) loop and the file fsynced at the end. Once `stop` is true no new
/// object is started; objects in flight finish (kNone) or are killed and left for
/// --resume (kProcess). The records are those of plan_record, one thread per plan,
/// so they do not depend on options.threads or the isolation; with kProcess a
/// crash, a time-out or a memory overrun is the object's error record. kProcess
/// forks: call it from a process that runs no other thread.
/// @throws std::invalid_argument for a resumed output that is not a record file,
///   OutputError when the output cannot be opened, written or synced.
BatchSummary run_batch(const std::vector<std::string>& meshes, const BatchOptions& options,
                       const std::atomic<bool>& stop, const BatchCallback& on_record);

/// The summary as indented JSON with a final newline: {"objects", "resumed", "ok",
/// "no_grasp", "failed", "failed_by_cause": {CAUSE: N}, "grasps", "interrupted",
/// "seconds"}.
std::string summary_json(const BatchSummary& s);

}  // namespace grasp
