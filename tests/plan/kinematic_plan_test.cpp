// Planning with URDF hands: the closing strategy's candidates, the grasps'
// postures (checked by forward kinematics and FCL distance, apart from the
// planner's own acceptance), determinism across thread counts.

#include <filesystem>
#include <random>

#include <gtest/gtest.h>

#include "grasp/io/hand_json.hpp"
#include "grasp/plan/planner.hpp"
#include "grasp/reach/hand_collision.hpp"
#include "plan/kinematic_reach.hpp"
#include "support/test_meshes.hpp"

namespace grasp {
namespace {

using Eigen::Vector3d;

HandModel shipped(const std::string& name) {
  return load_hand((std::filesystem::path(GRASP_SOURCE_DIR) / "hands" / (name + ".grasp.json")).string());
}

Wrench weight(double mass) {
  Wrench w;
  w.force_O = Vector3d(0, 0, 9.81 * mass);
  w.p_OP = Vector3d::Zero();
  return w;
}

TEST(Closing, TheHandClosesItsFingersOntoTheSurface) {
  const HandModel hand = shipped("three-finger");
  ASSERT_TRUE(can_close(*hand.kinematic));
  EXPECT_FALSE(can_close(*shipped("parallel-jaw").kinematic));  // one mimic-coupled dof
  const TriangleMesh mesh = testing::uv_sphere(0.04, 48, 24);
  const Surface surface(mesh);
  int attempts = 0;
  const std::vector<ClosingCandidate> made =
      closing_candidates(*hand.kinematic, surface, 50, 3, 1, &attempts);
  ASSERT_GT(made.size(), 25u) << "of " << attempts << " attempts";
  for (const ClosingCandidate& c : made) {
    EXPECT_EQ(c.set.strategy, Strategy::kClosing);
    std::vector<Eigen::Isometry3d> X_RL;
    forward_kinematics(*hand.kinematic, c.q, &X_RL);
    for (int f = 0; f < 3; ++f) {
      // Each tip rests a clearance off the sphere, and its contact is on the sphere.
      const Vector3d centre = c.X_OR * fingertip_state(*hand.kinematic, X_RL, f).p_R;
      // (sphere radius 0.04, tip radius 0.01; the facets sag by under 0.1 mm)
      EXPECT_NEAR(centre.norm() - 0.05, hand.kinematic->clearance, 2e-4);
      EXPECT_NEAR(c.set.points[f].p_OS.norm(), 0.04, 1e-3);
    }
    EXPECT_TRUE((c.q.array() >= hand.kinematic->lower().array()).all());
    EXPECT_TRUE((c.q.array() <= hand.kinematic->upper().array()).all());
  }
  // The same seed gives the same candidates at any thread count.
  int again = 0;
  const std::vector<ClosingCandidate> two = closing_candidates(*hand.kinematic, surface, 50, 3, 2, &again);
  ASSERT_EQ(two.size(), made.size());
  for (size_t i = 0; i < made.size(); ++i) EXPECT_EQ(two[i].q, made[i].q);
}

TEST(KinematicPlan, GraspsTouchTheirContactsWithinLimitsAndFreeOfTheObject) {
  for (const char* name : {"parallel-jaw", "three-finger", "four-finger"}) {
    const HandModel hand = shipped(name);
    const int n = hand.min_fingers;
    const TriangleMesh mesh = testing::centered_box(Vector3d(0.06, 0.04, 0.1));  // meshes/box.obj
    const Surface surface(mesh);
    const Reachability reach(surface, hand);
    const HandCollision collision(mesh, *hand.kinematic);
    PlanOptions o;
    o.sampler.fingers = n;
    o.sampler.candidates = 1000;
    o.top = 5;
    o.threads = 1;
    const PlanResult r = plan_grasps(surface, reach, weight(0.05), Vector3d::Zero(), o, &collision);
    ASSERT_FALSE(r.grasps.empty()) << name;
    for (const PlannedGrasp& g : r.grasps) {
      ASSERT_TRUE(g.kinematic.valid) << name;
      HandPostureO p{g.kinematic.X_OR, g.kinematic.q};
      EXPECT_EQ(collision.link_hitting_object(p), -1) << name;
      EXPECT_FALSE(collision.fingers_collide(p)) << name;
      EXPECT_GT(collision.object_distance(p), 0.0) << name;
      std::vector<Eigen::Isometry3d> X_RL;
      forward_kinematics(*hand.kinematic, g.kinematic.q, &X_RL);
      for (int k = 0; k < n; ++k) {
        const int f = g.kinematic.finger[k];
        const Vector3d tip = g.kinematic.X_OR * fingertip_state(*hand.kinematic, X_RL, f).p_R;
        const Vector3d want = fingertip_target(*hand.kinematic, f, g.fingers[k].p_OC, g.fingers[k].normal_O);
        EXPECT_LT((tip - want).norm(), 1e-5) << name;
      }
      EXPECT_TRUE((g.kinematic.q.array() >= hand.kinematic->lower().array() - 1e-12).all()) << name;
      EXPECT_TRUE((g.kinematic.q.array() <= hand.kinematic->upper().array() + 1e-12).all()) << name;
      EXPECT_LE(g.kinematic.effort_ratio, g.assessment.holds ? 1.0 + 1e-9 : 1e300) << name;
    }
    // Deterministic at any thread count.
    o.threads = 2;
    const PlanResult r2 = plan_grasps(surface, reach, weight(0.05), Vector3d::Zero(), o, &collision);
    ASSERT_EQ(r2.grasps.size(), r.grasps.size()) << name;
    for (size_t i = 0; i < r.grasps.size(); ++i) {
      EXPECT_EQ(r2.grasps[i].candidate, r.grasps[i].candidate) << name;
      EXPECT_EQ(r2.grasps[i].kinematic.q, r.grasps[i].kinematic.q) << name;
    }
  }
}

}  // namespace
}  // namespace grasp
