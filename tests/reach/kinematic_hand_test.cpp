// Kinematic hands: forward kinematics against hand-computed poses, the whole-hand
// inverse kinematics on random reachable postures (checked by forward kinematics),
// and the hand-file errors.

#include "grasp/reach/kinematic_hand.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "grasp/common/errors.hpp"
#include "grasp/common/random.hpp"
#include "grasp/io/urdf_hand.hpp"

namespace grasp {
namespace {

namespace fs = std::filesystem;
using Eigen::Isometry3d;
using Eigen::Vector3d;
using Eigen::VectorXd;

fs::path hands_dir() { return fs::path(GRASP_SOURCE_DIR) / "hands"; }

std::shared_ptr<const KinematicHand> shipped(const std::string& name) {
  return load_kinematic_hand((hands_dir() / (name + ".grasp.json")).string());
}

TEST(KinematicHand, TheJawsPadsAreWhereTheDatasheetPutsThem) {
  const auto hand = shipped("parallel-jaw");
  ASSERT_EQ(hand->dofs(), 1);  // finger_joint2 mimics finger_joint1
  ASSERT_EQ(hand->fingers.size(), 2u);
  VectorXd q(1);
  q << 0.02;
  std::vector<Isometry3d> X_RL;
  forward_kinematics(*hand, q, &X_RL);
  // Each finger 0.0584 above the flange, moved 0.02 along +-y; the pad face centre
  // 0.045 further out: the TCP height 0.1034.
  const FingertipState left = fingertip_state(*hand, X_RL, 0);
  const FingertipState right = fingertip_state(*hand, X_RL, 1);
  EXPECT_LT((left.p_R - Vector3d(0, 0.02, 0.1034)).norm(), 1e-12) << left.p_R.transpose();
  EXPECT_LT((right.p_R - Vector3d(0, -0.02, 0.1034)).norm(), 1e-12) << right.p_R.transpose();
  EXPECT_LT((left.normal_R - Vector3d(0, -1, 0)).norm(), 1e-12);
  // d p / d q: each pad moves along its own side.
  EXPECT_LT((left.J.col(0) - Vector3d(0, 1, 0)).norm(), 1e-12);
  EXPECT_LT((right.J.col(0) - Vector3d(0, -1, 0)).norm(), 1e-12);
  EXPECT_LT((hand->X_RT.translation() - Vector3d(0, 0, 0.1034)).norm(), 1e-12);
  // 70 N per finger joint: the pad pushes 70 N along its normal.
  EXPECT_NEAR(finger_force_limit(*hand, X_RL, 0, Vector3d(0, -1, 0)), 70.0, 1e-9);
}

TEST(KinematicHand, ARevoluteChainMatchesItsPlanarGeometry) {
  // The three-finger hand's f3 at spread-free knuckle k and distal d: the
  // Jacobian equals a central difference of the forward kinematics.
  const auto hand = shipped("three-finger");
  std::mt19937_64 rng(3);
  const VectorXd lo = hand->lower(), hi = hand->upper();
  for (int trial = 0; trial < 50; ++trial) {
    VectorXd q(hand->dofs());
    for (int d = 0; d < hand->dofs(); ++d) q[d] = lo[d] + uniform01(rng) * (hi[d] - lo[d]);
    std::vector<Isometry3d> X;
    forward_kinematics(*hand, q, &X);
    for (int f = 0; f < 3; ++f) {
      const FingertipState s = fingertip_state(*hand, X, f);
      for (int d = 0; d < hand->dofs(); ++d) {
        const double h = 1e-6;
        VectorXd a = q, b = q;
        a[d] += h;
        b[d] -= h;
        std::vector<Isometry3d> Xa, Xb;
        forward_kinematics(*hand, a, &Xa);
        forward_kinematics(*hand, b, &Xb);
        const Vector3d numeric =
            (fingertip_state(*hand, Xa, f).p_R - fingertip_state(*hand, Xb, f).p_R) / (2 * h);
        EXPECT_LT((numeric - s.J.col(d)).norm(), 1e-6) << "finger " << f << " dof " << d;
      }
    }
  }
}

// Random postures inside the limits, the palm placed at random: the IK from the
// mid posture and a palm pose 1 cm and a few degrees off finds a posture whose
// fingertips (by forward kinematics) are within 1e-6 m of the targets.
void expect_ik_finds(const std::string& name, int trials, double min_found) {
  const auto hand = shipped(name);
  std::mt19937_64 rng(11);
  const VectorXd lo = hand->lower(), hi = hand->upper();
  const int n = static_cast<int>(hand->fingers.size());
  int found = 0;
  for (int trial = 0; trial < trials; ++trial) {
    VectorXd q(hand->dofs());
    for (int d = 0; d < hand->dofs(); ++d)
      q[d] = lo[d] + (0.2 + 0.6 * uniform01(rng)) * (hi[d] - lo[d]);
    Isometry3d X_OR = Isometry3d::Identity();
    X_OR.translation() = Vector3d(uniform01(rng), uniform01(rng), uniform01(rng)) * 0.1;
    std::vector<Isometry3d> X;
    forward_kinematics(*hand, q, &X);
    std::vector<Vector3d> targets(n);
    std::vector<int> assignment(n);
    for (int f = 0; f < n; ++f) {
      targets[f] = X_OR * fingertip_state(*hand, X, f).p_R;
      assignment[f] = f;
    }
    Isometry3d guess = X_OR;
    guess.translation() += Vector3d(0.01, -0.005, 0.005);
    guess.linear() = Eigen::AngleAxisd(0.05, Vector3d(1, 1, 0).normalized()).toRotationMatrix();
    const VectorXd q_mid = 0.5 * (hand->q_open + hand->q_closed);
    const HandIkResult ik = solve_hand_ik(*hand, targets.data(), assignment.data(), n, guess, q_mid);
    if (!ik.converged) continue;
    ++found;
    std::vector<Isometry3d> Xs;
    forward_kinematics(*hand, ik.q, &Xs);
    for (int f = 0; f < n; ++f)
      EXPECT_LT((ik.X_OR * fingertip_state(*hand, Xs, f).p_R - targets[f]).norm(), 1e-6);
    EXPECT_TRUE((ik.q.array() >= lo.array()).all() && (ik.q.array() <= hi.array()).all());
  }
  EXPECT_GE(found, min_found * trials) << name << ": found " << found << " of " << trials;
}

TEST(KinematicHand, InverseKinematicsReachesRandomPostures) {
  expect_ik_finds("parallel-jaw", 200, 0.99);
  expect_ik_finds("three-finger", 200, 0.9);
  expect_ik_finds("four-finger", 100, 0.8);
}

// A hand file pair in a scratch folder, with one element changed.
class BadHand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("kinematic_hand_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& urdf, const std::string& description) {
    std::ofstream(dir_ / "h.urdf") << urdf;
    std::ofstream(dir_ / "h.grasp.json") << description;
    return (dir_ / "h.grasp.json").string();
  }
  void expect_error(const std::string& urdf, const std::string& description, const std::string& what) {
    const std::string path = write(urdf, description);
    try {
      load_kinematic_hand(path);
      FAIL() << "accepted; wanted '" << what << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  }
  fs::path dir_;
};

const char* kUrdf = R"(<robot name="h">
  <link name="palm"><collision><geometry><box size="0.05 0.05 0.01"/></geometry></collision></link>
  <link name="a"><collision><geometry><box size="0.01 0.01 0.05"/></geometry></collision></link>
  <link name="b"><collision><geometry><sphere radius="0.01"/></geometry></collision></link>
  <joint name="ja" type="prismatic"><parent link="palm"/><child link="a"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="10" velocity="1"/></joint>
  <joint name="jb" type="prismatic"><parent link="palm"/><child link="b"/><axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" effort="10" velocity="1"/>MIMIC</joint>
</robot>)";

std::string urdf(const std::string& mimic = "<mimic joint=\"ja\"/>") {
  std::string s = kUrdf;
  return s.replace(s.find("MIMIC"), 5, mimic);
}

std::string description(const std::string& tip_a = "a", const std::string& extra = "") {
  return R"({"urdf": "h.urdf", "palm_link": "palm", "flange": {"link": "palm"},
  "tcp": {"link": "palm", "xyz": [0, 0, 0.05]},
  "fingers": [
    {"base_link": "palm", "tip_link": ")" +
         tip_a + R"(", "tip": {"type": "sphere", "center": [0, 0, 0], "radius": 0.01, "normal": [0, -1, 0], "max_angle_deg": 60}},
    {"base_link": "palm", "tip_link": "b", "tip": {"type": "sphere", "center": [0, 0, 0], "radius": 0.01, "normal": [0, 1, 0], "max_angle_deg": 60}}],
  "open": {"ja": 0.04}, "closed": {"ja": 0})" +
         extra + "}";
}

TEST_F(BadHand, AGoodFileLoads) {
  const auto hand = load_kinematic_hand(write(urdf(), description()));
  EXPECT_EQ(hand->dofs(), 1);
  EXPECT_EQ(hand->joints[1].dof, 0);  // the mimic follows ja
}

TEST_F(BadHand, EachErrorNamesTheFileAndElement) {
  expect_error(urdf(), description("nosuch"), "fingers[0].tip_link: no link 'nosuch'");
  std::string no_limit = urdf();
  no_limit.replace(no_limit.find("<limit"), no_limit.find("</joint>") - no_limit.find("<limit"), "");
  expect_error(no_limit, description(), "h.urdf");  // liburdfdom: a prismatic joint needs limits
  std::string cycle = urdf();
  cycle.replace(cycle.find("<axis xyz=\"0 1 0\"/>"), 19, "<axis xyz=\"0 1 0\"/><mimic joint=\"jb\"/>");
  expect_error(cycle, description(), "mimic cycle");
  std::string mesh = urdf();
  mesh.replace(mesh.find("<sphere radius=\"0.01\"/>"), 23, "<mesh filename=\"package://x/missing.stl\"/>");
  expect_error(mesh, description(), "link 'b': mesh 'package://x/missing.stl' not found");
  expect_error(urdf(), description("palm"), "fingers[0]: no moving joint");
  // A chain that does not connect: tip link b is not below base link a.
  std::string d = description();
  d.replace(d.find("\"base_link\": \"palm\", \"tip_link\": \"b\""), 36, "\"base_link\": \"a\", \"tip_link\": \"b\"");
  expect_error(urdf(), d, "the chain does not connect");
  std::string zero_effort = urdf();
  zero_effort.replace(zero_effort.find("effort=\"10\""), 11, "effort=\"0\"");
  expect_error(zero_effort, description(), "joint 'ja': <limit> effort is 0");
  expect_error(urdf(), description("a", ", \"colour\": 1"), "colour: not a field here");
  std::string out_of_limits = description();
  out_of_limits.replace(out_of_limits.find("\"ja\": 0.04"), 10, "\"ja\": 0.5");
  expect_error(urdf(), out_of_limits, "open.ja: 0.5 is outside its limits");
}

}  // namespace
}  // namespace grasp
