#pragma once
/// @file
/// Candidate sets of fingertip contacts on a surface, by several strategies, each
/// deterministic for a seed.

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "grasp/solve/wrench.hpp"
#include "grasp/surface/surface.hpp"

namespace grasp {

inline constexpr int kMaxFingers = 5;

enum class Strategy {
  kRandom,     ///< n area-weighted surface points: the baseline
  kAntipodal,  ///< n = 2: a line through the wrench axis (across it at right angles
               ///< for a screw of non-zero pitch), its two outermost surface points,
               ///< kept when each lies in the other's friction cone
  kSymmetric,  ///< n contacts at evenly spaced angles about the wrench axis on a
               ///< cross-section perpendicular to it near the centre of mass (one of
               ///< 16 levels over the middle 60 % of the object's extent along the axis
               ///< whose slice encloses the axis)
  /// A URDF hand of 3 or more fingers closes its fingers onto the surface from a
  /// sampled palm pose (made by the planner, plan/kinematic_reach; make_candidates
  /// skips it).
  kClosing,
};
inline constexpr int kStrategyCount = 4;
const char* to_string(Strategy s);

/// One candidate: n contacts with their outward face normals.
struct CandidateSet {
  Strategy strategy{Strategy::kRandom};
  int n{0};
  std::array<SurfacePoint, kMaxFingers> points{};
};

struct SamplerOptions {
  int fingers{3};        ///< 2..5
  int candidates{1000};  ///< total, split evenly over the strategies that apply
  std::uint64_t seed{0};
  double mu{0.5};  ///< for the antipodal cone test
  std::vector<Strategy> strategies{Strategy::kRandom, Strategy::kAntipodal, Strategy::kSymmetric,
                                   Strategy::kClosing};
};

/// What sampling made and why some attempts gave nothing.
struct SamplerStats {
  std::array<int, kStrategyCount> made{};      ///< per Strategy
  std::array<int, kStrategyCount> attempts{};  ///< per Strategy
  int antipodal_outside_cone{0};
  int ray_missed{0};
  int slice_missed{0};  ///< levels whose cross-section does not enclose the axis
};

/// Makes the candidates in a fixed order (strategy by strategy). The axis used is
/// that of `load`, through the point of it nearest `p_Ocom`; a pure couple's axis
/// runs through `p_Ocom`. Antipodal applies only to 2 fingers. The counts are added
/// to `*stats` (required; not reset first).
std::vector<CandidateSet> make_candidates(const Surface& surface, const Wrench& load,
                                          const Eigen::Vector3d& p_Ocom,
                                          const SamplerOptions& options, SamplerStats* stats);

}  // namespace grasp
