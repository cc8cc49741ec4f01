#!/usr/bin/env python3
# %% [markdown]
# # Plan a grasp on a YCB object and plot its finger forces
#
# A notebook-style script (the `# %%` cells open as a notebook in Jupyter or VS
# Code; it also runs as a plain script). It plans grasps on one YCB object with the
# `grasp` module, prints the best grasps, and draws the object with the contacts
# and the force each finger applies ON the object.
#
#     /usr/bin/python3 examples/plot_forces.py [MESH] [-o forces.png]
#
# MESH defaults to the mustard bottle of ../shared/datasets/ycb/, or to
# meshes/mug.obj when the dataset is not there.

# %%
import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # write a file; no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import grasp  # noqa: E402

root = Path(__file__).resolve().parents[1]
ycb = root.parent / "shared" / "datasets" / "ycb" / "mustard_bottle.obj"
parser = argparse.ArgumentParser(description="Plan a grasp and plot its finger forces.")
parser.add_argument("mesh", nargs="?", default=str(ycb if ycb.exists() else root / "meshes" / "mug.obj"))
parser.add_argument("-o", "--output", default="forces.png")
parser.add_argument("--fingers", type=int, default=3)
args = parser.parse_args()

# %% Load the mesh once; plan it (the same grasps as `grasp plan MESH --seed 0`).
mesh = grasp.load_mesh(args.mesh)
plan = grasp.plan(mesh, fingers=args.fingers, seed=0, top=5)
print(mesh)
print("load: %.3f kg" % plan.load["mass"], "->", np.round(plan.load["force"], 3), "N")
for g in plan.grasps:
    print("  #%d score %.3f holds %-5s max normal force %.2f N  epsilon %.3f  %s"
          % (g.rank, g.score, g.holds, g.max_normal_force, g.epsilon, g.strategy))

# %% The best grasp: contacts, normals and forces as NumPy arrays (frame O, SI units).
best = plan.grasps[0]
c = best.contacts
print("forces [N]:\n", np.round(c.force, 3))
print("sum of forces [N]:", np.round(c.force.sum(axis=0), 6), "(the load:", plan.load["force"], ")")

# %% Draw the object, the contacts, their normals and the finger forces.
fig = plt.figure(figsize=(7, 7))
ax = fig.add_subplot(projection="3d")
v, t = mesh.vertices, mesh.triangles
ax.plot_trisurf(v[:, 0], v[:, 1], v[:, 2], triangles=t, color="lightgrey", alpha=0.25,
                linewidth=0)
size = float(np.linalg.norm(mesh.bbox_max - mesh.bbox_min))
arrow = 0.3 * size / max(np.linalg.norm(c.force, axis=1).max(), 1e-12)
p, f, n = c.position, c.force, c.normal
ax.scatter(p[:, 0], p[:, 1], p[:, 2], color="black", s=30, label="contacts")
ax.quiver(p[:, 0], p[:, 1], p[:, 2], f[:, 0] * arrow, f[:, 1] * arrow, f[:, 2] * arrow,
          color="tab:red", label="finger forces (on the object)")
ax.quiver(p[:, 0], p[:, 1], p[:, 2], n[:, 0] * 0.1 * size, n[:, 1] * 0.1 * size,
          n[:, 2] * 0.1 * size, color="tab:blue", label="outward normals")
lo, hi = mesh.bbox_min, mesh.bbox_max
mid, half = (lo + hi) / 2, (hi - lo).max() / 2
ax.set_xlim(mid[0] - half, mid[0] + half)
ax.set_ylim(mid[1] - half, mid[1] + half)
ax.set_zlim(mid[2] - half, mid[2] + half)
ax.set_xlabel("x [m]")
ax.set_ylabel("y [m]")
ax.set_zlabel("z [m]")
ax.set_title("%s: grasp #1, max normal force %.2f N" % (Path(args.mesh).name, best.max_normal_force))
ax.legend(loc="upper left")
fig.savefig(args.output, dpi=110)
print("wrote", args.output)
