#pragma once
/// @file
/// Batched Kumar-Waldron solver: many grasps with the same contact count n (2..8),
/// structure-of-arrays, Method I with centroid-distance interaction forces
/// (F_iI = s |p_i - O| with the smallest s meeting eq. 20).
///
/// Every answer is the one-grasp path's,
///   solve_force_distribution(contacts, n, batch.load(g), {Method::kI, Interaction::kCentroid})
/// (for n <= 4 the same as with Interaction::kPaper), field for field. A branch-free
/// kernel, vectorised over the grasps and built for AVX-512, AVX2 and baseline x86-64
/// (picked at load time), evaluates the one-grasp fast path with the same operations in
/// the same order, so its values are bit-identical. Grasps the fast path declines (zero
/// load or pure couple, contacts on the axis, collinear projected contacts, a contact at
/// the centroid, two contacts that cannot balance the load) are flagged and re-solved by
/// solve_force_distribution, so infeasibility and its reason match too.
///
/// Layout: contact j of grasp g is stored at [j * stride + g] (use at(j, g)); per-grasp
/// values at [g]. stride >= count is padded to an odd number of 64-byte lines, so the
/// n streams of one array do not all map to the same L1 cache set (a power-of-two count
/// would otherwise make every load conflict; 4096 grasps of n = 8 ran 1.8x slower).
/// All quantities are in the object frame O; forces are forces ON the object
/// (../shared/paper/NOTES.md).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "grasp/solve/force_distribution.hpp"
#include "grasp/solve/wrench.hpp"

namespace grasp {

/// Smallest and largest contact count solve_batch takes.
inline constexpr int kBatchMinContacts = 2;
inline constexpr int kBatchMaxContacts = 8;

/// The inputs of `count` grasps with `n` contacts each (object frame O, SoA).
struct GraspBatch {
  int n{0};               ///< contacts per grasp, 2..8
  std::size_t count{0};   ///< number of grasps
  std::size_t stride{0};  ///< distance between the entries of contacts j and j + 1
  /// Contact positions p_OC [m] and friction coefficients mu (> 0), n * stride each,
  /// contact j of grasp g at [j * stride + g]; entries [count, stride) are padding.
  std::vector<double> px, py, pz, mu;
  /// The load the fingers must apply (NOTES.md "The load"), count each:
  /// the force F [N] and its moment about the ORIGIN of O, M_O = p_OP x F + couple [N m].
  std::vector<double> fx, fy, fz, mx, my, mz;

  /// Index of contact j of grasp g in the n * stride arrays.
  std::size_t at(int j, std::size_t g) const { return static_cast<std::size_t>(j) * stride + g; }

  /// The stride resize() uses for `count` grasps.
  static std::size_t padded_stride(std::size_t count);
  /// Sets n, count and stride and sizes every array (contents unspecified after a
  /// resize). Throws std::invalid_argument unless 2 <= n <= 8.
  void resize(int n, std::size_t count);
  /// Stores grasp g: contacts[0..n) (normals are not used) and the load, whose moment
  /// is taken about the origin. Does not validate; see validate_batch.
  void set(std::size_t g, const Contact* contacts, const Wrench& load);
  /// Contact j of grasp g as the one-grasp solver takes it (normal NaN: unknown).
  Contact contact(int j, std::size_t g) const;
  /// The load of grasp g as a Wrench: force F through the origin plus the couple M_O.
  /// This is the exact load the batch solves (p_OP = 0); it equals the Wrench given to
  /// set() up to the rounding of p_OP x F + couple.
  Wrench load(std::size_t g) const;
};

/// Throws std::invalid_argument ("grasps[g]: contacts[j].mu: ...") when any grasp
/// fails validate_problem, or when the arrays do not have the sizes n, count and
/// stride imply.
/// `first_index` is added to g in the messages, for a batch that is one chunk of a
/// larger set.
void validate_batch(const GraspBatch& batch, std::size_t first_index = 0);

/// The answers for a GraspBatch, same layout ([j * stride + g] and [g]).
struct GraspBatchResult {
  int n{0};
  std::size_t count{0};
  std::size_t stride{0};
  std::size_t at(int j, std::size_t g) const { return static_cast<std::size_t>(j) * stride + g; }
  // Per contact, n * stride each ([j * stride + g]; the padding is left untouched):
  /// Total force F_i = F_i,eq - F_iI e_i of contact j on the object, frame O [N].
  std::vector<double> Fx, Fy, Fz;
  /// F_iI, the interaction (squeezing) magnitude along -e_i [N]; F_iI >= 0.
  std::vector<double> interaction;
  /// Predicted tan(phi): tangential over normal force with e_i as the normal
  /// [dimensionless]; NaN where the finger would have to pull (as the one-grasp path).
  std::vector<double> tan_phi_predicted;
  // Per grasp, count each:
  /// The interaction scale s, F_iI = s |p_i - O| [N/m]; NaN as the one-grasp path.
  std::vector<double> scale;
  /// 1 if the grasp has a force distribution, else 0 (ForceDistribution::feasible).
  std::vector<std::uint8_t> feasible;
  /// Why not: an Infeasibility value (0 = kNone).
  std::vector<std::uint8_t> reason;
  /// How many grasps went to the one-grasp solver in the last solve_batch.
  std::size_t fallback_count{0};
};

/// Solves every grasp of the batch (Method I, centroid interaction). Resizes *result
/// only when its sizes differ from the batch's; once sized, allocates nothing (the
/// one-grasp re-solves run on the stack too).
/// Preconditions: the batch passes validate_batch. Only the sizes are checked here
/// (std::invalid_argument when the arrays do not match n, count and stride).
void solve_batch(const GraspBatch& batch, GraspBatchResult* result);

}  // namespace grasp
