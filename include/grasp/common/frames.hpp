#pragma once
/// @file
/// The one frame-from-axis helper: every orthonormal frame grasp builds around a
/// direction (the paper's body frame B about the wrench axis, contact tangent
/// planes, finger and palm poses) comes from frame_with_z.

#include <Eigen/Core>

namespace grasp {

/// Builds a right-handed orthonormal frame whose third column is the unit vector z
/// (branchless construction of Duff et al. 2017). Columns are X_B, Y_B, Z_B, in the
/// frame z is expressed in. Precondition: |z| = 1 (not checked).
Eigen::Matrix3d frame_with_z(const Eigen::Vector3d& z);

}  // namespace grasp
