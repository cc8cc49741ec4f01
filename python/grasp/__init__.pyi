# Type hints for the grasp package (the extension grasp._grasp and __init__.py).
from dataclasses import dataclass
from os import PathLike
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

ArrayLike = npt.ArrayLike
Wrench = Union[Mapping[str, Sequence[float]], ArrayLike]
REASONS: Tuple[str, ...]

class Mesh:
    """A mesh file read and checked by load_mesh (metres, frame O)."""
    @property
    def vertices(self) -> npt.NDArray[np.float64]: ...  # (V, 3), read-only
    @property
    def triangles(self) -> npt.NDArray[np.int32]: ...  # (T, 3), read-only
    @property
    def file(self) -> str: ...
    @property
    def sha256(self) -> str: ...
    @property
    def format(self) -> str: ...
    @property
    def units(self) -> str: ...
    @property
    def scale(self) -> float: ...
    @property
    def bbox_min(self) -> npt.NDArray[np.float64]: ...
    @property
    def bbox_max(self) -> npt.NDArray[np.float64]: ...
    @property
    def closed(self) -> bool: ...
    @property
    def watertight(self) -> bool: ...
    @property
    def reoriented(self) -> bool: ...
    @property
    def components(self) -> int: ...
    @property
    def degenerate_dropped(self) -> int: ...
    @property
    def warnings(self) -> List[str]: ...

class Contacts:
    """A grasp's contacts as arrays, frame O."""
    def __len__(self) -> int: ...
    @property
    def position(self) -> npt.NDArray[np.float64]: ...  # (n, 3) [m]
    @property
    def normal(self) -> npt.NDArray[np.float64]: ...  # (n, 3) outward, unit
    @property
    def approach(self) -> npt.NDArray[np.float64]: ...  # (n, 3) finger axes
    @property
    def force(self) -> npt.NDArray[np.float64]: ...  # (n, 3) [N], on the object
    @property
    def normal_force(self) -> npt.NDArray[np.float64]: ...  # (n,) [N]
    @property
    def torsion(self) -> npt.NDArray[np.float64]: ...  # (n,) [N m]
    @property
    def tan_phi(self) -> npt.NDArray[np.float64]: ...  # (n,)
    @property
    def paper_force(self) -> npt.NDArray[np.float64]: ...  # (n, 3) [N]

class Grasp:
    """One planned grasp, an entry of Plan.grasps (best first)."""
    @property
    def rank(self) -> int: ...
    @property
    def score(self) -> float: ...
    @property
    def holds(self) -> bool: ...
    @property
    def force_closure(self) -> bool: ...
    @property
    def epsilon(self) -> float: ...
    @property
    def max_normal_force(self) -> float: ...
    @property
    def capacity(self) -> float: ...
    @property
    def posture(self) -> float: ...
    @property
    def suboptimality(self) -> float: ...
    @property
    def strategy(self) -> str: ...
    @property
    def forces_from(self) -> str: ...
    @property
    def n(self) -> int: ...
    @property
    def contacts(self) -> Contacts: ...
    @property
    def pose(self) -> npt.NDArray[np.float64]: ...  # 4x4 hand frame H in O
    @property
    def tcp(self) -> npt.NDArray[np.float64]: ...  # 4x4 TCP frame in O
    @property
    def flange(self) -> npt.NDArray[np.float64]: ...  # 4x4 flange frame in O
    @property
    def approach(self) -> npt.NDArray[np.float64]: ...  # (3,)
    @property
    def pregrasp_tcp(self) -> npt.NDArray[np.float64]: ...  # (3,) [m]
    @property
    def retreat_direction(self) -> npt.NDArray[np.float64]: ...  # (3,)
    @property
    def opening(self) -> float: ...
    @property
    def palm(self) -> Optional[npt.NDArray[np.float64]]: ...  # URDF hands: 4x4 root link in O
    @property
    def joint_names(self) -> List[str]: ...  # URDF hands: every moving joint
    @property
    def joints(self) -> npt.NDArray[np.float64]: ...  # (J,) at the grasp
    @property
    def pregrasp_joints(self) -> npt.NDArray[np.float64]: ...  # (J,) at the pre-grasp
    @property
    def joint_efforts(self) -> npt.NDArray[np.float64]: ...  # (J,) [N m or N]
    def to_dict(self) -> Dict[str, Any]: ...

class Plan:
    """The result of plan(): ranked grasps and what was planned."""
    @property
    def grasps(self) -> List[Grasp]: ...
    @property
    def holds(self) -> bool: ...
    @property
    def why_none(self) -> Optional[str]: ...
    @property
    def warnings(self) -> List[str]: ...
    @property
    def mesh(self) -> Dict[str, Any]: ...
    @property
    def load(self) -> Dict[str, Any]: ...
    @property
    def hand(self) -> Dict[str, Any]: ...
    @property
    def settings(self) -> Dict[str, Any]: ...
    @property
    def stats(self) -> Dict[str, Any]: ...
    def to_json(self) -> str: ...
    def to_dict(self) -> Dict[str, Any]: ...
    def __len__(self) -> int: ...

class Solution:
    """One grasp's forces, from solve()."""
    @property
    def feasible(self) -> bool: ...
    @property
    def reason(self) -> Optional[str]: ...
    @property
    def n(self) -> int: ...
    @property
    def forces(self) -> npt.NDArray[np.float64]: ...  # (n, 3) [N]
    @property
    def equilibrating_forces(self) -> npt.NDArray[np.float64]: ...
    @property
    def interaction_forces(self) -> npt.NDArray[np.float64]: ...
    @property
    def interaction(self) -> npt.NDArray[np.float64]: ...  # (n,) [N]
    @property
    def normal_force(self) -> npt.NDArray[np.float64]: ...
    @property
    def tan_phi(self) -> npt.NDArray[np.float64]: ...
    @property
    def tan_phi_predicted(self) -> npt.NDArray[np.float64]: ...
    @property
    def slips(self) -> npt.NDArray[np.bool_]: ...
    @property
    def centroid(self) -> npt.NDArray[np.float64]: ...
    @property
    def scale(self) -> float: ...
    @property
    def residual_relative(self) -> float: ...
    @property
    def max_normal_force(self) -> float: ...
    def to_json(self) -> str: ...
    def to_dict(self) -> Dict[str, Any]: ...

@dataclass(frozen=True)
class BatchSolution:
    forces: npt.NDArray[np.float64]  # (B, n, 3)
    feasible: npt.NDArray[np.bool_]  # (B,)
    reason: npt.NDArray[np.uint8]  # (B,) index into REASONS
    tan_phi: Optional[npt.NDArray[np.float64]]  # (B, n); None without normals
    tan_phi_predicted: npt.NDArray[np.float64]  # (B, n)
    normal_force: Optional[npt.NDArray[np.float64]]  # (B, n); None without normals
    interaction: npt.NDArray[np.float64]  # (B, n)
    scale: npt.NDArray[np.float64]  # (B,)
    slips: Optional[npt.NDArray[np.bool_]]  # (B, n); None without normals
    def __len__(self) -> int: ...
    def reasons(self) -> List[str]: ...

def load_mesh(
    path: Union[str, PathLike],
    *,
    units: Optional[str] = None,
    scale: Optional[float] = None,
    max_triangles: Optional[int] = None,
) -> Mesh: ...
def plan(
    mesh: Union[str, PathLike, Mesh],
    *,
    fingers: Optional[int] = None,
    mu: float = 0.5,
    seed: int = 0,
    top: int = 10,
    hand: Union[None, str, Mapping[str, Any]] = None,
    load: Union[None, str, Wrench] = None,
    units: Optional[str] = None,
    scale: Optional[float] = None,
    mass: Optional[float] = None,
    density: float = 1000.0,
    gravity: ArrayLike = (0.0, 0.0, -9.81),
    com: Optional[ArrayLike] = None,
    candidates: int = 1000,
    safety: float = 1.25,
    strategies: Optional[Sequence[str]] = None,
    weights: Optional[Mapping[str, float]] = None,
    rank_weights: Optional[Mapping[str, float]] = None,
    refine: int = 100,
    threads: int = 0,
    method: str = "I",
    interaction: str = "paper",
    max_triangles: Optional[int] = None,
) -> Plan: ...
def solve(
    positions: ArrayLike,
    normals: Optional[ArrayLike] = None,
    mu: Union[float, ArrayLike] = 0.5,
    *,
    load: Wrench,
    method: str = "I",
    interaction: str = "paper",
    feasibility_tolerance: float = 1e-9,
) -> Solution: ...
def solve_batch(
    positions: ArrayLike,
    normals: Optional[ArrayLike] = None,
    mu: Union[float, ArrayLike] = 0.5,
    load: Optional[ArrayLike] = None,
    *,
    threads: int = 0,
) -> BatchSolution: ...
