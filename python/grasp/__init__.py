"""grasp: fingertip grasp planning and Kumar & Waldron's fast force distribution.

The Python face of the grasp library (the README's "Python" section):

- ``load_mesh(path, units=..., scale=...)`` reads a mesh as ``grasp plan`` does;
- ``plan(mesh_or_path, fingers=3, mu=0.5, seed=0, top=10, ...)`` plans ranked grasps
  with the CLI's options and defaults; ``Plan.to_json()`` is what ``grasp plan``
  prints;
- ``solve(positions, normals, mu, load=...)`` solves one grasp's finger forces;
- ``solve_batch(positions, normals, mu, load)`` solves many grasps at once with the
  batched solver, on NumPy arrays, without the GIL.

Frames and signs: every position and vector is in the object frame O, in metres
and newtons; normals point OUT of the object; forces are forces the fingers apply
ON the object; a load is the wrench the fingers must apply together (minus the
weight, for a held object).

Bad input raises ValueError with the field named; unreadable files raise OSError.
"""

from dataclasses import dataclass
from typing import Optional

import numpy as np

from ._grasp import (  # noqa: F401  (re-exported)
    REASONS,
    Contacts,
    Grasp,
    Mesh,
    Plan,
    Solution,
    _solve_batch,
    load_mesh,
    plan,
    solve,
)

__version__ = "0.1.0"

__all__ = [
    "BatchSolution",
    "Contacts",
    "Grasp",
    "Mesh",
    "Plan",
    "REASONS",
    "Solution",
    "load_mesh",
    "plan",
    "solve",
    "solve_batch",
]


@dataclass(frozen=True)
class BatchSolution:
    """The answers of solve_batch for B grasps of n contacts (frame O, SI units).

    forces: (B, n, 3) force of each finger ON the object [N].
    feasible: (B,) bool, whether the grasp has a force distribution.
    reason: (B,) uint8, why not: an index into grasp.REASONS (0 = feasible).
    tan_phi: (B, n) tangential over normal force against the given normals; NaN
        for infeasible grasps or where a finger would pull; None without normals.
    tan_phi_predicted: (B, n) the same against e_i, the direction to the centroid.
    normal_force: (B, n) force along each inward normal [N]; None without normals.
    interaction: (B, n) F_iI, the squeeze along -e_i [N].
    scale: (B,) the interaction scale s, F_iI = s |p_i - O| [N/m].
    slips: (B, n) bool, tan_phi > mu or the finger would pull; None without normals.
    """

    forces: np.ndarray
    feasible: np.ndarray
    reason: np.ndarray
    tan_phi: Optional[np.ndarray]
    tan_phi_predicted: np.ndarray
    normal_force: Optional[np.ndarray]
    interaction: np.ndarray
    scale: np.ndarray
    slips: Optional[np.ndarray]

    def __len__(self) -> int:
        return len(self.feasible)

    def reasons(self) -> list:
        """reason as sentences, one per grasp."""
        return [REASONS[r] for r in self.reason]


def solve_batch(positions, normals=None, mu=0.5, load=None, *, threads=0) -> BatchSolution:
    """Solves many grasps at once with the batched Kumar-Waldron solver.

    positions: (B, n, 3) contact points [m], 2 <= n <= 8, object frame O.
    normals: (B, n, 3) outward normals (normalised here), or None (then only the predicted
        friction is known, and tan_phi, normal_force and slips are None).
    mu: one number, (B,) one per grasp, or (B, n) one per contact.
    load: (6,) for every grasp or (B, 6) one per grasp: [fx, fy, fz, mx, my, mz],
        the force [N] the fingers apply together and its moment about the ORIGIN of
        O [N m] (a weight W through the centre of mass c: force -W, moment c x -W).
    threads: worker threads (0, the default: all cores, as plan); the answers do not
        depend on it.

    Every grasp's answer equals grasp.solve(..., method="I", interaction="centroid")
    on it, bit for bit (for n <= 4 the same as the default interaction "paper").
    The arrays are converted to float64 once; the solve runs without the GIL.
    Raises ValueError naming the first bad grasp ("positions[17, 2]: ...").
    """
    if load is None:
        raise ValueError("load: required: (6,) or (B, 6) [fx, fy, fz, mx, my, mz]")
    return BatchSolution(**_solve_batch(positions, normals, mu, load, threads))
