#pragma once
// The one core of the fast Kumar-Waldron path (Method I, interaction F_iI = s d_i,
// paper sections 2.2-2.3), shared by the one-grasp solver (solve_fast in
// force_distribution.cpp) and the batched kernel (force_distribution_batch.cpp).
// Both inline the same operations in the same order, so their values are
// bit-identical by construction: the library is built for baseline x86-64, which has
// no FMA, and the batch file turns contraction off for its AVX2/AVX-512 clones.
//
// Branch-free: every quotient and root is formed and the degeneracy tests only
// clear `ok`, so the batch loop vectorises; the one-grasp path falls back to the
// general solver when `ok` is false. Plain scalar arithmetic close to the paper's
// operation count: two square roots and one division per contact for the forces.
// Its time is set by one long dependency chain (a square root, then divisions, each
// waiting on the last), not by the operation count.

#include <cstddef>

#include "grasp/common/math.hpp"

namespace grasp::detail::kw {

#define GRASP_KW_INLINE inline __attribute__((always_inline))

inline constexpr double kDegenerate = 1e-12;   // as detail::kDegenerate
inline constexpr double kMaxForceRatio = 1e6;  // as grasp::kMaxForceRatio

// std::max(a, b) spelled out, so that it inlines in the vectorised loop.
GRASP_KW_INLINE double max2(double a, double b) { return a < b ? b : a; }

// Everything the outputs are assembled from, for a grasp of N contacts.
template <int N>
struct Core {
  double Ox, Oy, Oz;                 // contact centroid O
  double Fx, Fy, Fz, Mx, My, Mz;     // load force, moment about O
  double f2, m2, L2;                 // |F|^2, |M|^2, sum |p_i - O|^2
  double f, inv_f, ux, uy, uz, c;    // |F|, u = F/|F|, c = u.M
  double ax, ay, az;                 // axis point nearest O, relative to O
  double Xx, Xy, Xz, Yx, Yy, Yz;     // body frame columns X_B, Y_B (Z_B = u)
  double xs, ys;                     // where the axis meets X_B-Y_B
  double k;                          // Method I planar scale c / nI
  double rx[N], ry[N], rz[N];        // p_i - O in O
  double x[N], y[N], z[N];           // p_i - O in B
  double Fzb[N], A[N], T[N], D2[N];  // F_iz, along_i d_i, tang_i d_i, d_i^2
  double s;                          // interaction scale: F_iI = s d_i
  bool ok;                           // false: leave this grasp to the general path
};

// The core. `In` gives the contacts: px(i), py(i), pz(i), mu(i); the load is the
// force F through the point P plus the couple C, all in O.
template <int N, class In>
GRASP_KW_INLINE void solve_core(const In& in, double Fx, double Fy, double Fz, double Px0,
                                double Py0, double Pz0, double Cx, double Cy, double Cz,
                                Core<N>& k) {
  constexpr int n = N;
  const double inv_n = 1.0 / n;
  double Ox = 0, Oy = 0, Oz = 0;
#pragma GCC unroll 8
  for (int i = 0; i < n; ++i) {
    k.rx[i] = in.px(i);
    k.ry[i] = in.py(i);
    k.rz[i] = in.pz(i);
    Ox += k.rx[i];
    Oy += k.ry[i];
    Oz += k.rz[i];
  }
  Ox *= inv_n;
  Oy *= inv_n;
  Oz *= inv_n;
  // Moment about the centroid: (P - O) x F + C.
  const double Px = Px0 - Ox, Py = Py0 - Oy, Pz = Pz0 - Oz;
  const double Mx = Py * Fz - Pz * Fy + Cx;
  const double My = Pz * Fx - Px * Fz + Cy;
  const double Mz = Px * Fy - Py * Fx + Cz;
  const double f2 = Fx * Fx + Fy * Fy + Fz * Fz;
  const double m2 = Mx * Mx + My * My + Mz * Mz;
  double L2 = 0;
#pragma GCC unroll 8
  for (int i = 0; i < n; ++i) {
    k.rx[i] = k.rx[i] - Ox;
    k.ry[i] = k.ry[i] - Oy;
    k.rz[i] = k.rz[i] - Oz;
    L2 += k.rx[i] * k.rx[i] + k.ry[i] * k.ry[i] + k.rz[i] * k.rz[i];
  }
  // A force negligible against the couple is a pure couple: the general path's
  // (f L > kPureCoupleRatio |M|, squared).
  bool ok = (f2 * L2 * inv_n > 1e-20 * m2) & (L2 > 0);

  const double f = __builtin_sqrt(f2);
  const double inv_f = 1.0 / f;
  const double ux = Fx * inv_f, uy = Fy * inv_f, uz = Fz * inv_f;
  const double c = ux * Mx + uy * My + uz * Mz;
  // Axis point nearest O, relative to O: F x M / f^2.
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
  double Sxx = 0, Syy = 0, Sxy = 0;
#pragma GCC unroll 8
  for (int i = 0; i < n; ++i) {
    k.x[i] = Xx * k.rx[i] + Xy * k.ry[i] + Xz * k.rz[i];
    k.y[i] = Yx * k.rx[i] + Yy * k.ry[i] + Yz * k.rz[i];
    k.z[i] = ux * k.rx[i] + uy * k.ry[i] + uz * k.rz[i];
    Sxx += k.x[i] * k.x[i];
    Syy += k.y[i] * k.y[i];
    Sxy += k.x[i] * k.y[i];
  }
  const double nI = Sxx + Syy;
  ok &= nI > kDegenerate * L2;  // else the contacts lie on the axis
  const double det = Sxx * Syy - Sxy * Sxy;
  if (N > 2) ok &= det > kDegenerate * nI * nI;  // else the projected contacts are collinear

  // Method I planar forces (eq. 4), then F_z (eq. 8) in the basis (1, x, y).
  const double kk = c / nI;
  double zFx = 0, zFy = 0;
#pragma GCC unroll 8
  for (int i = 0; i < n; ++i) {
    zFx -= k.z[i] * kk * k.y[i];
    zFy += k.z[i] * kk * k.x[i];
  }
  const double gx = zFx + xs * f, gy = zFy + ys * f;
  double wx, wy;
  if constexpr (N == 2) {
    // S has rank one (x_2 = -x_1, y_2 = -y_1): eq. 8 is over-determined and its
    // least-squares answer is F_iz = f/2 + [x_i y_i] (x_1 g_x + y_1 g_y) / nI^2 * 2.
    // Whether it balances the load is for two_contact_balances to say.
    const double w = 2.0 * (k.x[0] * gx + k.y[0] * gy) / (nI * nI);
    wx = w * k.x[0];
    wy = w * k.y[0];
  } else {
    wx = (Syy * gx - Sxy * gy) / det;
    wy = (Sxx * gy - Sxy * gx) / det;
  }
  const double fz_mean = f * inv_n;

  // Interaction (eq. 15-20) without normalising e_i: with d_i^2 = |q_i|^2,
  // A_i = along_i d_i = F_iz z_i (the planar part is perpendicular to the offset)
  // and T_i = tang_i d_i, eq. 20's s = max_i (T_i / mu_i + A_i) / d_i^2.
  double s = 0;
  const double min_d2 = 1e-18 * L2 * inv_n;
#pragma GCC unroll 8
  for (int i = 0; i < n; ++i) {
    const double planar_d2 = k.x[i] * k.x[i] + k.y[i] * k.y[i];
    const double d2 = planar_d2 + k.z[i] * k.z[i];
    ok &= d2 > min_d2;  // else contact i sits at the centroid
    k.D2[i] = d2;
    k.Fzb[i] = fz_mean + k.x[i] * wx + k.y[i] * wy;
    k.A[i] = k.Fzb[i] * k.z[i];
    const double Feq2 = kk * kk * planar_d2 + k.Fzb[i] * k.Fzb[i];
    k.T[i] = __builtin_sqrt(max2(d2 * Feq2 - k.A[i] * k.A[i], 0.0));
    const double m = in.mu(i);
    s = max2(s, max2(k.T[i] + m * k.A[i], 0.0) / (m * d2));
  }

  k.Ox = Ox, k.Oy = Oy, k.Oz = Oz;
  k.Fx = Fx, k.Fy = Fy, k.Fz = Fz, k.Mx = Mx, k.My = My, k.Mz = Mz;
  k.f2 = f2, k.m2 = m2, k.L2 = L2;
  k.f = f, k.inv_f = inv_f, k.ux = ux, k.uy = uy, k.uz = uz, k.c = c;
  k.ax = ax, k.ay = ay, k.az = az;
  k.Xx = Xx, k.Xy = Xy, k.Xz = Xz, k.Yx = Yx, k.Yy = Yy, k.Yz = Yz;
  k.xs = xs, k.ys = ys, k.k = kk, k.s = s, k.ok = ok;
}

// Contact i's forces on the object, in O: the equilibrating part R Feq_B, the
// interaction part -s r_i (= -F_iI e_i), and their sum.
struct Force {
  double qx, qy, qz, Ix, Iy, Iz, Gx, Gy, Gz;
};
template <int N>
GRASP_KW_INLINE Force contact_force(const Core<N>& k, int i) {
  const double bx = -k.k * k.y[i], by = k.k * k.x[i], bz = k.Fzb[i];
  Force o;
  o.qx = k.Xx * bx + k.Yx * by + k.ux * bz;
  o.qy = k.Xy * bx + k.Yy * by + k.uy * bz;
  o.qz = k.Xz * bx + k.Yz * by + k.uz * bz;
  o.Ix = -k.s * k.rx[i], o.Iy = -k.s * k.ry[i], o.Iz = -k.s * k.rz[i];
  o.Gx = o.qx + o.Ix, o.Gy = o.qy + o.Iy, o.Gz = o.qz + o.Iz;
  return o;
}

// The largest |F_i|^2 a grasp may need before it counts as near-singular:
// (kMaxForceRatio (|F| + |M|/L))^2, M about the centroid, L = sqrt(L2 / N).
template <int N>
GRASP_KW_INLINE double force_bound2(const Core<N>& k) {
  const double bound =
      kMaxForceRatio * (k.f + __builtin_sqrt(k.m2) / __builtin_sqrt(k.L2 * (1.0 / N)));
  return bound * bound;
}

// Predicted tan(phi) = T_i / (s d_i^2 - A_i): NaN where the finger would pull, 0 for
// no force at all (detail::friction_ratio). Spelled so that it if-converts.
GRASP_KW_INLINE double tan_phi(double T, double normal_scaled) {
  const double ratio = T / normal_scaled;
  const double no_force = __builtin_fabs(normal_scaled) + T == 0.0 ? 0.0 : kNaN;
  return normal_scaled > 0.0 ? ratio : no_force;
}

// The sums of the forces and of their moments about O, for the residual.
struct Sums {
  double Fx{0}, Fy{0}, Fz{0}, Mx{0}, My{0}, Mz{0};
};
template <int N>
GRASP_KW_INLINE void accumulate(const Core<N>& k, int i, const Force& g, Sums& s) {
  s.Fx += g.Gx;
  s.Fy += g.Gy;
  s.Fz += g.Gz;
  s.Mx += k.ry[i] * g.Gz - k.rz[i] * g.Gy;
  s.My += k.rz[i] * g.Gx - k.rx[i] * g.Gz;
  s.Mz += k.rx[i] * g.Gy - k.ry[i] * g.Gx;
}

// The equilibrium residual: |sum F_i - F|, |sum r_i x F_i - M| and their relative
// size. The squeeze s L n stands in for sum |F_i| (= s sum d_i plus the smaller
// equilibrating part), which the general path measures exactly.
struct Residual {
  double force, moment, relative;
};
template <int N>
GRASP_KW_INLINE Residual residual(const Core<N>& k, const Sums& s) {
  const double L = __builtin_sqrt(k.L2 * (1.0 / N));
  Residual r;
  r.force = __builtin_sqrt((s.Fx - k.Fx) * (s.Fx - k.Fx) + (s.Fy - k.Fy) * (s.Fy - k.Fy) +
                           (s.Fz - k.Fz) * (s.Fz - k.Fz));
  r.moment = __builtin_sqrt((s.Mx - k.Mx) * (s.Mx - k.Mx) + (s.My - k.My) * (s.My - k.My) +
                            (s.Mz - k.Mz) * (s.Mz - k.Mz));
  const double scale = k.f + __builtin_sqrt(k.m2) / L + k.s * L * N;
  r.relative = (r.force + r.moment / L) / scale;
  return r;
}

#undef GRASP_KW_INLINE

}  // namespace grasp::detail::kw
