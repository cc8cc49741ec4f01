#pragma once
/// @file
/// `grasp batch`: the plan pipeline over many meshes, with threads, stable shards,
/// resumable JSON Lines output and clean stops. No scheduler: shards and resume
/// are what GNU parallel, Slurm job arrays and the like need.

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "grasp/plan/plan_mesh.hpp"

namespace grasp {

/// File name extensions (lower case, no dot) that folder searches pick up.
const std::vector<std::string>& mesh_extensions();

/// Expands files and folders (searched recursively for mesh_extensions()) into a
/// sorted list without duplicates. @throws std::invalid_argument for a missing input.
std::vector<std::string> collect_meshes(const std::vector<std::string>& inputs);

/// Reads one path a line ("-" for standard input); blank lines and lines starting
/// with # are skipped. @throws std::invalid_argument.
std::vector<std::string> read_list_file(const std::string& path);

/// A shard I of N (0 <= I < N): the objects whose path hash (FNV-1a, 64 bit, of
/// the path as listed) is I modulo N. Independent of listing order.
struct Shard {
  int index{0};
  int count{1};
};
std::uint64_t path_hash(const std::string& path);
bool in_shard(const std::string& path, const Shard& shard);
/// Parses "I/N". @throws std::invalid_argument naming --shard.
Shard parse_shard(const std::string& text);

/// The complete records already in a JSON Lines file, by mesh path. A torn last
/// line (no newline, or not valid JSON) is dropped and the file truncated to the
/// last complete record. A missing file gives none.
/// @throws std::invalid_argument when a middle line is not a record.
std::vector<nlohmann::ordered_json> read_complete_records(const std::string& path, bool truncate_torn);

struct BatchOptions {
  PlanRequest plan;       ///< every plan option; mesh_path is set per object
  int threads{1};         ///< objects planned at once (each plan uses one thread)
  std::string output;     ///< the .jsonl file
  bool resume{false};
};

/// What happened to one object.
struct BatchEvent {
  std::string mesh;
  bool ok{false};
  std::string error;
  double elapsed_s{0};
  int grasps{0};
};

struct BatchSummary {
  int objects{0};          ///< in this shard, including those resumed
  int resumed{0};          ///< records already in the output
  int ok{0};
  int failed{0};
  int grasps{0};
  bool interrupted{false};
  double seconds{0};
  std::vector<std::pair<std::string, int>> failures_by_cause;
};

/// Plans every mesh not yet recorded in options.output and appends one record a
/// line, each line written whole with one write(2). Stops taking new objects
/// when *stop becomes true (objects in flight finish). `on_event` is called
/// under a lock after each record is written.
/// @throws std::invalid_argument for a bad output file, OutputError when writing fails.
BatchSummary run_batch(const std::vector<std::string>& meshes, const BatchOptions& options,
                       const std::atomic<bool>& stop,
                       const std::function<void(const BatchEvent&, const BatchSummary&)>& on_event);

/// The record for one mesh: {"mesh": PATH, "status": "ok"|"error", "error"?,
/// "error_cause"?, "elapsed_s", and for ok: "mesh_info", "load", "hand",
/// "settings", "stats", "grasps" exactly as `grasp plan` prints them ("mesh_info"
/// is plan's "mesh" object)}.
nlohmann::ordered_json plan_record(const PlanRequest& request, double* elapsed_s);

/// The summary as JSON, and one CSV row per record.
nlohmann::ordered_json summary_json(const BatchSummary& s);
std::string records_csv(const std::vector<nlohmann::ordered_json>& records);

}  // namespace grasp
