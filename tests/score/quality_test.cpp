// Force closure and the Ferrari-Canny epsilon (qhull) against cases whose answer
// is known, and against the support function of the primitive wrenches.
#include "grasp/score/quality.hpp"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "grasp/common/frames.hpp"
#include "grasp/common/math.hpp"

namespace grasp {
namespace {

using Eigen::Vector3d;

Contact contact(const Vector3d& p, const Vector3d& normal, double mu) {
  Contact c;
  c.p_OC = p;
  c.normal_O = normal.normalized();
  c.mu = mu;
  return c;
}

// Three fingers on the flats of the paper's hex nut (25 mm out, 120 degrees apart).
std::vector<Contact> hex_nut(double mu) {
  std::vector<Contact> cs;
  for (int k = 0; k < 3; ++k) {
    const double a = -kPi / 6 + k * 2 * kPi / 3;
    const Vector3d n(std::cos(a), std::sin(a), 0);
    cs.push_back(contact(0.025 * n, n, mu));
  }
  return cs;
}

QualityOptions options(double length = 0.03, double torsion = 0.0) {
  QualityOptions o;
  o.torque_length = length;
  o.torsion = torsion;
  return o;
}

TEST(GraspQuality, ThreeFingersAroundANutAreForceClosure) {
  const auto cs = hex_nut(0.5);
  const GraspQuality q = grasp_quality(cs.data(), 3, Vector3d::Zero(), options());
  EXPECT_TRUE(q.force_closure);
  EXPECT_GT(q.epsilon, 0.0);
  EXPECT_LT(q.epsilon, 1.0);  // a unit total normal force cannot resist more than 1 N
}

TEST(GraspQuality, TwoPointContactsCannotResistTheirOwnAxisButSoftOnesCan) {
  const std::vector<Contact> cs = {contact({0.02, 0, 0}, {1, 0, 0}, 0.5),
                                   contact({-0.02, 0, 0}, {-1, 0, 0}, 0.5)};
  const GraspQuality point = grasp_quality(cs.data(), 2, Vector3d::Zero(), options());
  EXPECT_FALSE(point.force_closure);
  EXPECT_EQ(point.epsilon, 0.0);
  const GraspQuality soft = grasp_quality(cs.data(), 2, Vector3d::Zero(), options(0.03, 0.005));
  EXPECT_TRUE(soft.force_closure);
  EXPECT_GT(soft.epsilon, 0.0);
}

TEST(GraspQuality, FingersOnOneFaceAreNotForceClosure) {
  const Vector3d up(0, 0, 1);
  const std::vector<Contact> cs = {contact({0.01, 0, 0.02}, up, 1.0),
                                   contact({-0.01, 0.01, 0.02}, up, 1.0),
                                   contact({0, -0.01, 0.02}, up, 1.0)};
  EXPECT_FALSE(grasp_quality(cs.data(), 3, Vector3d::Zero(), options()).force_closure);
}

TEST(GraspQuality, EpsilonGrowsWithFrictionAndIgnoresRigidMotion) {
  const auto low = hex_nut(0.3), high = hex_nut(0.8);
  const double e_low = grasp_quality(low.data(), 3, Vector3d::Zero(), options()).epsilon;
  const double e_high = grasp_quality(high.data(), 3, Vector3d::Zero(), options()).epsilon;
  EXPECT_GT(e_high, e_low);

  // A translation changes nothing; a rotation turns each pyramid about its normal
  // differently (the tangent frame is not rotation-equivariant), which moves epsilon
  // by less than the gap between an 8-sided pyramid and its cone (cos(pi/8), 8%).
  const Vector3d t(0.3, -0.1, 2.0);
  std::vector<Contact> shifted = high;
  for (Contact& c : shifted) c.p_OC += t;
  EXPECT_NEAR(grasp_quality(shifted.data(), 3, t, options()).epsilon, e_high, 1e-9 * e_high);
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  std::vector<Contact> turned = high;
  for (Contact& c : turned) {
    c.p_OC = R * c.p_OC;
    c.normal_O = R * c.normal_O;
  }
  EXPECT_NEAR(grasp_quality(turned.data(), 3, Vector3d::Zero(), options()).epsilon, e_high,
              (1 - std::cos(kPi / 8)) * e_high);
}

// The epsilon ball lies inside the hull: in every direction u, some primitive
// wrench reaches at least epsilon (the support function h(u) >= epsilon), and in
// the direction of the nearest facet no wrench goes much beyond (checked loosely
// through the minimum over many directions).
TEST(GraspQuality, EpsilonIsBelowTheSupportFunctionInEveryDirection) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0.0, 1.0);
  const auto cs = hex_nut(0.5);
  const QualityOptions o = options();
  const double eps = grasp_quality(cs.data(), 3, Vector3d::Zero(), o).epsilon;
  std::vector<Eigen::Matrix<double, 6, 1>> w;
  for (const Contact& c : cs) {
    const Eigen::Matrix3d F = frame_with_z(c.normal_O);
    for (int j = 0; j < o.pyramid_sides; ++j) {
      const double t = 2 * kPi * j / o.pyramid_sides;
      const Vector3d f = -c.normal_O + c.mu * (std::cos(t) * F.col(0) + std::sin(t) * F.col(1));
      Eigen::Matrix<double, 6, 1> wj;
      wj << f, (c.p_OC / o.torque_length).cross(f);
      w.push_back(wj);
    }
  }
  double min_support = INFINITY;
  for (int k = 0; k < 20000; ++k) {
    Eigen::Matrix<double, 6, 1> u;
    for (int d = 0; d < 6; ++d) u(d) = g(rng);
    u.normalize();
    double h = -INFINITY;
    for (const auto& wj : w) h = std::max(h, u.dot(wj));
    ASSERT_GE(h, eps * (1 - 1e-9)) << "direction " << u.transpose();
    min_support = std::min(min_support, h);
  }
  EXPECT_LT(min_support, 3.0 * eps);  // random directions come within reach of the nearest facet
}

// The LP closure test against the hull's verdict, on random grasps on a sphere
// (normals exact, some pointing anywhere), point and soft, 2 to 4 fingers.
TEST(GraspQuality, TheClosureLpAgreesWithTheHull) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int closed = 0, open = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const int n = 2 + trial % 3;
    std::vector<Contact> cs;
    for (int i = 0; i < n; ++i) {
      Vector3d p(g(rng), g(rng), g(rng));
      p = 0.04 * p.normalized();
      // Half the grasps with outward normals, half with a random tilt.
      Vector3d normal = p.normalized();
      if (trial % 2) normal = (normal + 0.8 * Vector3d(g(rng), g(rng), g(rng))).normalized();
      cs.push_back(contact(p, normal, 0.2 + 0.6 * u(rng)));
    }
    const QualityOptions o = options(0.04, trial % 4 < 2 ? 0.0 : 0.003);
    const GraspQuality q = grasp_quality(cs.data(), n, Vector3d::Zero(), o);
    EXPECT_EQ(is_force_closure(cs.data(), n, Vector3d::Zero(), o), q.force_closure)
        << "trial " << trial << ", epsilon " << q.epsilon;
    (q.force_closure ? closed : open) += 1;
  }
  EXPECT_GT(closed, 10);  // both verdicts occur
  EXPECT_GT(open, 10);
}

TEST(GraspQuality, RefusesContactsWithoutNormals) {
  std::vector<Contact> cs = hex_nut(0.5);
  cs[1].normal_O = Vector3d::Constant(kNaN);
  EXPECT_THROW(grasp_quality(cs.data(), 3, Vector3d::Zero(), options()), std::invalid_argument);
  EXPECT_THROW(grasp_quality(cs.data(), 3, Vector3d::Zero(), QualityOptions{}),
               std::invalid_argument);
}

}  // namespace
}  // namespace grasp
