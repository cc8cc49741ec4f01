#pragma once
// Process isolation for `grasp batch` (private to src/batch/): each object is
// planned in a worker process, a fork of the batch process, so that a crash, a hang
// or a memory overrun costs that object only. See run_in_workers.

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "grasp/batch/batch.hpp"
#include "grasp/batch/record.hpp"

namespace grasp::batch_workers {

/// Called in the parent with each object's record, in completion order.
using RecordSink = std::function<void(const BatchRecord&)>;

/// Plans the meshes `todo` in min(threads, todo.size()) worker processes and hands
/// every record to `sink`. A worker that dies by a signal gives its object a
/// "crashed" record, one that runs past options.timeout_s is killed and gives a
/// "timeout" record; either is replaced by a new worker and the run goes on. A
/// worker's address space is capped at options.max_memory_mb (RLIMIT_AS), so that
/// an allocation beyond it fails inside the plan: an "out_of_memory" record.
/// Once `stop` is true no object is started and the workers in flight are killed,
/// their objects left without a record (for --resume). Every worker is reaped
/// before it returns, and each dies with its parent (PR_SET_PDEATHSIG).
///
/// Must be called from a single-threaded process: workers are forked without exec.
/// `close_in_worker` lists descriptors the workers must not keep (the output file).
void run_in_workers(const std::vector<std::string>& todo, const BatchOptions& options,
                    const std::atomic<bool>& stop, const std::vector<int>& close_in_worker,
                    const RecordSink& sink);

}  // namespace grasp::batch_workers
