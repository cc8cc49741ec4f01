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
// It evaluates the one-grasp fast path (solve_fast<N> in src/solve/force_distribution.cpp)
// with the same operations in the same order and without FMA contraction (the pragma
// below; the library is built for baseline x86-64, which has no FMA), so every value
// and every degeneracy test is bit-identical to the one-grasp path. That matters: the
// 2x2 solve of eq. 8 amplifies any rounding difference by the condition number of S,
// which exceeds 1e4 in about 2 % of random three-finger grasps (the projected triangle
// is thin when the wrench axis nearly lies in the contact plane), so merely "equal
// closed forms" disagree there by more than 1e-12.
// Where solve_fast gives up (zero load or pure couple, contacts on the axis, collinear
// projected contacts, a contact at the centroid, n = 2 with a residual above the
// tolerance) the kernel marks the grasp (scale = NaN) and solve_batch re-solves it with
// solve_force_distribution itself.
// KEEP IN STEP with solve_fast: the ForceDistributionBatch tests compare the two.
//
// Branch-free body: every quotient and root is formed for every lane and the results
// selected (no-trapping-math lets g++ if-convert them); a grasp's outputs are written
// even when it is marked, and overwritten by the re-solve.
// ---------------------------------------------------------------------------------
#pragma GCC push_options
#pragma GCC optimize("fp-contract=off", "no-trapping-math")

namespace {

constexpr double kDegenerate = 1e-12;  // as detail::kDegenerate (src/solve/solver_internal.hpp)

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

// std::max(a, b) without the header template (whose definition carries other options).
inline __attribute__((always_inline)) double max2(double a, double b) { return a < b ? b : a; }

template <int N>
inline __attribute__((always_inline)) void kernel_body(GRASP_BATCH_PARAMS) {
  static_assert(N >= 2 && N <= kBatchMaxContacts, "n = 2..8");
  constexpr int n = N;
  const double inv_n = 1.0 / n;
#pragma GCC ivdep
  for (std::size_t g = 0; g < count; ++g) {
    // Centroid, contact offsets r_i = p_i - O, grasp size.
    double rx[N], ry[N], rz[N];
    double Ox = 0, Oy = 0, Oz = 0;
#pragma GCC unroll 8
    for (int i = 0; i < n; ++i) {
      rx[i] = px[i * stride + g];
      ry[i] = py[i * stride + g];
      rz[i] = pz[i * stride + g];
      Ox += rx[i];
      Oy += ry[i];
      Oz += rz[i];
    }
    Ox *= inv_n;
    Oy *= inv_n;
    Oz *= inv_n;
    const double Fx = fx[g], Fy = fy[g], Fz = fz[g];
    // Moment about the centroid, (P - O) x F + C, with P = 0 and C = M_O.
    const double Px = 0.0 - Ox, Py = 0.0 - Oy, Pz = 0.0 - Oz;
    const double Mx = Py * Fz - Pz * Fy + mx[g];
    const double My = Pz * Fx - Px * Fz + my[g];
    const double Mz = Px * Fy - Py * Fx + mz[g];
    const double f2 = Fx * Fx + Fy * Fy + Fz * Fz;
    const double m2 = Mx * Mx + My * My + Mz * Mz;
    double L2 = 0;
#pragma GCC unroll 8
    for (int i = 0; i < n; ++i) {
      rx[i] = rx[i] - Ox;
      ry[i] = ry[i] - Oy;
      rz[i] = rz[i] - Oz;
      L2 += rx[i] * rx[i] + ry[i] * ry[i] + rz[i] * rz[i];
    }
    bool ok = (f2 * L2 * inv_n > 1e-24 * m2) & (L2 > 0);  // else a pure couple or no load

    const double f = __builtin_sqrt(f2);
    const double inv_f = 1.0 / f;
    const double ux = Fx * inv_f, uy = Fy * inv_f, uz = Fz * inv_f;
    const double c = ux * Mx + uy * My + uz * Mz;
    const double inv_f2 = inv_f * inv_f;
    const double ax = (Fy * Mz - Fz * My) * inv_f2;
    const double ay = (Fz * Mx - Fx * Mz) * inv_f2;
    const double az = (Fx * My - Fy * Mx) * inv_f2;
    // Body frame (Duff et al.), columns X_B, Y_B, Z_B = u.
    const double sign = __builtin_copysign(1.0, uz);
    const double fa = -1.0 / (sign + uz);
    const double fb = ux * uy * fa;
    const double Xx = 1.0 + sign * ux * ux * fa, Xy = sign * fb, Xz = -sign * ux;
    const double Yx = fb, Yy = sign + uy * uy * fa, Yz = -uy;
    const double xs = Xx * ax + Xy * ay + Xz * az;
    const double ys = Yx * ax + Yy * ay + Yz * az;

    // Contacts in B, and the moment matrix S.
    double x[N], y[N], z[N];
    double Sxx = 0, Syy = 0, Sxy = 0;
#pragma GCC unroll 8
    for (int i = 0; i < n; ++i) {
      x[i] = Xx * rx[i] + Xy * ry[i] + Xz * rz[i];
      y[i] = Yx * rx[i] + Yy * ry[i] + Yz * rz[i];
      z[i] = ux * rx[i] + uy * ry[i] + uz * rz[i];
      Sxx += x[i] * x[i];
      Syy += y[i] * y[i];
      Sxy += x[i] * y[i];
    }
    const double nI = Sxx + Syy;
    ok &= nI > kDegenerate * L2;  // else the contacts lie on the axis
    const double det = Sxx * Syy - Sxy * Sxy;
    if (N > 2) ok &= det > kDegenerate * nI * nI;  // else the projected contacts are collinear

    // Method I planar forces (eq. 4), then F_z (eq. 8) in the basis (1, x, y).
    const double k = c / nI;
    double zFx = 0, zFy = 0;
#pragma GCC unroll 8
    for (int i = 0; i < n; ++i) {
      zFx -= z[i] * k * y[i];
      zFy += z[i] * k * x[i];
    }
    const double gx = zFx + xs * f, gy = zFy + ys * f;
    double wx, wy;
    if constexpr (N == 2) {
      // S has rank one: eq. 8's least-squares answer; the residual below judges it.
      const double w = 2.0 * (x[0] * gx + y[0] * gy) / (nI * nI);
      wx = w * x[0];
      wy = w * y[0];
    } else {
      wx = (Syy * gx - Sxy * gy) / det;
      wy = (Sxx * gy - Sxy * gx) / det;
    }
    const double fz_mean = f * inv_n;

    // Eq. 20 without normalising e_i: with d_i^2 = |q_i|^2, A_i = F_iz z_i and
    // T_i = tang_i d_i, s = max_i (T_i / mu_i + A_i) / d_i^2.
    double Fzb[N], A[N], T[N], D2[N];
    double s = 0;
    const double min_d2 = 1e-18 * L2 * inv_n;
#pragma GCC unroll 8
    for (int i = 0; i < n; ++i) {
      const double planar_d2 = x[i] * x[i] + y[i] * y[i];
      const double d2 = planar_d2 + z[i] * z[i];
      ok &= d2 > min_d2;  // else contact i sits at the centroid
      D2[i] = d2;
      Fzb[i] = fz_mean + x[i] * wx + y[i] * wy;
      A[i] = Fzb[i] * z[i];
      const double Feq2 = k * k * planar_d2 + Fzb[i] * Fzb[i];
      T[i] = __builtin_sqrt(max2(d2 * Feq2 - A[i] * A[i], 0.0));
      const double m = mu[i * stride + g];
      s = max2(s, max2(T[i] + m * A[i], 0.0) / (m * d2));
    }

    // Forces in O: R Feq_B - s r_i; F_iI = s d_i; tan(phi) = T_i / (s d_i^2 - A_i).
    double sFx = 0, sFy = 0, sFz = 0, sMx = 0, sMy = 0, sMz = 0;
#pragma GCC unroll 8
    for (int i = 0; i < n; ++i) {
      const double bx = -k * y[i], by = k * x[i], bz = Fzb[i];
      const double qx = Xx * bx + Yx * by + ux * bz;
      const double qy = Xy * bx + Yy * by + uy * bz;
      const double qz = Xz * bx + Yz * by + uz * bz;
      const double Ix = -s * rx[i], Iy = -s * ry[i], Iz = -s * rz[i];
      const double Gx = qx + Ix, Gy = qy + Iy, Gz = qz + Iz;
      oFx[i * stride + g] = Gx;
      oFy[i * stride + g] = Gy;
      oFz[i * stride + g] = Gz;
      oFI[i * stride + g] = s * __builtin_sqrt(D2[i]);
      const double normal_scaled = s * D2[i] - A[i];
      // friction_ratio(T, normal_scaled): NaN when the finger would pull. The
      // quotient is formed unconditionally so that the loop if-converts, and the
      // test (normal_scaled == 0 && T == 0) is spelled so g++ 12 keeps it in the
      // vector domain.
      const double ratio = T[i] / normal_scaled;
      const double no_force = __builtin_fabs(normal_scaled) + T[i] == 0.0 ? 0.0 : kNaN;
      otan[i * stride + g] = normal_scaled > 0.0 ? ratio : no_force;
      if constexpr (N == 2) {
        sFx += Gx;
        sFy += Gy;
        sFz += Gz;
        sMx += ry[i] * Gz - rz[i] * Gy;
        sMy += rz[i] * Gx - rx[i] * Gz;
        sMz += rx[i] * Gy - ry[i] * Gx;
      }
    }
    if constexpr (N == 2) {
      // Two contacts carry only loads without a moment about their line: the
      // one-grasp path keeps its answer only when it balances the load.
      const double L = __builtin_sqrt(L2 * inv_n);
      const double residual_force = __builtin_sqrt(
          (sFx - Fx) * (sFx - Fx) + (sFy - Fy) * (sFy - Fy) + (sFz - Fz) * (sFz - Fz));
      const double residual_moment = __builtin_sqrt(
          (sMx - Mx) * (sMx - Mx) + (sMy - My) * (sMy - My) + (sMz - Mz) * (sMz - Mz));
      const double scale = f + __builtin_sqrt(m2) / L + s * L * n;
      const double residual_relative = (residual_force + residual_moment / L) / scale;
      ok &= residual_relative <= tolerance;
    }
    // s is never NaN (max2 keeps the running maximum against NaN), so NaN marks a
    // grasp for the one-grasp path. No byte store here: a uint8 output would make
    // the vectoriser process 64 grasps at a time and spill everything.
    oscale[g] = ok ? s : kNaN;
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
