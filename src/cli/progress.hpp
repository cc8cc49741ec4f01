#pragma once
// The progress of `grasp batch` on standard error: a bar, or one JSON line per object.

#include <chrono>

#include "cli/common.hpp"
#include "grasp/batch/batch.hpp"

namespace grasp::cli {

enum class ProgressMode { kAuto, kNone, kBar, kJsonl };

const Names<ProgressMode>& progress_mode_names();  // auto, none, bar, jsonl

class Progress {
 public:
  // kAuto becomes kBar when standard error is a terminal, else kNone. The clock
  // for rates and ETAs starts here.
  explicit Progress(ProgressMode mode);

  // After each new record (run_batch's callback).
  void update(const BatchRecord& record, const BatchSummary& totals);

  // Ends the bar's line.
  void finish();

 private:
  ProgressMode mode_;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace grasp::cli
