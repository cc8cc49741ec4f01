#pragma once
/// @file
/// Stable shards of a dataset, and the shard and thread count a scheduler gives
/// (Slurm job arrays), read from an environment that tests can replace.

#include <cstdint>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace grasp {

/// A shard I of N (0 <= I < N): the objects whose path_hash is I modulo N.
/// Independent of listing order.
struct Shard {
  int index{0};
  int count{1};
};
bool operator==(const Shard& a, const Shard& b);
std::ostream& operator<<(std::ostream& os, const Shard& s);  ///< "I/N"

/// FNV-1a (64 bit) of the bytes of `path` as listed, but with the offset basis
/// 1469598103934665603, not FNV's 14695981039346656037 (a digit short). Kept as
/// is: another basis would move objects between the shards of existing runs.
std::uint64_t path_hash(const std::string& path);
bool in_shard(const std::string& path, const Shard& shard);
/// The paths in `shard`, in their given order.
std::vector<std::string> select_shard(const std::vector<std::string>& paths, const Shard& shard);

/// Parses "I/N". @throws std::invalid_argument naming --shard.
Shard parse_shard(const std::string& text);

/// Looks up one environment variable: its value, or nullopt when unset.
using Environment = std::function<std::optional<std::string>(const std::string& name)>;
/// The process environment (std::getenv).
std::optional<std::string> process_environment(const std::string& name);

/// The shard of a Slurm job array task: SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN
/// (0 when unset) of SLURM_ARRAY_TASK_COUNT; 0/1 (everything) outside an array.
/// @throws std::invalid_argument naming --shard when the variables make no shard.
Shard shard_from_environment(const Environment& env = process_environment);

/// The threads a run may use: SLURM_CPUS_PER_TASK (at least 1; 1 when unset)
/// inside a Slurm job (SLURM_JOB_ID set), else every hardware thread.
int threads_from_environment(const Environment& env = process_environment);

}  // namespace grasp
