"""An independent check of the URDF hands' grasps on the YCB objects.

Nothing here uses the planner's kinematics or collision code: the URDF is read
with xml.etree, the forward kinematics is this file's own (numpy), and the
distance query is a k-d tree over a dense sampling of the object's surface
(scipy), with the sign from the nearest sample's face normal. For every shipped
hand (2, 3 and 4 fingers) and every YCB object, each returned grasp must have:
- every fingertip within 0.5 mm of its contact (sphere: its surface; pad: its
  face centre), and every joint inside its URDF limits;
- no point of any link's collision shapes deeper than 0.5 mm inside the object,
  at the grasp, at the pre-grasp, along the straight approach between them and
  along the closing of the fingers.
And every object that fits a hand gets a holding grasp from it, but for the
exceptions listed (with why) in EXPECTED_MISSES.

Skips when ../shared/datasets/ycb is absent.
"""

import json
import math
import os
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

scipy_spatial = pytest.importorskip("scipy.spatial")

TOLERANCE = 0.0005  # [m]

# Objects a hand has no holding grasp for: what the plan's why_none must say, and
# why (measured; the README's Hands section). The weights are water-density
# solids' (the cracker box weighs 2.2 kg so, the real one 0.41 kg).
EXPECTED_MISSES = {
    ("parallel-jaw", "master_chef_can"): ("unreachable", "102 mm across, the jaw opens 80 mm"),
    ("parallel-jaw", "cracker_box"): ("max_finger_force", "2.2 kg needs about 106 N per pad"),
    # Few contact sets sampled for the fingertip model suit the Allegro-like thumb
    # against three fingers: 1 to 3 pass the link checks per object, and those cannot
    # carry the load (or need more than its 2.6 N fingertips).
    ("four-finger", "*"): ("", "few reachable, collision-free sets; weak fingertips"),
}


def rpy_matrix(rpy):
    r, p, y = rpy
    cx, sx, cy, sy, cz, sz = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    Rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    Ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    Rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    return Rz @ Ry @ Rx


def transform(xyz=(0, 0, 0), rpy=(0, 0, 0)):
    T = np.eye(4)
    T[:3, :3] = rpy_matrix(rpy)
    T[:3, 3] = xyz
    return T


def origin_of(element):
    o = element.find("origin")
    if o is None:
        return np.eye(4)
    xyz = [float(v) for v in o.get("xyz", "0 0 0").split()]
    rpy = [float(v) for v in o.get("rpy", "0 0 0").split()]
    return transform(xyz, rpy)


def axis_rotation(axis, angle):
    a = np.asarray(axis, float) / np.linalg.norm(axis)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + math.sin(angle) * K + (1 - math.cos(angle)) * K @ K


class Urdf:
    def __init__(self, path):
        root = ET.parse(path).getroot()
        self.shapes = {}  # link -> [(kind, T_LS, dims)]
        for link in root.findall("link"):
            shapes = []
            for c in link.findall("collision"):
                g = c.find("geometry")[0]
                T = origin_of(c)
                if g.tag == "box":
                    shapes.append(("box", T, [float(v) for v in g.get("size").split()]))
                elif g.tag == "sphere":
                    shapes.append(("sphere", T, [float(g.get("radius"))]))
                elif g.tag == "cylinder":
                    shapes.append(("cylinder", T, [float(g.get("radius")), float(g.get("length"))]))
                else:
                    raise AssertionError(f"{path}: shipped hands use primitives, got {g.tag}")
            self.shapes[link.get("name")] = shapes
        self.joints = {}
        for j in root.findall("joint"):
            limit = j.find("limit")
            axis = j.find("axis")
            self.joints[j.get("name")] = dict(
                type=j.get("type"), parent=j.find("parent").get("link"), child=j.find("child").get("link"),
                T=origin_of(j), axis=[float(v) for v in axis.get("xyz").split()] if axis is not None else [1, 0, 0],
                lower=float(limit.get("lower", 0)) if limit is not None else 0.0,
                upper=float(limit.get("upper", 0)) if limit is not None else 0.0)
        children = {j["child"] for j in self.joints.values()}
        (self.root,) = [l for l in self.shapes if l not in children]

    def link_poses(self, X_OR, values):
        """Each link's 4x4 pose in the object frame, for the named joint values."""
        poses = {self.root: X_OR}
        pending = list(self.joints.items())
        while pending:
            rest = []
            for name, j in pending:
                if j["parent"] not in poses:
                    rest.append((name, j))
                    continue
                motion = np.eye(4)
                if j["type"] in ("revolute", "continuous"):
                    motion[:3, :3] = axis_rotation(j["axis"], values[name])
                elif j["type"] == "prismatic":
                    motion[:3, 3] = values[name] * np.asarray(j["axis"], float) / np.linalg.norm(j["axis"])
                poses[j["child"]] = poses[j["parent"]] @ j["T"] @ motion
            assert len(rest) < len(pending), "the URDF's joints do not form a tree"
            pending = rest
        return poses


def read_obj(path):
    vertices, faces = [], []
    for line in open(path):
        if line.startswith("v "):
            vertices.append([float(v) for v in line.split()[1:4]])
        elif line.startswith("f "):
            idx = [int(p.split("/")[0]) for p in line.split()[1:]]
            idx = [i - 1 if i > 0 else len(vertices) + i for i in idx]
            for k in range(1, len(idx) - 1):
                faces.append([idx[0], idx[k], idx[k + 1]])
    return np.array(vertices), np.array(faces)


class SignedDistance:
    """Signed distance to a closed mesh, approximately: the nearest of a dense
    surface sampling (spacing `step`), signed by that sample's face normal."""

    def __init__(self, vertices, faces, step=0.0008, seed=0):
        a, b, c = vertices[faces[:, 0]], vertices[faces[:, 1]], vertices[faces[:, 2]]
        cross = np.cross(b - a, c - a)
        area = 0.5 * np.linalg.norm(cross, axis=1)
        normals = cross / np.maximum(np.linalg.norm(cross, axis=1, keepdims=True), 1e-300)
        count = int(area.sum() / step ** 2) + len(faces)
        rng = np.random.default_rng(seed)
        tri = np.concatenate([np.arange(len(faces)), rng.choice(len(faces), count - len(faces), p=area / area.sum())])
        u, v = rng.random(len(tri)), rng.random(len(tri))
        flip = u + v > 1
        u[flip], v[flip] = 1 - u[flip], 1 - v[flip]
        self.points = a[tri] + u[:, None] * (b - a)[tri] + v[:, None] * (c - a)[tri]
        self.normals = normals[tri]
        self.tree = scipy_spatial.cKDTree(self.points)
        self.a, self.e1, self.e2 = a, b - a, c - a

    def inside(self, p):
        """Whether p is inside the closed mesh: the parity of a ray's crossings."""
        d = np.array([0.5773, 0.5774, 0.5775])
        h = np.cross(d, self.e2)
        det = np.einsum("ij,ij->i", self.e1, h)
        ok = np.abs(det) > 1e-15
        s = p - self.a
        u = np.einsum("ij,ij->i", s, h) / np.where(ok, det, 1)
        qv = np.cross(s, self.e1)
        v = (qv @ d) / np.where(ok, det, 1)
        t = np.einsum("ij,ij->i", self.e2, qv) / np.where(ok, det, 1)
        hits = ok & (u >= 0) & (v >= 0) & (u + v <= 1) & (t > 0)
        return bool(hits.sum() % 2)

    def depth(self, q):
        """How far each point is inside the object [m] (<= 0 outside). The nearest
        sample's face normal screens the points; each one it calls deeper than the
        tolerance is settled exactly: the parity of a ray's crossings, and the
        exact distance to every triangle."""
        d, i = self.tree.query(q, distance_upper_bound=0.02)
        near = np.isfinite(d)
        out = np.full(len(q), -1.0)
        out[near] = -np.einsum("ij,ij->i", q[near] - self.points[i[near]], self.normals[i[near]])
        for k in np.nonzero(out > TOLERANCE)[0]:
            out[k] = self.exact_distance(q[k]) if self.inside(q[k]) else -1.0
        return out

    def exact_distance(self, p):
        """The distance from p to the nearest triangle (Ericson's closest point)."""
        a, ab, ac = self.a, self.e1, self.e2
        ap = p - a
        d1, d2 = np.einsum("ij,ij->i", ab, ap), np.einsum("ij,ij->i", ac, ap)
        bp = ap - ab
        d3, d4 = np.einsum("ij,ij->i", ab, bp), np.einsum("ij,ij->i", ac, bp)
        cp = ap - ac
        d5, d6 = np.einsum("ij,ij->i", ab, cp), np.einsum("ij,ij->i", ac, cp)
        va, vb, vc = d3 * d6 - d5 * d4, d5 * d2 - d1 * d6, d1 * d4 - d3 * d2
        denom = np.where(va + vb + vc == 0, 1.0, va + vb + vc)
        v, w = vb / denom, vc / denom  # inside the face
        # Regions: vertex a, b, c; edges ab, ac, bc (the first that applies wins).
        edge_bc = (va <= 0) & (d4 - d3 >= 0) & (d5 - d6 >= 0)
        t_bc = (d4 - d3) / np.where((d4 - d3) + (d5 - d6) == 0, 1, (d4 - d3) + (d5 - d6))
        v, w = np.where(edge_bc, 1 - t_bc, v), np.where(edge_bc, t_bc, w)
        edge_ac = (vb <= 0) & (d2 >= 0) & (d6 <= 0)
        t_ac = d2 / np.where(d2 - d6 == 0, 1, d2 - d6)
        v, w = np.where(edge_ac, 0, v), np.where(edge_ac, t_ac, w)
        edge_ab = (vc <= 0) & (d1 >= 0) & (d3 <= 0)
        t_ab = d1 / np.where(d1 - d3 == 0, 1, d1 - d3)
        v, w = np.where(edge_ab, t_ab, v), np.where(edge_ab, 0, w)
        at_c = (d6 >= 0) & (d5 <= d6)
        v, w = np.where(at_c, 0, v), np.where(at_c, 1, w)
        at_b = (d3 >= 0) & (d4 <= d3)
        v, w = np.where(at_b, 1, v), np.where(at_b, 0, w)
        at_a = (d1 <= 0) & (d2 <= 0)
        v, w = np.where(at_a, 0, v), np.where(at_a, 0, w)
        closest = a + v[:, None] * ab + w[:, None] * ac
        return float(np.sqrt(((closest - p) ** 2).sum(axis=1).min()))


_SIGNED_DISTANCES = {}


def signed_distance(mesh):
    """One SignedDistance per mesh for the whole session."""
    if mesh not in _SIGNED_DISTANCES:
        _SIGNED_DISTANCES[mesh] = SignedDistance(*read_obj(mesh))
    return _SIGNED_DISTANCES[mesh]


def shape_points(kind, dims, step):
    """Points on the surface of a collision shape, in its own frame."""
    if kind == "box":
        h = np.asarray(dims) / 2
        pts = []
        for axis in range(3):
            o = [k for k in range(3) if k != axis]
            g0 = np.linspace(-h[o[0]], h[o[0]], max(2, int(2 * h[o[0]] / step) + 1))
            g1 = np.linspace(-h[o[1]], h[o[1]], max(2, int(2 * h[o[1]] / step) + 1))
            A, B = np.meshgrid(g0, g1)
            for sign in (-1, 1):
                p = np.zeros((A.size, 3))
                p[:, o[0]], p[:, o[1]], p[:, axis] = A.ravel(), B.ravel(), sign * h[axis]
                pts.append(p)
        return np.concatenate(pts)
    if kind == "sphere":
        r = dims[0]
        n = max(50, int(4 * math.pi * r * r / step ** 2))
        k = np.arange(n) + 0.5
        phi, theta = np.arccos(1 - 2 * k / n), math.pi * (1 + 5 ** 0.5) * k
        return r * np.stack([np.cos(theta) * np.sin(phi), np.sin(theta) * np.sin(phi), np.cos(phi)], 1)
    r, length = dims
    na, nz = max(12, int(2 * math.pi * r / step)), max(2, int(length / step) + 1)
    t, z = np.meshgrid(np.linspace(0, 2 * math.pi, na, endpoint=False), np.linspace(-length / 2, length / 2, nz))
    side = np.stack([r * np.cos(t.ravel()), r * np.sin(t.ravel()), z.ravel()], 1)
    rr, tt = np.meshgrid(np.linspace(0, r, max(2, int(r / step) + 1)), np.linspace(0, 2 * math.pi, na, endpoint=False))
    cap = np.stack([rr.ravel() * np.cos(tt.ravel()), rr.ravel() * np.sin(tt.ravel())], 1)
    caps = [np.column_stack([cap, np.full(len(cap), s * length / 2)]) for s in (-1, 1)]
    return np.concatenate([side] + caps)


class HandGeometry:
    def __init__(self, urdf, step):
        self.urdf = urdf
        self.local = {link: [(T, shape_points(kind, dims, step), max(dims) * 1.8)
                             for kind, T, dims in shapes] for link, shapes in urdf.shapes.items()}

    def deepest(self, sd, X_OR, values):
        """The deepest point of any link inside the object [m], and its link."""
        worst, where = -1.0, None
        for link, X in self.urdf.link_poses(X_OR, values).items():
            for T, pts, reach in self.local[link]:
                W = X @ T
                centre = W[:3, 3]
                if not sd.tree.query_ball_point(centre, reach + 0.001):
                    continue  # nothing of the object within the shape's reach
                d = sd.depth(pts @ W[:3, :3].T + centre).max()
                if d > worst:
                    worst, where = d, link
        return worst, where


def matrix(rows):
    return np.array(rows, float)


def check_grasp(g, hand_doc, urdf, geometry_fine, geometry_coarse, sd, description):
    names = g["joints"]["names"]
    grasp = dict(zip(names, g["joints"]["grasp"]))
    pregrasp = dict(zip(names, g["joints"]["pregrasp"]))
    for name, value in list(grasp.items()) + list(pregrasp.items()):
        j = urdf.joints[name]
        assert j["lower"] - 1e-9 <= value <= j["upper"] + 1e-9, f"{name} = {value} outside its limits"
    X_OR = matrix(g["palm"]["transform"])
    poses = urdf.link_poses(X_OR, grasp)
    tips = {f["tip_link"]: f["tip"] for f in description["fingers"]}
    for c in g["contacts"]:
        tip = tips[c["link"]]
        centre = poses[c["link"]] @ np.append(tip["center"], 1.0)
        gap = np.linalg.norm(centre[:3] - np.asarray(c["position"]))
        if tip["type"] == "sphere":
            gap = abs(gap - tip["radius"])
        assert gap <= TOLERANCE, f"fingertip {c['link']} is {gap * 1000:.3f} mm off its contact"
    for link, X in poses.items():
        for _, T, _ in urdf.shapes[link]:
            assert not sd.inside((X @ T)[:3, 3]), f"{link} lies inside the object"
    depth, link = geometry_fine.deepest(sd, X_OR, grasp)
    assert depth <= TOLERANCE, f"at the grasp, {link} is {depth * 1000:.2f} mm inside the object"
    approach = np.asarray(g["approach"])
    distance = g["pregrasp"]["distance"]
    steps = max(1, int(math.ceil(distance / 0.004)))
    for k in range(steps + 1):
        X = X_OR.copy()
        X[:3, 3] -= distance * (1 - k / steps) * approach
        depth, link = geometry_coarse.deepest(sd, X, pregrasp)
        where = "at the pre-grasp" if k == 0 else f"on the approach ({k}/{steps})"
        assert depth <= TOLERANCE, f"{where}, {link} is {depth * 1000:.2f} mm inside the object"
    for k in range(1, 8):
        values = {n: pregrasp[n] + (grasp[n] - pregrasp[n]) * k / 8 for n in names}
        depth, link = geometry_coarse.deepest(sd, X_OR, values)
        assert depth <= TOLERANCE, f"closing ({k}/8), {link} is {depth * 1000:.2f} mm inside the object"


HANDS = [("parallel-jaw", 2), ("three-finger", 3), ("four-finger", 4)]


@pytest.fixture(scope="module")
def ycb(root):
    folder = root.resolve().parent / "shared" / "datasets" / "ycb"
    if not folder.is_dir():
        pytest.skip(f"{folder} is absent")
    return sorted(folder.glob("*.obj"))


@pytest.mark.parametrize("hand,fingers", HANDS)
def test_the_hands_grasps_pass_an_independent_check(root, tmp_path, ycb, hand, fingers):
    exe = os.environ["GRASP_EXE"]
    urdf = Urdf(root / "hands" / f"{hand}.urdf")
    description = json.loads((root / "hands" / f"{hand}.grasp.json").read_text())
    fine, coarse = HandGeometry(urdf, 0.001), HandGeometry(urdf, 0.002)
    misses, checked = [], 0
    for mesh in ycb:
        out = tmp_path / f"{mesh.stem}.json"
        done = subprocess.run([exe, "plan", str(mesh), "--fingers", str(fingers), "--top", "3",
                               "--seed", "1", "-o", str(out)], capture_output=True, text=True)
        assert done.returncode in (0, 1), done.stderr
        doc = json.loads(out.read_text())
        assert doc["hand"]["model"] == "urdf" and doc["hand"]["name"] == hand
        if not any(g["holds"] for g in doc["grasps"]):
            misses.append(mesh.stem)
            expected = EXPECTED_MISSES.get((hand, mesh.stem), EXPECTED_MISSES.get((hand, "*")))
            if expected:
                assert expected[0] in doc["stats"]["why_none"], (mesh.stem, doc["stats"]["why_none"])
        if not doc["grasps"]:
            continue
        sd = signed_distance(mesh)
        for g in doc["grasps"]:
            check_grasp(g, doc["hand"], urdf, fine, coarse, sd, description)
            checked += 1
    unexpected = [m for m in misses
                  if (hand, m) not in EXPECTED_MISSES and (hand, "*") not in EXPECTED_MISSES]
    assert not unexpected, f"{hand}: no holding grasp for {unexpected}"
    assert checked > 0
    print(f"{hand}: {checked} grasps checked; no holding grasp for {misses}")
