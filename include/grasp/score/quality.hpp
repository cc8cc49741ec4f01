#pragma once
/// @file
/// Wrench-space quality of a grasp, independent of any force solver: force
/// closure and the Ferrari-Canny epsilon (Ferrari & Canny 1992, the L1 measure).
///
/// Each contact's friction cone is replaced by its inscribed m-sided pyramid
/// (edges ON the cone, so the measure is conservative). With unit normal force,
/// the edge forces are f_ij = -n_i + mu_i (cos t_j u_i + sin t_j v_i), t_j = 2 pi j / m
/// (forces on the object, n_i the outward unit normal), and the primitive wrenches
/// are w_ij = (f_ij, (p_i - p_ref) x f_ij / L). The grasp wrench space is the convex
/// hull of all w_ij: the wrenches the grasp can apply with a total normal force of
/// at most 1. Epsilon is the radius of the largest ball about the origin inside it,
/// in newtons per newton of total normal force (torques counted over the length L);
/// the grasp is force closure when epsilon > 0. A soft contact (torsion > 0) may
/// also apply a torque about its normal of up to torsion times its normal force:
/// each edge then appears twice, with +torsion and -torsion times -n_i added to
/// its torque. qhull (libqhull_r) lives in src/score/quality.cpp only.

#include <Eigen/Core>

#include "grasp/solve/force_distribution.hpp"

namespace grasp {

struct QualityOptions {
  int pyramid_sides{8};  ///< m, >= 3
  /// Torques are divided by this length [m] before they are compared with forces;
  /// the planner uses the object's largest distance from its centre of mass.
  double torque_length{kNaN};
  /// Soft-finger torsion: the largest torque about the normal per newton of
  /// normal force [m]; 0 for point contacts with friction.
  double torsion{0.0};
};

struct GraspQuality {
  bool force_closure{false};
  double epsilon{0.0};  ///< [N/N] >= 0; 0 when not force closure
};

/// Force closure and epsilon of n contacts (positions [m], outward normals, mu) about
/// p_Oref [m] (the centre of mass). A wrench space that is not full-dimensional
/// (e.g. two point contacts) is not force closure.
/// @throws std::invalid_argument for n < 1, a contact without a normal or with mu
///   not finite and > 0, pyramid_sides < 3, or a torque_length that is not > 0.
GraspQuality grasp_quality(const Contact* contacts, int n, const Eigen::Vector3d& p_Oref,
                           const QualityOptions& options);

/// Force closure alone, without the hull: the primitive wrenches span the wrench
/// space (rank 6) and some combination of them with every coefficient > 0 is zero,
/// i.e. the origin is inside their hull. One small LP (GLPK): max s subject to
/// sum_j lambda_j w_j = 0, sum_j lambda_j = 1, lambda_j >= s; closure when s > 1e-9 / N
/// for N wrenches. Tens of microseconds, where the 6-D hull of grasp_quality takes
/// milliseconds; both use the same wrenches and agree (tests/score/quality_test.cpp).
/// torque_length matters only through round-off. @throws as grasp_quality.
bool is_force_closure(const Contact* contacts, int n, const Eigen::Vector3d& p_Oref,
                      const QualityOptions& options);

}  // namespace grasp
