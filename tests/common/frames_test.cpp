// Tests of grasp/common/frames.hpp.
#include "grasp/common/frames.hpp"

#include <random>

#include <gtest/gtest.h>
#include <Eigen/Dense>

namespace grasp {
namespace {

using Eigen::Vector3d;

TEST(Frames, FrameWithZIsRightHandedOrthonormal) {
  std::mt19937_64 rng(6);
  std::normal_distribution<double> N;
  for (int t = 0; t < 1000; ++t) {
    Vector3d z(N(rng), N(rng), N(rng));
    if (t == 0) z = Vector3d(0, 0, -1);
    if (t == 1) z = Vector3d(0, 0, 1);
    z.normalize();
    const Eigen::Matrix3d R = frame_with_z(z);
    ASSERT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    ASSERT_NEAR(R.determinant(), 1.0, 1e-12);
    ASSERT_EQ(R.col(2), z);
  }
}

}  // namespace
}  // namespace grasp
