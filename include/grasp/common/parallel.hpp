#pragma once
/// @file
/// The one way grasp runs work in parallel: an index loop over a few threads.

#include <cstddef>
#include <functional>

namespace grasp {

/// The number of threads for a request: `requested` when > 0, else every hardware
/// thread (at least 1).
int resolve_threads(int requested);

/// Calls body(i) once for every i in [0, count), on min(resolve_threads(threads),
/// count) threads (the calling thread is one of them); indices are handed out one
/// at a time, in increasing order. For output that does not depend on the thread
/// count, body(i) writes only to slot i of a result, or under a lock in an order
/// that does not matter. If a call throws, no further indices are started and the
/// first exception is rethrown once every thread has finished.
/// @returns the number of threads used (0 when count is 0).
int parallel_for(std::size_t count, int threads, const std::function<void(std::size_t)>& body);

}  // namespace grasp
