#include "grasp/batch/batch.hpp"

#include <algorithm>
#include <atomic>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "batch/batch_test_util.hpp"
#include "grasp/common/errors.hpp"

namespace grasp {
namespace {

using testing::ScratchDir;

// Two small shipped meshes and a broken file, planned quickly into `output`.
struct Dataset {
  ScratchDir dir;
  std::string box = testing::shipped_mesh("box.obj");
  std::string cylinder = testing::shipped_mesh("cylinder.obj");
  std::string broken = dir.write("broken.stl", "not a mesh");
  std::string output = dir.path("out.jsonl");

  BatchOptions options(int threads = 1, bool resume = false) const {
    BatchOptions o;
    o.plan = testing::quick_request();
    o.threads = threads;
    o.output = output;
    o.resume = resume;
    return o;
  }
};

std::vector<std::string> lines_of(const std::string& path) {
  std::istringstream in(testing::read_file(path));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The record without the parts that vary between runs: the times.
BatchRecord untimed(BatchRecord r) {
  r.elapsed_s = 0;
  r.line.clear();
  return r;
}

TEST(RunBatch, WritesOneRecordPerMeshAndCountsThem) {
  Dataset d;
  const std::atomic<bool> stop{false};
  std::vector<BatchRecord> seen;
  std::vector<int> done;
  const BatchSummary s = run_batch({d.box, d.broken, d.cylinder}, d.options(), stop,
                                   [&](const BatchRecord& r, const BatchSummary& t) {
                                     seen.push_back(r);
                                     done.push_back(t.ok + t.failed);
                                   });
  EXPECT_EQ(s.objects, 3);
  EXPECT_EQ(s.resumed, 0);
  EXPECT_EQ(s.ok, 2);
  EXPECT_EQ(s.failed, 1);
  EXPECT_FALSE(s.interrupted);
  EXPECT_EQ(s.failures_by_cause,
            (std::vector<std::pair<std::string, int>>{{"malformed or truncated .stl file", 1}}));
  EXPECT_EQ(done, (std::vector<int>{1, 2, 3}));
  ASSERT_EQ(seen.size(), 3u);
  EXPECT_EQ(s.grasps, seen[0].grasps + seen[2].grasps);
  EXPECT_EQ(lines_of(d.output),
            (std::vector<std::string>{seen[0].line, seen[1].line, seen[2].line}));
  EXPECT_EQ(read_complete_records(d.output, false), seen);
}

TEST(RunBatch, GivesTheSameRecordsAtEveryThreadCount) {
  Dataset d;
  const std::atomic<bool> stop{false};
  auto records = [&](int threads) {
    run_batch({d.box, d.broken, d.cylinder}, d.options(threads), stop, nullptr);
    std::vector<BatchRecord> out;
    for (const BatchRecord& r : read_complete_records(d.output, false)) out.push_back(untimed(r));
    std::sort(out.begin(), out.end(),
              [](const BatchRecord& a, const BatchRecord& b) { return a.mesh < b.mesh; });
    return out;
  };
  EXPECT_EQ(records(1), records(3));
}

TEST(RunBatch, ResumeKeepsTheDoneRecordsAndPlansTheRest) {
  Dataset d;
  const std::atomic<bool> stop{false};
  run_batch({d.box}, d.options(), stop, nullptr);
  const std::vector<std::string> first = lines_of(d.output);
  ASSERT_EQ(first.size(), 1u);

  std::vector<std::string> planned;
  const BatchSummary s =
      run_batch({d.box, d.cylinder}, d.options(1, /*resume=*/true), stop,
                [&](const BatchRecord& r, const BatchSummary&) { planned.push_back(r.mesh); });
  EXPECT_EQ(planned, (std::vector<std::string>{d.cylinder}));
  EXPECT_EQ(s.objects, 2);
  EXPECT_EQ(s.resumed, 1);
  EXPECT_EQ(s.ok, 2);
  EXPECT_FALSE(s.interrupted);
  const std::vector<std::string> lines = lines_of(d.output);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], first[0]);
}

TEST(RunBatch, ResumeRedoesATornLastRecord) {
  Dataset d;
  const std::atomic<bool> stop{false};
  run_batch({d.box}, d.options(), stop, nullptr);
  const std::string box_line = lines_of(d.output).at(0);
  d.dir.write("out.jsonl", box_line + "\n" + R"({"mesh": ")" + d.cylinder + R"(", "sta)");

  const BatchSummary s = run_batch({d.box, d.cylinder}, d.options(1, true), stop, nullptr);
  EXPECT_EQ(s.resumed, 1);
  EXPECT_EQ(s.ok, 2);
  const std::vector<BatchRecord> records = read_complete_records(d.output, false);
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0].line, box_line);
  EXPECT_EQ(records[1].mesh, d.cylinder);
  EXPECT_TRUE(records[1].ok());
}

TEST(RunBatch, ResumeCountsOnlyTheListedMeshes) {
  Dataset d;
  const std::atomic<bool> stop{false};
  run_batch({d.box, d.broken}, d.options(), stop, nullptr);
  const BatchSummary s = run_batch({d.box}, d.options(1, true), stop, nullptr);
  EXPECT_EQ(s.objects, 1);
  EXPECT_EQ(s.resumed, 1);
  EXPECT_EQ(s.failed, 0);
  EXPECT_EQ(lines_of(d.output).size(), 2u);  // the other record stays in the file
}

TEST(RunBatch, WithoutResumeStartsTheOutputAgain) {
  Dataset d;
  d.dir.write("out.jsonl", "old content\n");
  const std::atomic<bool> stop{false};
  run_batch({d.box}, d.options(), stop, nullptr);
  ASSERT_EQ(lines_of(d.output).size(), 1u);
  EXPECT_EQ(read_complete_records(d.output, false).at(0).mesh, d.box);
}

TEST(RunBatch, StartsNothingOnceStopped) {
  Dataset d;
  const std::atomic<bool> stop{true};
  int calls = 0;
  const BatchSummary s = run_batch({d.box, d.cylinder}, d.options(2), stop,
                                   [&](const BatchRecord&, const BatchSummary&) { ++calls; });
  EXPECT_EQ(calls, 0);
  EXPECT_TRUE(s.interrupted);
  EXPECT_EQ(s.ok + s.failed, 0);
  EXPECT_EQ(testing::read_file(d.output), "");
}

TEST(RunBatch, FinishesTheObjectInFlightWhenStopped) {
  Dataset d;
  std::atomic<bool> stop{false};
  const BatchSummary s = run_batch({d.box, d.broken, d.cylinder}, d.options(1), stop,
                                   [&](const BatchRecord&, const BatchSummary&) { stop = true; });
  EXPECT_TRUE(s.interrupted);
  EXPECT_EQ(s.ok + s.failed, 1);
  EXPECT_EQ(lines_of(d.output).size(), 1u);
}

TEST(RunBatch, ReportsAnOutputThatCannotBeOpened) {
  Dataset d;
  BatchOptions options = d.options();
  options.output = d.dir.path("no/such/folder/out.jsonl");
  const std::atomic<bool> stop{false};
  EXPECT_THROW(run_batch({d.box}, options, stop, nullptr), OutputError);
}

TEST(RunBatch, RefusesToResumeAFileOfSomethingElse) {
  Dataset d;
  d.dir.write("out.jsonl", "line one\nline two\n");
  const std::atomic<bool> stop{false};
  EXPECT_THROW(run_batch({d.box}, d.options(1, true), stop, nullptr), std::invalid_argument);
  EXPECT_EQ(testing::read_file(d.output), "line one\nline two\n");
}

}  // namespace
}  // namespace grasp
