#pragma once
/// @file
/// Wall-clock timing of the stages that a plan reports.

#include <chrono>

namespace grasp {

using Clock = std::chrono::steady_clock;

/// Seconds elapsed since t0.
inline double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace grasp
