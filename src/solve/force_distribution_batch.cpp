#include "grasp/solve/force_distribution_batch.hpp"

// The kernel vectorises only if g++ may treat sqrt as a pure operation: compile this
// file with -fno-math-errno (else each sqrt gets an errno branch) and without
// -frounding-math (else sqrt "reads the FP environment" and "clobbers memory"; CGAL's
// CMake config adds -frounding-math to every target linking it, so append
// -fno-rounding-math). Either way the results stay right, only about 7x slower.
#if defined(__GNUC__) && !defined(__clang__)
#if !defined(__NO_MATH_ERRNO__)
#warning "compile force_distribution_batch.cpp with -fno-math-errno, or it will not vectorise"
#endif
#if defined(__ROUNDING_MATH__)
#warning "compile force_distribution_batch.cpp with -fno-rounding-math, or it will not vectorise"
#endif
#endif

#include <cstring>
#include <stdexcept>
#include <string>

#include "solve/validation.hpp"

#pragma GCC push_options
#pragma GCC optimize("fp-contract=off", "no-trapping-math")
#include "solve/kw_core.hpp"

namespace grasp {

std::size_t GraspBatch::padded_stride(std::size_t count) {
  if (count == 0) return 0;
  std::size_t s = (count + 7) / 8 * 8;  // whole cache lines
  if ((s / 8) % 2 == 0) s += 8;         // an odd number of them
  return s;
}

void GraspBatch::resize(int n_contacts, std::size_t grasp_count) {
  if (n_contacts < kBatchMinContacts || n_contacts > kBatchMaxContacts)
    throw std::invalid_argument("GraspBatch: n must be in 2..8, got " + std::to_string(n_contacts));
  n = n_contacts;
  count = grasp_count;
  stride = padded_stride(count);
  const std::size_t nc = static_cast<std::size_t>(n) * stride;
  for (std::vector<double>* v : {&px, &py, &pz, &mu}) v->resize(nc);
  for (std::vector<double>* v : {&fx, &fy, &fz, &mx, &my, &mz}) v->resize(count);
}

void GraspBatch::set(std::size_t g, const Contact* contacts, const Wrench& w) {
  for (int j = 0; j < n; ++j) {
    const std::size_t k = at(j, g);
    px[k] = contacts[j].p_OC.x();
    py[k] = contacts[j].p_OC.y();
    pz[k] = contacts[j].p_OC.z();
    mu[k] = contacts[j].mu;
  }
  const Eigen::Vector3d M_O = w.moment_about(Eigen::Vector3d::Zero());
  fx[g] = w.force_O.x();
  fy[g] = w.force_O.y();
  fz[g] = w.force_O.z();
  mx[g] = M_O.x();
  my[g] = M_O.y();
  mz[g] = M_O.z();
}

Contact GraspBatch::contact(int j, std::size_t g) const {
  const std::size_t k = at(j, g);
  Contact c;
  c.p_OC = Eigen::Vector3d(px[k], py[k], pz[k]);
  c.mu = mu[k];
  return c;  // normal_O stays NaN: unknown
}

Wrench GraspBatch::load(std::size_t g) const {
  Wrench w;
  w.force_O = Eigen::Vector3d(fx[g], fy[g], fz[g]);
  w.p_OP = Eigen::Vector3d::Zero();
  w.couple_O = Eigen::Vector3d(mx[g], my[g], mz[g]);
  return w;
}

// ---------------------------------------------------------------------------------
// The vectorised kernel.
//
// It runs the one-grasp fast path's core (solve/kw_core.hpp, which solve_fast in
// force_distribution.cpp runs too) over the grasps, without FMA contraction (the
// pragma below; the library is built for baseline x86-64, which has no FMA), so every
// value and every degeneracy test is bit-identical to the one-grasp path. That
// matters: the 2x2 solve of eq. 8 amplifies any rounding difference by the condition
// number of S, which exceeds 1e4 in about 2 % of random three-finger grasps (the
// projected triangle is thin when the wrench axis nearly lies in the contact plane),
// so merely "equal closed forms" disagree there by more than 1e-12.
// Where the core gives up (zero load or pure couple, contacts on the axis, collinear
// projected contacts, a contact at the centroid, a near-singular grasp, n = 2 with a
// residual above the
// tolerance) the kernel marks the grasp (scale = NaN) and solve_batch re-solves it with
// solve_force_distribution itself.
//
// Branch-free body (no-trapping-math lets g++ if-convert the core's selects); a
// grasp's outputs are written even when it is marked, and overwritten by the re-solve.
// The core is included inside the pragma region (at the top of this file) so that it
// is compiled, and inlined, with these options; the region ends after the kernels.
// ---------------------------------------------------------------------------------
namespace {

namespace kw = detail::kw;

// The kernel's arguments (restrict: inputs and outputs never overlap).
#define GRASP_BATCH_PARAMS                                                                   \
  std::size_t count, std::size_t stride, double tolerance, const double *__restrict px,      \
      const double *__restrict py, const double *__restrict pz, const double *__restrict mu, \
      const double *__restrict fx, const double *__restrict fy, const double *__restrict fz, \
      const double *__restrict mx, const double *__restrict my, const double *__restrict mz, \
      double *__restrict oFx, double *__restrict oFy, double *__restrict oFz,                \
      double *__restrict oFI, double *__restrict otan, double *__restrict oscale
#define GRASP_BATCH_ARGS \
  count, stride, tolerance, px, py, pz, mu, fx, fy, fz, mx, my, mz, oFx, oFy, oFz, oFI, otan, oscale

// Grasp g's contacts as the core reads them: contact i at [i * stride + g].
struct BatchIn {
  const double* __restrict x, * __restrict y, * __restrict z, * __restrict m;
  std::size_t stride;
  inline __attribute__((always_inline)) double px(int i) const { return x[at(i)]; }
  inline __attribute__((always_inline)) double py(int i) const { return y[at(i)]; }
  inline __attribute__((always_inline)) double pz(int i) const { return z[at(i)]; }
  inline __attribute__((always_inline)) double mu(int i) const { return m[at(i)]; }
  inline __attribute__((always_inline)) std::size_t at(int i) const {
    return static_cast<std::size_t>(i) * stride;
  }
};

template <int N>
inline __attribute__((always_inline)) void kernel_body(GRASP_BATCH_PARAMS) {
  static_assert(N >= 2 && N <= kBatchMaxContacts, "n = 2..8");
#pragma GCC ivdep
  for (std::size_t g = 0; g < count; ++g) {
    kw::Core<N> k;
    kw::solve_core<N>(BatchIn{px + g, py + g, pz + g, mu + g, stride}, fx[g], fy[g], fz[g], 0.0,
                      0.0, 0.0, mx[g], my[g], mz[g], k);
    // Forces in O: R Feq_B - s r_i; F_iI = s d_i; tan(phi) = T_i / (s d_i^2 - A_i).
    kw::Sums sums;
    double largest2 = 0.0;
#pragma GCC unroll 8
    for (int i = 0; i < N; ++i) {
      const kw::Force f = kw::contact_force(k, i);
      largest2 = kw::max2(largest2, f.Gx * f.Gx + f.Gy * f.Gy + f.Gz * f.Gz);
      const std::size_t at = static_cast<std::size_t>(i) * stride + g;
      oFx[at] = f.Gx;
      oFy[at] = f.Gy;
      oFz[at] = f.Gz;
      oFI[at] = k.s * __builtin_sqrt(k.D2[i]);
      otan[at] = kw::tan_phi(k.T[i], k.s * k.D2[i] - k.A[i]);
      kw::accumulate(k, i, f, sums);
    }
    bool ok = k.ok & (largest2 <= kw::force_bound2(k));  // else near-singular
    // The one-grasp path (with its default diagnostics) keeps its answer only when it
    // balances the load to the tolerance: two contacts and a moment about their line,
    // or rounding on a grasp far from the origin.
    ok &= kw::residual(k, sums).relative <= tolerance;
    // s is never NaN (max2 keeps the running maximum against NaN), so NaN marks a
    // grasp for the one-grasp path. No byte store here: a uint8 output would make
    // the vectoriser process 64 grasps at a time and spill everything.
    oscale[g] = ok ? k.s : kNaN;
  }
}

#define GRASP_BATCH_KERNEL(N)                                                  \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"), \
                 noinline)) void kernel##N(GRASP_BATCH_PARAMS) {               \
    kernel_body<N>(GRASP_BATCH_ARGS);                                          \
  }
GRASP_BATCH_KERNEL(2)
GRASP_BATCH_KERNEL(3)
GRASP_BATCH_KERNEL(4)
GRASP_BATCH_KERNEL(5)
GRASP_BATCH_KERNEL(6)
GRASP_BATCH_KERNEL(7)
GRASP_BATCH_KERNEL(8)
#undef GRASP_BATCH_KERNEL

}  // namespace

#pragma GCC pop_options

namespace {

// Re-solves grasp g with the one-grasp solver and stores its answer.
void solve_one(const GraspBatch& b, std::size_t g, ForceDistribution* d, GraspBatchResult* r) {
  Contact cs[kBatchMaxContacts];
  for (int j = 0; j < b.n; ++j) cs[j] = b.contact(j, g);
  SolveOptions o;
  o.method = Method::kI;
  o.interaction = Interaction::kCentroid;
  solve_force_distribution(cs, b.n, b.load(g), o, d);
  for (int j = 0; j < b.n; ++j) {
    const std::size_t k = b.at(j, g);
    const ContactForces& c = d->contacts[j];
    r->Fx[k] = c.force_O.x();
    r->Fy[k] = c.force_O.y();
    r->Fz[k] = c.force_O.z();
    r->interaction[k] = c.interaction_magnitude;
    r->tan_phi_predicted[k] = c.tan_phi_predicted;
  }
  r->scale[g] = d->scale;
  r->feasible[g] = d->feasible ? 1 : 0;
  r->reason[g] = static_cast<std::uint8_t>(d->reason);
}

}  // namespace

void solve_batch(const GraspBatch& b, GraspBatchResult* r) {
  detail::check_batch_sizes(b);
  const std::size_t count = b.count;
  const std::size_t nc = static_cast<std::size_t>(b.n) * b.stride;
  r->n = b.n;
  r->count = count;
  r->stride = b.stride;
  // vector::resize to the current size neither allocates nor touches the data.
  for (std::vector<double>* v : {&r->Fx, &r->Fy, &r->Fz, &r->interaction, &r->tan_phi_predicted})
    v->resize(nc);
  r->scale.resize(count);
  r->feasible.resize(count);
  r->reason.resize(count);
  r->fallback_count = 0;
  if (count == 0) return;
  // n = 2 keeps the closed form only when its residual meets the tolerance that the
  // re-solves (default SolveOptions) use.
  const double tolerance = SolveOptions{}.feasibility_tolerance;

  switch (b.n) {
#define GRASP_BATCH_CALL(N)                                                                   \
  case N:                                                                                     \
    kernel##N(count, b.stride, tolerance, b.px.data(), b.py.data(), b.pz.data(), b.mu.data(), \
              b.fx.data(), b.fy.data(), b.fz.data(), b.mx.data(), b.my.data(), b.mz.data(),   \
              r->Fx.data(), r->Fy.data(), r->Fz.data(), r->interaction.data(),                \
              r->tan_phi_predicted.data(), r->scale.data());                                  \
    break;
    GRASP_BATCH_CALL(2)
    GRASP_BATCH_CALL(3)
    GRASP_BATCH_CALL(4)
    GRASP_BATCH_CALL(5)
    GRASP_BATCH_CALL(6)
    GRASP_BATCH_CALL(7)
    GRASP_BATCH_CALL(8)
#undef GRASP_BATCH_CALL
  }
  std::memset(r->feasible.data(), 1, count);
  std::memset(r->reason.data(), static_cast<int>(Infeasibility::kNone), count);

  // Re-solve the grasps the kernel marked (scale NaN), scanning 8 at a time.
  const double* scale = r->scale.data();
  ForceDistribution d;
  std::size_t g = 0;
  for (; g + 8 <= count; g += 8) {
    bool any = false;
    for (std::size_t h = g; h < g + 8; ++h) any |= scale[h] != scale[h];
    if (!any) continue;
    for (std::size_t h = g; h < g + 8; ++h)
      if (scale[h] != scale[h]) {
        solve_one(b, h, &d, r);
        ++r->fallback_count;
      }
  }
  for (; g < count; ++g)
    if (scale[g] != scale[g]) {
      solve_one(b, g, &d, r);
      ++r->fallback_count;
    }
}

}  // namespace grasp
