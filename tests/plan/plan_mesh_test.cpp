// plan_mesh, the struct API that `plan`, `batch` and bindings call: what it
// reports about the mesh and the load, its errors, and thread independence.
#include "grasp/plan/plan_mesh.hpp"

#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "grasp/common/errors.hpp"
#include "grasp/io/plan_json.hpp"

namespace grasp {
namespace {

std::string source(const std::string& rel) { return std::string(GRASP_SOURCE_DIR) + "/" + rel; }

PlanRequest request(const std::string& mesh, int threads = 1) {
  PlanRequest r;
  r.mesh_path = source(mesh);
  r.plan.sampler.candidates = 150;
  r.plan.sampler.seed = 3;
  r.plan.threads = threads;
  r.plan.top = 5;
  return r;
}

TEST(PlanMesh, ReportsTheMeshTheLoadAndTheHand) {
  // meshes/box.obj: a 60 x 40 x 100 mm box centred on the origin (meshes/README.md).
  const MeshPlan p = plan_mesh(request("meshes/box.obj"));
  EXPECT_EQ(p.mesh.format, "obj");
  EXPECT_EQ(p.mesh.triangles, 12u);
  EXPECT_EQ(p.mesh.vertices, 8u);
  EXPECT_TRUE(p.mesh.watertight);
  EXPECT_EQ(p.mesh.sha256.size(), 64u);
  const double volume = (p.mesh.bbox_max_O - p.mesh.bbox_min_O).prod();
  EXPECT_NEAR(p.mesh.volume, volume, 1e-12);
  EXPECT_NEAR(p.load.mass, 1000.0 * volume, 1e-9);
  EXPECT_FALSE(p.load.from_file);
  // The fingers hold the weight: minus mass times gravity, through the centre of mass.
  EXPECT_NEAR(p.load.wrench.force_O.z(), 9.81 * p.load.mass, 1e-12);
  EXPECT_EQ(p.load.wrench.p_OP, p.mesh.center_of_mass_O);
  EXPECT_EQ(p.hand.name, "three-finger");
  EXPECT_TRUE(p.found());
  EXPECT_LE(p.result.grasps.size(), 5u);
  for (size_t i = 1; i < p.result.grasps.size(); ++i)
    EXPECT_GE(p.result.grasps[i - 1].score, p.result.grasps[i].score);
}

TEST(PlanMesh, TwoFingersDefaultToTheParallelJaw) {
  PlanRequest r = request("meshes/box.obj");
  r.plan.sampler.fingers = 2;
  EXPECT_EQ(plan_mesh(r).hand.name, "parallel-jaw");
}

TEST(PlanMesh, AGivenLoadReplacesTheWeight) {
  PlanRequest r = request("meshes/box.obj");
  Wrench w;
  w.force_O = {0, 0, 2};
  w.p_OP.setZero();
  w.couple_O = {0, 0, 0.01};
  r.load = w;
  r.load_source = "twist.json";
  const MeshPlan p = plan_mesh(r);
  EXPECT_TRUE(p.load.from_file);
  EXPECT_EQ(p.load.file, "twist.json");
  EXPECT_TRUE(std::isnan(p.load.mass));
  EXPECT_EQ(p.load.wrench.couple_O, w.couple_O);
}

TEST(PlanMesh, SameResultAtAnyThreadCount) {
  const MeshPlan one = plan_mesh(request("meshes/mug.obj", 1));
  const MeshPlan two = plan_mesh(request("meshes/mug.obj", 2));
  ASSERT_EQ(one.result.grasps.size(), two.result.grasps.size());
  for (size_t g = 0; g < one.result.grasps.size(); ++g) {
    EXPECT_EQ(one.result.grasps[g].candidate, two.result.grasps[g].candidate);
    EXPECT_EQ(one.result.grasps[g].score, two.result.grasps[g].score);
  }
  EXPECT_EQ(one.result.stats.rejected, two.result.stats.rejected);
}

TEST(PlanMesh, BadInputThrowsInputErrorsThatNameTheProblem) {
  PlanRequest r = request("meshes/box.obj");
  r.plan.sampler.fingers = 6;
  EXPECT_THROW(plan_mesh(r), InputError);
  r = request("meshes/box.obj");
  r.plan.sampler.fingers = 2;
  r.hand = hand_preset("three-finger");  // takes 3 to 5
  try {
    plan_mesh(r);
    FAIL() << "a 3-5 finger hand planned 2 fingers";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("takes 3 to 5 fingers"), std::string::npos) << e.what();
  }
  r = request("meshes/box.obj");
  r.units = "furlong";
  EXPECT_THROW(plan_mesh(r), InputError);
  EXPECT_THROW(plan_mesh(request("meshes/no_such_mesh.obj")), std::invalid_argument);
}

TEST(PlanJson, WritesWhatTheStructHolds) {
  const MeshPlan p = plan_mesh(request("meshes/box.obj"));
  const nlohmann::ordered_json j = plan_json(p);
  EXPECT_EQ(j["mesh"]["sha256"], p.mesh.sha256);
  EXPECT_EQ(j["mesh"]["triangles"], p.mesh.triangles);
  EXPECT_EQ(j["load"]["source"], "weight");
  EXPECT_EQ(j["hand"]["fingers"], 3);
  EXPECT_EQ(j["settings"]["seed"], 3);
  EXPECT_EQ(j["stats"]["returned"], p.result.grasps.size());
  ASSERT_EQ(j["grasps"].size(), p.result.grasps.size());
  EXPECT_EQ(j["grasps"][0]["rank"], 1);
  EXPECT_EQ(j["grasps"][0]["score"].get<double>(), p.result.grasps[0].score);
  EXPECT_EQ(j["grasps"][0]["contacts"][1]["position"][2].get<double>(),
            p.result.grasps[0].fingers[1].p_OC.z());
  EXPECT_FALSE(j["stats"].contains("why_none"));
}

}  // namespace
}  // namespace grasp
