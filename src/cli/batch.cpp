// grasp batch: the plan of every mesh of a dataset into JSON Lines, with threads,
// shards (--shard or a Slurm job array), resume and clean stops on SIGINT/SIGTERM.
#include "grasp/batch/batch.hpp"

#include <atomic>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/common.hpp"
#include "cli/plan_options.hpp"
#include "cli/progress.hpp"
#include "grasp/batch/inputs.hpp"
#include "grasp/batch/shard.hpp"
#include "grasp/io/atomic_file.hpp"

namespace grasp::cli {
namespace {

struct BatchArgs {
  PlanArgs plan;
  std::vector<std::string> inputs;
  std::string list;
  std::string output;
  std::string shard;
  ProgressMode progress{ProgressMode::kAuto};
  std::string summary;
  std::string csv;
  int threads{0};  // 0: not given
  Isolation isolation{Isolation::kProcess};
  double timeout_s{BatchOptions{}.timeout_s};
  std::size_t max_memory_mb{BatchOptions{}.max_memory_mb};
  bool retry_errors{false};
  bool resume_any_settings{false};
  bool resume{false};
  bool overwrite{false};
  bool quiet{false};
};

std::atomic<int> g_signal{0};
std::atomic<bool> g_stop{false};
extern "C" void on_signal(int signo) {
  g_signal = signo;
  g_stop = true;
}

// SIGINT and SIGTERM stop the run after the objects in flight.
void stop_on_signals() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

// The outputs must be three different files: else one would overwrite another.
void refuse_colliding_outputs(const std::string& output, const std::string& csv,
                              const std::string& summary) {
  if (same_file(output, csv) || same_file(output, summary))
    throw std::invalid_argument(output + ": -o and --" +
                                std::string(same_file(output, csv) ? "csv" : "summary") +
                                " name the same file; give each its own path");
  if (same_file(csv, summary))
    throw std::invalid_argument(csv +
                                ": --csv and --summary name the same file; give each its own path");
}

// The meshes named by the arguments and --list, expanded. @throws std::invalid_argument.
std::vector<std::string> all_meshes(const BatchArgs& b) {
  std::vector<std::string> inputs = b.inputs;
  if (!b.list.empty())
    for (const std::string& line : read_list_file(b.list)) inputs.push_back(line);
  if (inputs.empty())
    throw std::invalid_argument("batch: give mesh files or folders, or --list FILE");
  // The run's own outputs are never inputs (an output named .stl in an input folder
  // would be read back as a mesh on --resume).
  std::vector<std::string> meshes;
  for (std::string& m : collect_meshes(inputs))
    if (!same_file(m, b.output) && !same_file(m, b.csv) && !same_file(m, b.summary))
      meshes.push_back(std::move(m));
  return meshes;
}

void refuse_existing_output(const BatchArgs& b) {
  refuse_colliding_outputs(b.output, b.csv, b.summary);
  if (b.resume && b.overwrite)
    throw std::invalid_argument(
        "--resume keeps the output's records and --overwrite starts it again: give one of them");
  if (b.retry_errors && !b.resume)
    throw std::invalid_argument(
        "--retry-errors: give it with --resume (it plans again the "
        "objects whose records in the output are errors)");
  std::error_code ec;
  if (!b.resume && !b.overwrite && std::filesystem::exists(b.output, ec))
    throw std::invalid_argument(
        b.output + ": exists; use --resume to complete it or --overwrite to start again");
}

void print_summary(const BatchSummary& s, const Shard& shard, bool quiet) {
  if (quiet) {  // the failures only: every record keeps its warnings and errors
    for (const auto& [cause, n] : s.failures_by_cause)
      std::cerr << "grasp batch: failed: " << n << " x " << cause << "\n";
    if (s.no_grasp > 0) std::cerr << "grasp batch: no grasp holds: " << s.no_grasp << " objects\n";
    return;
  }
  std::cerr << "grasp batch: " << s.objects << " objects (" << s.resumed << " resumed), " << s.ok
            << " ok, " << s.no_grasp << " no grasp, " << s.failed << " failed, " << s.grasps
            << " grasps, " << s.seconds << " s";
  if (shard.count > 1) std::cerr << ", shard " << shard.index << "/" << shard.count;
  std::cerr << (s.interrupted ? ", INTERRUPTED (rerun with --resume)" : "") << "\n";
  for (const auto& [cause, n] : s.failures_by_cause)
    std::cerr << "  failed: " << n << " x " << cause << "\n";
  if (s.no_grasp > 0)
    std::cerr << "  no grasp holds: " << s.no_grasp << " objects (status no_grasp)\n";
}

void write_reports(const BatchArgs& b, const BatchSummary& s) {
  if (!b.summary.empty()) write_file_atomically(b.summary, summary_json(s));
  if (!b.csv.empty())
    write_file_atomically(b.csv, records_csv(read_complete_records(b.output, false)));
}

int run_batch_command(const BatchArgs& b) {
  BatchOptions options;
  options.plan = build_request(b.plan);
  const std::vector<std::string> all = all_meshes(b);
  const Shard shard = b.shard.empty() ? shard_from_environment() : parse_shard(b.shard);
  const std::vector<std::string> meshes = select_shard(all, shard);
  refuse_existing_output(b);
  options.output = b.output;
  options.resume = b.resume;
  options.retry_errors = b.retry_errors;
  options.resume_any_settings = b.resume_any_settings;
  options.isolation = b.isolation;
  options.timeout_s = b.timeout_s;
  options.max_memory_mb = b.max_memory_mb;
  options.threads = b.threads > 0 ? b.threads : threads_from_environment();

  Progress progress(b.quiet ? ProgressMode::kNone : b.progress);
  stop_on_signals();
  const BatchSummary s = run_batch(
      meshes, options, g_stop,
      [&progress](const BatchRecord& r, const BatchSummary& t) { progress.update(r, t); });
  progress.finish();
  print_summary(s, shard, b.quiet);
  write_reports(b, s);
  if (s.interrupted) return 128 + (g_signal ? g_signal.load() : SIGINT);
  return s.failed == 0 && s.no_grasp == 0 ? kExitOk : kExitNoAnswer;
}

void add_batch_options(CLI::App* cmd, BatchArgs* b) {
  cmd->add_option("inputs", b->inputs, "Mesh files and folders (searched recursively)");
  cmd->add_option("--list", b->list, "File with one mesh path a line (- for stdin)");
  cmd->add_option("-o,--output", b->output, "The JSON Lines output")->required();
  cmd->add_option("--shard", b->shard,
                  "I/N: this run's share (default: Slurm array variables, else all)");
  cmd->add_flag("--resume", b->resume, "Keep complete records in the output; do the rest");
  cmd->add_flag("--overwrite", b->overwrite, "Start the output again if it exists");
  add_names_option(cmd, "--progress", b->progress, progress_mode_names(),
                   "none, bar or jsonl (default: bar on a terminal)");
  cmd->add_option("--summary", b->summary, "Write the summary as JSON here");
  cmd->add_flag("--quiet,-q", b->quiet,
                "No progress and no summary on stderr, only the failures (the records keep "
                "every warning)");
  cmd->add_option("--csv", b->csv, "Write one CSV row per object here");
  cmd->add_flag("--resume-any-settings", b->resume_any_settings,
                "With --resume: take an output planned with other settings (refused by default)");
  cmd->add_flag("--retry-errors", b->retry_errors,
                "With --resume: plan again the objects whose records are errors (by default "
                "an error record is final, like an ok one)");
  add_names_option(cmd, "--isolation", b->isolation,
                   Names<Isolation>{{"process", Isolation::kProcess}, {"none", Isolation::kNone}},
                   "process: each object in a worker process, so that a crash, hang or memory "
                   "overrun is that object's error record; none: threads in one process")
      ->default_str("process");
  cmd->add_option_function<double>(
         "--timeout",
         [b](double v) {
           if (!(v >= 0 && v <= 1e7))  // NaN too
             throw std::invalid_argument(
                 "--timeout: must be a number of seconds in [0, 1e7] "
                 "(0: no limit), got " +
                 std::to_string(v));
           b->timeout_s = v;
         },
         "Seconds one object may take before its worker is killed (0: no limit)")
      ->default_str("120");
  add_count_option(cmd, "--max-memory", &b->max_memory_mb, 0, std::uint64_t{1} << 30,
                   "MiB of address space a worker may add to its start (RLIMIT_AS; 0: no limit)")
      ->default_str("4096");
  // Each object is planned on one thread; --threads is the count of objects at once.
  add_plan_options(cmd, &b->plan, /*with_threads=*/false);
  cmd->add_option(
         "--threads", b->threads,
         "Objects planned at once (default: all cores; 1 or SLURM_CPUS_PER_TASK under Slurm)")
      ->check(CLI::Range(1, 1024));
}

}  // namespace

Command add_batch_command(CLI::App& app) {
  auto args = std::make_shared<BatchArgs>();
  CLI::App* cmd = app.add_subcommand(
      "batch", "Plan every mesh of a dataset into JSON Lines, with threads, shards and resume");
  add_batch_options(cmd, args.get());
  return {cmd, [args] { return run_batch_command(*args); }};
}

}  // namespace grasp::cli
