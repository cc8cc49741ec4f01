#include "grasp/solve/wrench.hpp"

#include <random>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "support/test_util.hpp"

namespace grasp {
namespace {

using Eigen::Vector3d;

TEST(Wrench, AxisOfTheSphereExampleMatchesNotes) {
  Wrench w;
  w.force_O = Vector3d(1, 1, 1);
  w.p_OP = Vector3d(0.5, 1, 0.5);
  w.couple_O = Vector3d(0, 0, 1);
  const WrenchAxis a = wrench_axis(w);
  EXPECT_EQ(a.kind, WrenchKind::kScrew);
  EXPECT_NEAR(a.pitch, 1.0 / 3.0, 1e-15);
  EXPECT_TRUE(testing::CompareVectors(a.direction_O, Vector3d(1, 1, 1).normalized(), 1e-15));
  EXPECT_TRUE(testing::CompareVectors(a.p_OA, Vector3d(1.0 / 6, 0, -1.0 / 6), 1e-15));
}

TEST(Wrench, AxisReproducesTheWrench) {
  // About any axis point, the moment is pitch times the force.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int t = 0; t < 1000; ++t) {
    Wrench w;
    w.force_O = Vector3d(U(rng), U(rng), U(rng));
    w.p_OP = Vector3d(U(rng), U(rng), U(rng));
    w.couple_O = Vector3d(U(rng), U(rng), U(rng));
    const WrenchAxis a = wrench_axis(w);
    for (double s : {0.0, 1.7, -3.0}) {
      const Vector3d on_axis = a.p_OA + s * a.direction_O;
      ASSERT_TRUE(testing::CompareVectors(w.moment_about(on_axis), a.pitch * w.force_O, 1e-12));
    }
    ASSERT_NEAR(a.p_OA.dot(a.direction_O), 0.0, 1e-12);  // nearest the origin
  }
}

TEST(Wrench, PureCoupleAndZero) {
  Wrench w;
  w.force_O.setZero();
  w.couple_O = Vector3d(0, 2, 0);
  WrenchAxis a = wrench_axis(w);
  EXPECT_EQ(a.kind, WrenchKind::kPureCouple);
  EXPECT_EQ(a.direction_O, Vector3d(0, 1, 0));
  EXPECT_TRUE(std::isinf(a.pitch));
  w.couple_O.setZero();
  a = wrench_axis(w);
  EXPECT_EQ(a.kind, WrenchKind::kZero);
  EXPECT_TRUE(std::isnan(a.pitch));
}

}  // namespace
}  // namespace grasp
