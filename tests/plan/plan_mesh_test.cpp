// plan_mesh, the struct API that `plan`, `batch` and bindings call: what it
// reports about the mesh and the load, its errors, and thread independence.
#include "grasp/plan/plan_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "grasp/common/errors.hpp"
#include "grasp/io/plan_json.hpp"
#include "grasp/mesh/mesh.hpp"
#include "support/scratch_dir.hpp"
#include "support/test_meshes.hpp"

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
  EXPECT_EQ(p.hand.name, "fingertips");
  EXPECT_TRUE(p.found());
  EXPECT_LE(p.result.grasps.size(), 5u);
  for (size_t i = 1; i < p.result.grasps.size(); ++i)
    EXPECT_GE(p.result.grasps[i - 1].score, p.result.grasps[i].score);
}

TEST(PlanMesh, TwoFingersDefaultToTheTwoFingerFingertipModel) {
  PlanRequest r = request("meshes/box.obj");
  r.plan.sampler.fingers = 2;
  EXPECT_EQ(plan_mesh(r).hand.name, "fingertips-2");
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
  r.hand = hand_preset("fingertips");  // takes 3 to 5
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

/// A request for a mesh written to the scratch folder as OBJ.
PlanRequest request_for(const TriangleMesh& mesh, const testing::ScratchDir& dir) {
  const std::string path = dir.path("mesh.obj");
  save_mesh(mesh, path);
  PlanRequest r = request("");
  r.mesh_path = path;
  return r;
}

bool any_warning_has(const MeshPlan& p, const std::string& text) {
  return std::any_of(p.warnings.begin(), p.warnings.end(),
                     [&](const std::string& w) { return w.find(text) != std::string::npos; });
}

TEST(PlanMesh, APinchedClosedMeshHasItsSolidsMassProperties) {
  // Two boxes touching at one vertex, some faces flipped: closed, not manifold.
  const Eigen::Vector3d lo(-0.03, -0.02, -0.05), corner(0.03, 0.02, 0.05), hi(0.07, 0.05, 0.09);
  TriangleMesh m = testing::boxes_sharing_a_corner(lo, corner, hi);
  testing::flip_triangles(&m, {0, 7, 12, 13, 14, 15, 16, 17, 18, 19});
  const testing::ScratchDir dir;
  const MeshPlan p = plan_mesh(request_for(m, dir));  // no --com, no --mass
  EXPECT_TRUE(p.mesh.closed);
  EXPECT_FALSE(p.mesh.watertight);
  EXPECT_TRUE(p.mesh.reoriented);
  EXPECT_EQ(p.mesh.holes_filled, 0u);
  EXPECT_EQ(p.mesh.components, 2);
  const double v1 = (corner - lo).prod(), v2 = (hi - corner).prod();
  const Eigen::Vector3d com = (v1 * 0.5 * (lo + corner) + v2 * 0.5 * (corner + hi)) / (v1 + v2);
  EXPECT_NEAR(p.mesh.volume, v1 + v2, 1e-12 * (v1 + v2));
  EXPECT_LT((p.mesh.center_of_mass_O - com).norm(), 1e-12);
  EXPECT_NEAR(p.load.mass, 1000.0 * (v1 + v2), 1e-9);
  EXPECT_EQ(p.load.wrench.p_OP, p.mesh.center_of_mass_O);
  EXPECT_FALSE(any_warning_has(p, "not closed"));
  const nlohmann::ordered_json j = plan_json(p);
  EXPECT_EQ(j["mesh"]["watertight"], false);
  EXPECT_EQ(j["mesh"]["holes_filled"], 0);
  EXPECT_NEAR(j["mesh"]["volume"].get<double>(), v1 + v2, 1e-12 * (v1 + v2));
}

// The 60 x 40 x 100 mm box about (0.01, 0, 0.05) without its -y and +y faces.
const Eigen::Vector3d kBoxCentre(0.01, 0.0, 0.05), kBoxSize(0.06, 0.04, 0.1);
TriangleMesh box_with_two_holes() {
  TriangleMesh box = testing::centered_box(kBoxSize);
  for (auto& v : box.vertices) v += kBoxCentre;
  return testing::without_triangles(box, {4, 5, 6, 7});
}

TEST(PlanMesh, AnOpenMeshsMassPropertiesAreEstimatedByFillingItsHoles) {
  const testing::ScratchDir dir;
  const MeshPlan p = plan_mesh(request_for(box_with_two_holes(), dir));
  EXPECT_FALSE(p.mesh.closed);
  EXPECT_FALSE(p.mesh.watertight);
  EXPECT_EQ(p.mesh.holes_filled, 2u);
  EXPECT_EQ(p.mesh.triangles, 8u);  // the plan's surface is the original
  const double volume = kBoxSize.prod();
  EXPECT_NEAR(p.mesh.volume, volume, 1e-12 * volume);
  EXPECT_LT((p.mesh.center_of_mass_O - kBoxCentre).norm(), 1e-12);
  EXPECT_NEAR(p.load.mass, 1000.0 * volume, 1e-9);
  EXPECT_TRUE(any_warning_has(p, "an estimate from the solid with its 2 holes filled"))
      << p.warnings[0];
  EXPECT_TRUE(any_warning_has(p, "--com X,Y,Z and --mass KG"));
  const nlohmann::ordered_json j = plan_json(p);
  EXPECT_EQ(j["mesh"]["holes_filled"], 2);
  EXPECT_NEAR(j["mesh"]["volume"].get<double>(), volume, 1e-12 * volume);
  // No grasp touches a patch: every contact lies on a face of the open box.
  for (const auto& g : p.result.grasps)
    for (int i = 0; i < g.n; ++i) {
      const Eigen::Vector3d d = g.fingers[i].p_OC - kBoxCentre;
      EXPECT_GT(std::abs(d.y() - 0.02), 1e-9) << "contact on the filled +y face";
      EXPECT_GT(std::abs(d.y() + 0.02), 1e-9) << "contact on the filled -y face";
    }
}

TEST(PlanMesh, GivenComAndMassWinOverFilling) {
  const testing::ScratchDir dir;
  PlanRequest r = request_for(box_with_two_holes(), dir);
  r.com_O = Eigen::Vector3d(0.012, 0.001, 0.04);
  r.mass = 0.3;
  const MeshPlan p = plan_mesh(r);
  EXPECT_EQ(p.mesh.holes_filled, 0u);
  EXPECT_TRUE(std::isnan(p.mesh.volume));
  EXPECT_EQ(p.mesh.center_of_mass_O, *r.com_O);
  EXPECT_EQ(p.load.mass, 0.3);
  EXPECT_EQ(p.load.wrench.p_OP, *r.com_O);
  EXPECT_TRUE(plan_json(p)["mesh"]["volume"].is_null());
  // Either alone: the other comes from the filled solid.
  r.mass.reset();
  const MeshPlan com_only = plan_mesh(r);
  EXPECT_EQ(com_only.mesh.holes_filled, 2u);
  EXPECT_EQ(com_only.mesh.center_of_mass_O, *r.com_O);
  EXPECT_NEAR(com_only.load.mass, 1000.0 * kBoxSize.prod(), 1e-9);
  r.com_O.reset();
  r.mass = 0.3;
  const MeshPlan mass_only = plan_mesh(r);
  EXPECT_EQ(mass_only.load.mass, 0.3);
  EXPECT_LT((mass_only.mesh.center_of_mass_O - kBoxCentre).norm(), 1e-12);
}

TEST(PlanMesh, AnOpenMeshThatFillsToNoSolidNeedsComAndMass) {
  TriangleMesh sheet;  // a flat square: filled, its two sides cancel
  sheet.vertices = {{0, 0, 0}, {0.05, 0, 0}, {0.05, 0.05, 0}, {0, 0.05, 0}};
  sheet.triangles = {{0, 1, 2}, {0, 2, 3}};
  const testing::ScratchDir dir;
  const PlanRequest r = request_for(sheet, dir);
  try {
    plan_mesh(r);
    FAIL() << "a flat sheet got mass properties";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(r.mesh_path + ": open mesh"), std::string::npos) << what;
    EXPECT_NE(what.find("--com X,Y,Z and --mass"), std::string::npos) << what;
  }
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
