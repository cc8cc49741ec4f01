#!/usr/bin/env python3
"""grasp.solve_batch against the same algorithm written in vectorised NumPy.

Kumar & Waldron's Method I with interaction forces along the centroid directions
(F_iI = s |p_i - O|, the smallest s that keeps every finger in its cone): the
algorithm the batched solver runs, written here for this benchmark as a NumPy user
would write it, whole-array operations over the B grasps (no Python loop). Both are
checked to agree before they are timed. Prints the median of --repeats runs of each,
in one process, and the ratio.

Usage: PYTHONPATH=build/python /usr/bin/python3 bench/solve_batch_numpy.py [--grasps 1000000]
"""

import argparse
import statistics
import time

import numpy as np

import grasp


def kw_numpy(P, mu, load):
    """Forces (B, n, 3), feasible (B,) and predicted tan(phi) (B, n) for B grasps."""
    B, n, _ = P.shape
    O = P.mean(axis=1)
    r = P - O[:, None, :]
    F, M0 = load[:, :3], load[:, 3:]
    M = M0 - np.cross(O, F)  # the load's moment about the centroid
    f2 = np.einsum("ij,ij->i", F, F)
    m2 = np.einsum("ij,ij->i", M, M)
    L2 = np.einsum("ijk,ijk->i", r, r)
    f = np.sqrt(f2)
    u = F / f[:, None]
    c = np.einsum("ij,ij->i", u, M)
    a = np.cross(F, M) / f2[:, None]  # the axis point nearest O, relative to O
    # Body frame: Z_B along the force, X_B and Y_B (Duff et al.'s construction).
    ux, uy, uz = u[:, 0], u[:, 1], u[:, 2]
    sign = np.copysign(1.0, uz)
    fa = -1.0 / (sign + uz)
    fb = ux * uy * fa
    X = np.stack([1.0 + sign * ux * ux * fa, sign * fb, -sign * ux], axis=1)
    Y = np.stack([fb, sign + uy * uy * fa, -uy], axis=1)
    xs = np.einsum("ij,ij->i", X, a)
    ys = np.einsum("ij,ij->i", Y, a)
    x = np.einsum("ijk,ik->ij", r, X)
    y = np.einsum("ijk,ik->ij", r, Y)
    z = np.einsum("ijk,ik->ij", r, u)
    Sxx = np.einsum("ij,ij->i", x, x)
    Syy = np.einsum("ij,ij->i", y, y)
    Sxy = np.einsum("ij,ij->i", x, y)
    nI = Sxx + Syy
    det = Sxx * Syy - Sxy * Sxy
    # Method I: planar forces from the twist (eq. 4), F_z from eq. 8.
    k = c / nI
    gx = -k * np.einsum("ij,ij->i", z, y) + xs * f
    gy = k * np.einsum("ij,ij->i", z, x) + ys * f
    wx = (Syy * gx - Sxy * gy) / det
    wy = (Sxx * gy - Sxy * gx) / det
    Fz = (f / n)[:, None] + x * wx[:, None] + y * wy[:, None]
    # Interaction along e_i: s from eq. 20, with d_i^2 = |p_i - O|^2.
    planar2 = x * x + y * y
    d2 = planar2 + z * z
    A = Fz * z
    T = np.sqrt(np.maximum(d2 * ((k * k)[:, None] * planar2 + Fz * Fz) - A * A, 0.0))
    s = np.maximum(np.max(np.maximum(T + mu * A, 0.0) / (mu * d2), axis=1), 0.0)
    # Forces in O: R (-k y, k x, F_z) - s r_i.
    bx, by = -k[:, None] * y, k[:, None] * x
    forces = (bx[:, :, None] * X[:, None, :] + by[:, :, None] * Y[:, None, :]
              + Fz[:, :, None] * u[:, None, :] - s[:, None, None] * r)
    normal = s[:, None] * d2 - A
    with np.errstate(divide="ignore", invalid="ignore"):
        tan_phi = np.where(normal > 0, T / normal, np.nan)
    feasible = ((f2 * L2 / n > 1e-24 * m2) & (L2 > 0) & (nI > 1e-12 * L2)
                & (det > 1e-12 * nI * nI) & (d2 > 1e-18 * (L2 / n)[:, None]).all(axis=1))
    return forces, feasible, tan_phi


def problems(count, n, seed):
    rng = np.random.default_rng(seed)
    dirs = rng.normal(size=(count, n, 3))
    dirs /= np.linalg.norm(dirs, axis=2, keepdims=True)
    P = 0.05 * dirs * rng.uniform(0.8, 1.2, size=(count, n, 1))
    mu = rng.uniform(0.2, 1.0, size=(count, n))
    load = np.concatenate([rng.normal(size=(count, 3)) * 5, rng.normal(size=(count, 3)) * 0.1],
                          axis=1)
    return P, mu, load


def median_seconds(fn, repeats):
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--grasps", type=int, default=1_000_000)
    ap.add_argument("--n", type=int, default=3)
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    P, mu, load = problems(args.grasps, args.n, seed=1)

    ours = grasp.solve_batch(P, None, mu, load, threads=1)
    forces, feasible, tan_phi = kw_numpy(P, mu, load)
    # The NumPy version has no fallback: the few grasps whose fast path degenerates
    # (solve_batch re-solves them with the general solver) are left out of the check.
    assert (ours.feasible[feasible]).all(), "the two disagree on feasibility"
    declined = int((ours.feasible & ~feasible).sum())
    f = feasible
    scale = np.abs(ours.forces[f]).max(axis=(1, 2))
    err = (np.abs(ours.forces[f] - forces[f]).max(axis=(1, 2))) / scale
    # Rounding differs (NumPy sums in another order); it grows only for near-singular
    # grasps, whose forces run to kilonewtons against a load of a few newtons.
    sane = scale < 1e3
    assert err[sane].max() < 1e-7, "the two disagree on the forces: %g" % err[sane].max()
    assert np.allclose(ours.tan_phi_predicted[f], tan_phi[f], rtol=1e-9, equal_nan=True)

    t_numpy = median_seconds(lambda: kw_numpy(P, mu, load), args.repeats)
    t_one = median_seconds(lambda: grasp.solve_batch(P, None, mu, load, threads=1), args.repeats)
    t_all = median_seconds(lambda: grasp.solve_batch(P, None, mu, load, threads=0), args.repeats)
    print("%d grasps of n = %d (%d feasible, %d of them by solve_batch's fallback, which the NumPy"
          " version lacks);" % (args.grasps, args.n, ours.feasible.sum(), declined))
    print("the two agree: force difference at most %.1e of the grasp's largest force for the"
          " %d grasps under 1 kN (median %.1e over all)" % (err[sane].max(), sane.sum(),
                                                          np.median(err)))
    print("median of %d runs:" % args.repeats)
    print("  NumPy, vectorised        %8.1f ms  %6.1f ns/grasp" % (1e3 * t_numpy, 1e9 * t_numpy / args.grasps))
    print("  solve_batch, 1 thread    %8.1f ms  %6.1f ns/grasp  %5.1fx NumPy" % (
        1e3 * t_one, 1e9 * t_one / args.grasps, t_numpy / t_one))
    print("  solve_batch, all cores   %8.1f ms  %6.1f ns/grasp  %5.1fx NumPy" % (
        1e3 * t_all, 1e9 * t_all / args.grasps, t_numpy / t_all))


if __name__ == "__main__":
    main()
