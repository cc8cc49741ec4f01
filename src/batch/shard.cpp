#include "grasp/batch/shard.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#include "grasp/common/parallel.hpp"

namespace grasp {

bool operator==(const Shard& a, const Shard& b) { return a.index == b.index && a.count == b.count; }

std::ostream& operator<<(std::ostream& os, const Shard& s) {
  return os << s.index << "/" << s.count;
}

std::uint64_t path_hash(const std::string& path) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : path) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

bool in_shard(const std::string& path, const Shard& shard) {
  return path_hash(path) % static_cast<std::uint64_t>(shard.count) ==
         static_cast<std::uint64_t>(shard.index);
}

std::vector<std::string> select_shard(const std::vector<std::string>& paths, const Shard& shard) {
  std::vector<std::string> out;
  std::copy_if(paths.begin(), paths.end(), std::back_inserter(out),
               [&](const std::string& p) { return in_shard(p, shard); });
  return out;
}

Shard parse_shard(const std::string& text) {
  Shard s;
  const auto slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument(text);
    size_t a = 0, b = 0;
    s.index = std::stoi(text.substr(0, slash), &a);
    s.count = std::stoi(text.substr(slash + 1), &b);
    if (a != slash || b != text.size() - slash - 1) throw std::invalid_argument(text);
  } catch (const std::exception&) {
    throw std::invalid_argument("--shard: '" + text + "' is not I/N (e.g. 0/4)");
  }
  if (s.count < 1 || s.index < 0 || s.index >= s.count)
    throw std::invalid_argument("--shard: need 0 <= I < N, got " + text);
  return s;
}

std::optional<std::string> process_environment(const std::string& name) {
  const char* value = std::getenv(name.c_str());
  if (!value) return std::nullopt;
  return std::string(value);
}

Shard shard_from_environment(const Environment& env) {
  const auto task = env("SLURM_ARRAY_TASK_ID");
  const auto count = env("SLURM_ARRAY_TASK_COUNT");
  if (!task || !count) return Shard{};
  const auto min = env("SLURM_ARRAY_TASK_MIN");
  const int index = std::atoi(task->c_str()) - (min ? std::atoi(min->c_str()) : 0);
  return parse_shard(std::to_string(index) + "/" + *count);
}

int threads_from_environment(const Environment& env) {
  if (!env("SLURM_JOB_ID")) return resolve_threads(0);
  const auto cpus = env("SLURM_CPUS_PER_TASK");
  return cpus ? std::max(1, std::atoi(cpus->c_str())) : 1;
}

}  // namespace grasp
