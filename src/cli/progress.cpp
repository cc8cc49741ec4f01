#include "cli/progress.hpp"

#include <cstdio>
#include <iostream>
#include <string>

#include <unistd.h>

#include <nlohmann/json.hpp>

namespace grasp::cli {
namespace {

constexpr int kBarWidth = 30;

struct Rates {
  int done{0};
  double per_s{0};  // objects planned in this run, per second
  double eta_s{0};  // to plan the rest at that rate
};

Rates rates(const BatchSummary& s, double seconds) {
  Rates r;
  r.done = s.ok + s.no_grasp + s.failed;
  const int fresh = r.done - s.resumed;
  r.per_s = seconds > 0 ? fresh / seconds : 0.0;
  r.eta_s = r.per_s > 0 ? (s.objects - r.done) / r.per_s : 0.0;
  return r;
}

void print_bar(const BatchSummary& s, const Rates& r) {
  const int filled = s.objects ? kBarWidth * r.done / s.objects : kBarWidth;
  std::fprintf(stderr, "\r[%s%s] %d/%d objects  %.2f/s  ETA %.0f s  %d failed ",
               std::string(filled, '#').c_str(), std::string(kBarWidth - filled, '.').c_str(),
               r.done, s.objects, r.per_s, r.eta_s, s.failed + s.no_grasp);
  std::fflush(stderr);
}

void print_json_line(const BatchRecord& record, const BatchSummary& s, const Rates& r) {
  const nlohmann::ordered_json j{
      {"done", r.done},     {"objects", s.objects},    {"mesh", record.mesh},
      {"ok", record.ok()},  {"status", record.status}, {"elapsed_s", record.elapsed_s},
      {"failed", s.failed}, {"rate_per_s", r.per_s},   {"eta_s", r.eta_s}};
  std::cerr << j.dump() << std::endl;
}

ProgressMode resolved(ProgressMode mode) {
  if (mode != ProgressMode::kAuto) return mode;
  return isatty(STDERR_FILENO) ? ProgressMode::kBar : ProgressMode::kNone;
}

}  // namespace

const Names<ProgressMode>& progress_mode_names() {
  static const Names<ProgressMode> kNames{{"auto", ProgressMode::kAuto},
                                          {"none", ProgressMode::kNone},
                                          {"bar", ProgressMode::kBar},
                                          {"jsonl", ProgressMode::kJsonl}};
  return kNames;
}

Progress::Progress(ProgressMode mode)
    : mode_(resolved(mode)), t0_(std::chrono::steady_clock::now()) {}

void Progress::update(const BatchRecord& record, const BatchSummary& totals) {
  if (mode_ == ProgressMode::kNone) return;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  const Rates r = rates(totals, seconds);
  if (mode_ == ProgressMode::kBar)
    print_bar(totals, r);
  else
    print_json_line(record, totals, r);
}

void Progress::finish() {
  if (mode_ == ProgressMode::kBar) std::cerr << "\n";
}

}  // namespace grasp::cli
