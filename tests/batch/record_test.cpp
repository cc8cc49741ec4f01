#include "grasp/batch/record.hpp"

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "batch/batch_test_util.hpp"
#include "grasp/batch/batch.hpp"
#include "grasp/io/plan_json.hpp"

namespace grasp {
namespace {

using nlohmann::ordered_json;
using testing::ScratchDir;

std::vector<std::string> keys(const ordered_json& j) {
  std::vector<std::string> out;
  for (const auto& item : j.items()) out.push_back(item.key());
  return out;
}

const std::string kOkLine =
    R"({"mesh":"a.obj","status":"ok","elapsed_s":0.25,"warnings":[],"mesh_info":{"triangles":12},)"
    R"("stats":{"holding":4},"grasps":[{"score":0.75,"strategy":"symmetric"},{"score":0.5}]})";
const std::string kErrorLine =
    R"({"mesh":"b \"x\".stl","status":"error","error":"b \"x\".stl: cannot open: gone",)"
    R"("error_cause":"cannot open","error_kind":"invalid_input","elapsed_s":0.125})";
const std::string kNoGraspLine =
    R"({"mesh":"c.obj","status":"ok","elapsed_s":1,"mesh_info":{"triangles":8},)"
    R"("stats":{"holding":0},"grasps":[]})";

TEST(ReadCompleteRecords, AMissingFileHasNone) {
  ScratchDir dir;
  EXPECT_TRUE(read_complete_records(dir.path("none.jsonl"), true).empty());
  EXPECT_FALSE(std::filesystem::exists(dir.path("none.jsonl")));
}

TEST(ReadCompleteRecords, ReadsTheFieldsOfEachRecord) {
  ScratchDir dir;
  const std::string file = dir.write("r.jsonl", kOkLine + "\n" + kErrorLine + "\n");
  const std::vector<BatchRecord> records = read_complete_records(file, false);
  ASSERT_EQ(records.size(), 2u);
  const BatchRecord& ok = records[0];
  EXPECT_EQ(ok.mesh, "a.obj");
  EXPECT_TRUE(ok.ok());
  EXPECT_EQ(ok.elapsed_s, 0.25);
  EXPECT_EQ(ok.triangles, 12u);
  EXPECT_EQ(ok.grasps, 2);
  EXPECT_EQ(ok.holding, 4);
  EXPECT_EQ(ok.best_score, 0.75);
  EXPECT_EQ(ok.best_strategy, "symmetric");
  EXPECT_EQ(ok.error, "");
  EXPECT_EQ(ok.line, kOkLine);
  const BatchRecord& bad = records[1];
  EXPECT_FALSE(bad.ok());
  EXPECT_EQ(bad.error, "b \"x\".stl: cannot open: gone");
  EXPECT_EQ(bad.error_cause, "cannot open");
  EXPECT_EQ(bad.error_kind, "invalid_input");
  EXPECT_EQ(bad.grasps, 0);
  EXPECT_FALSE(bad.best_score.has_value());
  EXPECT_EQ(bad.line, kErrorLine);
}

TEST(ReadCompleteRecords, DropsATornLastLineAndCutsItWhenAsked) {
  ScratchDir dir;
  const std::string good = kOkLine + "\n" + kErrorLine + "\n";
  const std::string file = dir.write("torn.jsonl", good + R"({"mesh": "c.obj", "status": "o)");
  EXPECT_EQ(read_complete_records(file, false).size(), 2u);
  EXPECT_GT(std::filesystem::file_size(file), good.size());  // left alone
  EXPECT_EQ(read_complete_records(file, true).size(), 2u);
  EXPECT_EQ(testing::read_file(file), good);
}

TEST(ReadCompleteRecords, DropsACompleteLastLineThatIsNoRecord) {
  ScratchDir dir;
  const std::string file = dir.write("tail.jsonl", kOkLine + "\n" + R"({"status": "ok"})" + "\n");
  EXPECT_EQ(read_complete_records(file, true).size(), 1u);
  EXPECT_EQ(testing::read_file(file), kOkLine + "\n");
}

TEST(ReadCompleteRecords, RefusesABadLineInTheMiddle) {
  ScratchDir dir;
  const std::string file = dir.write("mid.jsonl", kOkLine + "\nnot json\n" + kErrorLine + "\n");
  try {
    read_complete_records(file, true);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              file + ": line 2 is not a grasp batch record; is this the right file?");
  }
  EXPECT_EQ(testing::read_file(file), kOkLine + "\nnot json\n" + kErrorLine + "\n");
}

TEST(RecordsCsv, HasAHeaderAndOneRowPerRecord) {
  ScratchDir dir;
  const std::string file =
      dir.write("r.jsonl", kOkLine + "\n" + kErrorLine + "\n" + kNoGraspLine + "\n");
  EXPECT_EQ(records_csv(read_complete_records(file, false)),
            "mesh,status,error,elapsed_s,triangles,grasps,holding,best_score,best_strategy\n"
            "\"a.obj\",ok,\"\",0.25,12,2,4,0.75,symmetric\n"
            "\"b \"\"x\"\".stl\",error,\"b \"\"x\"\".stl: cannot open: gone\",0.125,,,,,\n"
            "\"c.obj\",ok,\"\",1,8,0,0,,\n");
}

TEST(SummaryJson, HasTheDocumentedKeysInOrder) {
  BatchSummary s;
  s.objects = 5;
  s.resumed = 1;
  s.ok = 2;
  s.no_grasp = 1;
  s.failed = 2;
  s.grasps = 30;
  s.seconds = 1.5;
  s.failures_by_cause = {{"cannot open", 1}, {"not closed", 1}};
  const std::string text = summary_json(s);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  const ordered_json j = ordered_json::parse(text);
  EXPECT_EQ(keys(j),
            (std::vector<std::string>{"objects", "resumed", "ok", "no_grasp", "failed",
                                      "failed_by_cause", "grasps", "interrupted", "seconds"}));
  EXPECT_EQ(j["failed_by_cause"], (ordered_json{{"cannot open", 1}, {"not closed", 1}}));
  EXPECT_EQ(j["objects"], 5);
  EXPECT_EQ(j["no_grasp"], 1);
  EXPECT_EQ(j["interrupted"], false);
  EXPECT_EQ(j["seconds"], 1.5);
}

TEST(PlanRecord, RecordsAMeshThatCannotBePlanned) {
  ScratchDir dir;
  PlanRequest request = testing::quick_request();
  request.mesh_path = dir.write("broken.stl", "not a mesh");
  const BatchRecord r = plan_record(request);
  EXPECT_FALSE(r.ok()) << r;
  EXPECT_EQ(r.mesh, request.mesh_path);
  EXPECT_EQ(r.error_kind, "invalid_input");
  EXPECT_EQ(r.error.rfind(request.mesh_path + ": ", 0), 0u) << r.error;
  EXPECT_EQ(r.error_cause, "malformed or truncated .stl file");
  const ordered_json j = ordered_json::parse(r.line);
  EXPECT_EQ(keys(j), (std::vector<std::string>{"mesh", "status", "error", "error_cause",
                                               "error_kind", "elapsed_s"}));
  EXPECT_EQ(j["status"], "error");
  EXPECT_EQ(j["elapsed_s"], r.elapsed_s);
}

TEST(PlanRecord, HoldsWhatGraspPlanPrints) {
  PlanRequest request = testing::quick_request();
  request.mesh_path = testing::shipped_mesh("box.obj");
  request.plan.threads = 1;
  const BatchRecord r = plan_record(request);
  ASSERT_TRUE(r.ok()) << r;
  const ordered_json j = ordered_json::parse(r.line);
  EXPECT_EQ(keys(j),
            (std::vector<std::string>{"mesh", "status", "elapsed_s", "warnings", "mesh_info",
                                      "load", "hand", "settings", "stats", "grasps"}));
  ordered_json plan = plan_json(plan_mesh(request));
  EXPECT_EQ(j["mesh_info"], plan["mesh"]);
  for (const char* key : {"load", "hand", "settings", "grasps"})
    EXPECT_EQ(j[key], plan[key]) << key;
  EXPECT_EQ(r.triangles, 12u);
  EXPECT_EQ(r.grasps, static_cast<int>(plan["grasps"].size()));
  EXPECT_EQ(r.holding, plan["stats"]["holding"].get<int>());
  ASSERT_GT(r.grasps, 0);
  EXPECT_EQ(r.best_score, plan["grasps"][0]["score"].get<double>());
  EXPECT_EQ(r.best_strategy, plan["grasps"][0]["strategy"].get<std::string>());
}

}  // namespace
}  // namespace grasp
