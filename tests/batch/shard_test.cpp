#include "grasp/batch/shard.hpp"

#include <algorithm>
#include <map>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "grasp/common/parallel.hpp"

namespace grasp {
namespace {

std::vector<std::string> some_paths(int n) {
  std::vector<std::string> paths;
  for (int i = 0; i < n; ++i)
    paths.push_back("data/set" + std::to_string(i % 7) + "/object_" + std::to_string(i) + ".obj");
  return paths;
}

// An environment with exactly these variables set.
Environment fake_environment(std::map<std::string, std::string> vars) {
  return [vars](const std::string& name) -> std::optional<std::string> {
    const auto it = vars.find(name);
    if (it == vars.end()) return std::nullopt;
    return it->second;
  };
}

TEST(PathHash, KeepsItsKnownValues) {
  // Pinned: a change would move objects between the shards of existing runs.
  EXPECT_EQ(path_hash(""), 0x14650fb0739d0383ull);  // the offset basis
  EXPECT_EQ(path_hash("a"), 0x44bd8ad473cd9906ull);
  EXPECT_EQ(path_hash("foobar"), 0x88fad7c0a8ff07f2ull);
  EXPECT_EQ(path_hash("data/a/box.obj"), 0xfc121ef023b5dae2ull);
}

TEST(Shard, EveryPathIsInExactlyOneShard) {
  const std::vector<std::string> paths = some_paths(500);
  for (int n : {1, 2, 3, 7, 16}) {
    std::multiset<std::string> seen;
    for (int i = 0; i < n; ++i)
      for (const std::string& p : select_shard(paths, Shard{i, n})) seen.insert(p);
    EXPECT_EQ(seen, std::multiset<std::string>(paths.begin(), paths.end())) << "N = " << n;
  }
}

TEST(Shard, DependsOnThePathNotOnTheListOrder) {
  const std::vector<std::string> paths = some_paths(200);
  std::vector<std::string> shuffled = paths;
  std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937(7));
  for (int i = 0; i < 3; ++i) {
    const std::vector<std::string> a = select_shard(paths, Shard{i, 3});
    const std::vector<std::string> b = select_shard(shuffled, Shard{i, 3});
    EXPECT_EQ(std::set<std::string>(a.begin(), a.end()), std::set<std::string>(b.begin(), b.end()));
    EXPECT_FALSE(a.empty());
  }
}

TEST(Shard, SelectKeepsTheGivenOrder) {
  const std::vector<std::string> paths = some_paths(100);
  const std::vector<std::string> picked = select_shard(paths, Shard{1, 2});
  EXPECT_TRUE(std::is_sorted(picked.begin(), picked.end(), [&](const auto& x, const auto& y) {
    return std::find(paths.begin(), paths.end(), x) < std::find(paths.begin(), paths.end(), y);
  }));
  for (const std::string& p : picked) EXPECT_TRUE(in_shard(p, Shard{1, 2})) << p;
}

TEST(ParseShard, ReadsIOverN) {
  EXPECT_EQ(parse_shard("0/4"), (Shard{0, 4}));
  EXPECT_EQ(parse_shard("3/4"), (Shard{3, 4}));
  EXPECT_EQ(parse_shard("0/1"), (Shard{}));
}

TEST(ParseShard, RefusesWhatIsNotAShard) {
  auto message = [](const std::string& text) {
    try {
      parse_shard(text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_EQ(message("x"), "--shard: 'x' is not I/N (e.g. 0/4)");
  EXPECT_EQ(message("1/2x"), "--shard: '1/2x' is not I/N (e.g. 0/4)");
  EXPECT_EQ(message("1/"), "--shard: '1/' is not I/N (e.g. 0/4)");
  EXPECT_EQ(message("3/3"), "--shard: need 0 <= I < N, got 3/3");
  EXPECT_EQ(message("-1/3"), "--shard: need 0 <= I < N, got -1/3");
  EXPECT_EQ(message("0/0"), "--shard: need 0 <= I < N, got 0/0");
}

TEST(ShardFromEnvironment, IsEverythingOutsideAJobArray) {
  EXPECT_EQ(shard_from_environment(fake_environment({})), (Shard{0, 1}));
  EXPECT_EQ(shard_from_environment(fake_environment({{"SLURM_ARRAY_TASK_ID", "2"}})),
            (Shard{0, 1}));
  EXPECT_EQ(shard_from_environment(fake_environment({{"SLURM_ARRAY_TASK_COUNT", "4"}})),
            (Shard{0, 1}));
}

TEST(ShardFromEnvironment, IsTheTaskOfTheArray) {
  EXPECT_EQ(shard_from_environment(
                fake_environment({{"SLURM_ARRAY_TASK_ID", "1"}, {"SLURM_ARRAY_TASK_COUNT", "3"}})),
            (Shard{1, 3}));
  // sbatch --array=4-6: tasks 4, 5, 6 are shards 0, 1, 2.
  for (int task = 4; task <= 6; ++task)
    EXPECT_EQ(
        shard_from_environment(fake_environment({{"SLURM_ARRAY_TASK_ID", std::to_string(task)},
                                                 {"SLURM_ARRAY_TASK_COUNT", "3"},
                                                 {"SLURM_ARRAY_TASK_MIN", "4"}})),
        (Shard{task - 4, 3}));
}

TEST(ShardFromEnvironment, RefusesATaskOutsideTheArray) {
  // --array=1-3 without SLURM_ARRAY_TASK_MIN would make task 3 the shard 3/3.
  EXPECT_THROW(shard_from_environment(fake_environment(
                   {{"SLURM_ARRAY_TASK_ID", "3"}, {"SLURM_ARRAY_TASK_COUNT", "3"}})),
               std::invalid_argument);
}

TEST(ThreadsFromEnvironment, IsEveryCoreOutsideSlurm) {
  EXPECT_EQ(threads_from_environment(fake_environment({})), resolve_threads(0));
  EXPECT_EQ(threads_from_environment(fake_environment({{"SLURM_CPUS_PER_TASK", "3"}})),
            resolve_threads(0));
}

TEST(ThreadsFromEnvironment, IsTheAllotmentInsideASlurmJob) {
  EXPECT_EQ(threads_from_environment(fake_environment({{"SLURM_JOB_ID", "77"}})), 1);
  EXPECT_EQ(threads_from_environment(
                fake_environment({{"SLURM_JOB_ID", "77"}, {"SLURM_CPUS_PER_TASK", "4"}})),
            4);
  EXPECT_EQ(threads_from_environment(
                fake_environment({{"SLURM_JOB_ID", "77"}, {"SLURM_CPUS_PER_TASK", "0"}})),
            1);
}

}  // namespace
}  // namespace grasp
