#!/usr/bin/env python3
"""Writes grasp's small example and test meshes (Python 3 standard library only).

Every mesh is closed and outward-oriented (triangles counter-clockwise seen from
outside), in METRES, in the object frame O:

  hex_nut   hexagonal prism, flats 25 mm from the axis (the paper's example a), height 10 mm,
            a round hole of radius 8 mm (a 24-gon) along z; z in [-5, 5] mm
  cylinder  radius 30 mm, height 100 mm, 48 segments, axis z; z in [-50, 50] mm
  box       60 x 40 x 100 mm, centred on the origin
  sphere    icosphere (3 subdivisions, 1280 triangles), radius 40 mm, at the origin
  mug       a cup (outer radius 40, inner 35, height 90, base 5 mm; axis z, z in
            [-45, 45] mm) and a handle (a segment of a torus in the xz-plane, on +x);
            two closed components, the handle's ends sunk into the cup's wall

Usage:
  python3 scripts/make_meshes.py                 # writes meshes/ and tests/data/mesh/
  python3 scripts/make_meshes.py --out-dir DIR   # the meshes into DIR instead
  python3 scripts/make_meshes.py --sphere-triangles 100000 OUT.obj
                                                 # one UV sphere (r 40 mm) on demand

The box is also written in every format the loader is tested with: binary and
ASCII STL, ASCII PLY, OFF, glTF (embedded base64 buffer), GLB, COLLADA and 3MF.
The files are deterministic: running the script twice gives identical bytes.
"""

import argparse
import base64
import io
import json
import math
import os
import random
import struct
import sys
import zipfile

MM = 0.001  # metres per millimetre
MAX_COMMITTED_BYTES = 300_000


# ----------------------------------------------------------------------------
# Mesh building


class Mesh:
    """An indexed triangle mesh: vertices (x, y, z) in metres, triangles (i, j, k)."""

    def __init__(self, name):
        self.name = name
        self.v = []
        self.f = []

    def add_vertex(self, p):
        self.v.append(tuple(float(c) for c in p))
        return len(self.v) - 1

    def add_tri(self, a, b, c):
        if a != b and b != c and a != c:  # collapsed quads on an axis give repeats
            self.f.append((a, b, c))

    def add_quad(self, a, b, c, d):
        self.add_tri(a, b, c)
        self.add_tri(a, c, d)

    def append(self, other):
        base = len(self.v)
        self.v.extend(other.v)
        self.f.extend((a + base, b + base, c + base) for a, b, c in other.f)

    def flip(self):
        self.f = [(a, c, b) for a, b, c in self.f]

    def signed_volume(self):
        vol = 0.0
        for a, b, c in self.f:
            (ax, ay, az), (bx, by, bz), (cx, cy, cz) = self.v[a], self.v[b], self.v[c]
            vol += (ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx))
        return vol / 6.0

    def orient_outward(self):
        """Flips the (consistently oriented, closed) mesh if it faces inward."""
        if self.signed_volume() < 0:
            self.flip()
        return self


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def norm(a):
    return math.sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2])


def check_closed(mesh):
    """Raises unless every edge is used exactly twice, once in each direction, there
    is no degenerate triangle, and the mesh encloses a positive volume."""
    directed = {}
    for t in mesh.f:
        for i in range(3):
            e = (t[i], t[(i + 1) % 3])
            if e in directed:
                raise AssertionError(f"{mesh.name}: directed edge {e} used twice (bad orientation)")
            directed[e] = True
    for a, b in directed:
        if (b, a) not in directed:
            raise AssertionError(f"{mesh.name}: edge ({a}, {b}) has no opposite (not closed)")
    for a, b, c in mesh.f:
        area2 = norm(cross(sub(mesh.v[b], mesh.v[a]), sub(mesh.v[c], mesh.v[a])))
        if not area2 > 1e-14:
            raise AssertionError(f"{mesh.name}: degenerate triangle ({a}, {b}, {c})")
    if not mesh.signed_volume() > 0:
        raise AssertionError(f"{mesh.name}: encloses a negative volume (inward-facing)")


def box(sx, sy, sz, name="box"):
    m = Mesh(name)
    for z in (-sz / 2, sz / 2):
        for y in (-sy / 2, sy / 2):
            for x in (-sx / 2, sx / 2):
                m.add_vertex((x, y, z))
    # vertex index = ix + 2 iy + 4 iz; each face counter-clockwise seen from outside
    for q in ((0, 2, 3, 1),   # z-
              (4, 5, 7, 6),   # z+
              (0, 1, 5, 4),   # y-
              (2, 6, 7, 3),   # y+
              (0, 4, 6, 2),   # x-
              (1, 3, 7, 5)):  # x+
        m.add_quad(*q)
    return m


def revolve(profile, segments, name):
    """Surface of revolution about z of a polyline of (r, z) points whose first and
    last points lie on the axis (r = 0), so the surface is closed."""
    m = Mesh(name)
    rings = []
    for r, z in profile:
        if r == 0.0:
            i = m.add_vertex((0.0, 0.0, z))
            rings.append([i] * segments)
        else:
            rings.append([m.add_vertex((r * math.cos(2 * math.pi * j / segments),
                                        r * math.sin(2 * math.pi * j / segments), z))
                          for j in range(segments)])
    for a, b in zip(rings, rings[1:]):
        for j in range(segments):
            k = (j + 1) % segments
            m.add_quad(a[j], a[k], b[k], b[j])
    return m.orient_outward()


def cylinder(radius, height, segments, name="cylinder"):
    h = height / 2
    return revolve([(0.0, -h), (radius, -h), (radius, h), (0.0, h)], segments, name)


def hex_nut(circumradius, height, hole_radius, hole_segments=24, name="nut"):
    """A hexagonal prism with a round hole along z; hole_segments a multiple of 6."""
    assert hole_segments % 6 == 0
    per = hole_segments // 6
    m = Mesh(name)
    h = height / 2
    outer = {}
    inner = {}
    for s, z in ((0, -h), (1, h)):
        outer[s] = [m.add_vertex((circumradius * math.cos(math.pi / 3 * k),
                                  circumradius * math.sin(math.pi / 3 * k), z)) for k in range(6)]
        inner[s] = [m.add_vertex((hole_radius * math.cos(2 * math.pi * j / hole_segments),
                                  hole_radius * math.sin(2 * math.pi * j / hole_segments), z))
                    for j in range(hole_segments)]
    o0, o1, i0, i1 = outer[0], outer[1], inner[0], inner[1]
    for k in range(6):  # outer flats, facing out
        n = (k + 1) % 6
        m.add_quad(o0[k], o0[n], o1[n], o1[k])
    for j in range(hole_segments):  # the hole's wall, facing the axis
        n = (j + 1) % hole_segments
        m.add_quad(i0[j], i1[j], i1[n], i0[n])
    # The annuli: over each flat k, the arc of the hole from 60k to 60(k+1) degrees.
    top, bottom = [], []
    for k in range(6):
        n = (k + 1) % 6
        arc = [(per * k + j) % hole_segments for j in range(per + 1)]
        mid = per // 2
        tris = [("o", k, "o", n, "i", arc[mid])]
        for j in range(per):
            corner = k if j < mid else n
            tris.append(("o", corner, "i", arc[j + 1], "i", arc[j]))
        for t in tris:
            top.append(t)
            bottom.append(t)
    for s, tris in ((1, top), (0, bottom)):
        for t in tris:
            idx = [(outer if t[2 * q] == "o" else inner)[s][t[2 * q + 1]] for q in range(3)]
            if s == 1:
                m.add_tri(*idx)  # counter-clockwise seen from +z
            else:
                m.add_tri(idx[0], idx[2], idx[1])
    return m


def icosphere(radius, subdivisions, name="sphere"):
    t = (1 + math.sqrt(5)) / 2
    pts = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t),
           (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
             (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
             (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    pts = [tuple(c / norm(p) for c in p) for p in pts]
    for _ in range(subdivisions):
        mids = {}

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in mids:
                p = tuple((pts[a][i] + pts[b][i]) / 2 for i in range(3))
                pts.append(tuple(c / norm(p) for c in p))
                mids[key] = len(pts) - 1
            return mids[key]

        new = []
        for a, b, c in faces:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            new += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = new
    m = Mesh(name)
    for p in pts:
        m.add_vertex(tuple(radius * c for c in p))
    for f in faces:
        m.add_tri(*f)
    return m.orient_outward()


def uv_sphere(radius, lon, lat, name="sphere"):
    """A UV sphere: lon meridians, lat bands; 2 lon (lat - 1) triangles."""
    profile = [(0.0, -radius)]
    for i in range(1, lat):
        a = -math.pi / 2 + math.pi * i / lat
        profile.append((radius * math.cos(a), radius * math.sin(a)))
    profile.append((0.0, radius))
    return revolve(profile, lon, name)


def uv_sphere_with_triangles(radius, n):
    """The UV sphere with exactly n triangles (n even, n >= 6), its bands as close
    to square as n allows."""
    if n < 6 or n % 2:
        raise ValueError(f"--sphere-triangles {n}: must be an even number >= 6")
    half = n // 2  # = lon * (lat - 1)
    best = None
    for bands in range(1, half + 1):  # bands = lat - 1
        if half % bands:
            continue
        lon = half // bands
        if lon < 3:
            continue
        score = abs(math.log(lon / (2.0 * (bands + 1))))  # square cells: lon ~ 2 lat
        if best is None or score < best[0]:
            best = (score, lon, bands + 1)
    _, lon, lat = best
    return uv_sphere(radius, lon, lat, name=f"sphere_{n}")


def bump(p, k):
    """p moved radially by 20 % sin(k azimuth) sin(k polar angle) (poles stay put)."""
    r = norm(p)
    if r == 0.0:
        return p
    polar = math.acos(max(-1.0, min(1.0, p[2] / r)))
    azimuth = math.atan2(p[1], p[0])
    f = 1.0 + 0.2 * math.sin(k * azimuth) * math.sin(k * polar)
    return tuple(c * f for c in p)


def torus_tube(center_x, major, minor, theta0, arc_segments, tube_segments, name):
    """A segment of a torus in the xz-plane (axis y through (center_x, 0, 0)), the
    centre line at angles [-theta0, theta0] from +x, closed by flat end caps."""
    m = Mesh(name)
    rings, centres = [], []
    for i in range(arc_segments + 1):
        th = -theta0 + 2 * theta0 * i / arc_segments
        er = (math.cos(th), 0.0, math.sin(th))
        c = (center_x + major * er[0], 0.0, major * er[2])
        centres.append(c)
        ring = []
        for j in range(tube_segments):
            ph = 2 * math.pi * j / tube_segments
            ring.append(m.add_vertex((c[0] + minor * math.cos(ph) * er[0], minor * math.sin(ph),
                                      c[2] + minor * math.cos(ph) * er[2])))
        rings.append(ring)
    for a, b in zip(rings, rings[1:]):
        for j in range(tube_segments):
            k = (j + 1) % tube_segments
            m.add_quad(a[j], b[j], b[k], a[k])
    c0, c1 = m.add_vertex(centres[0]), m.add_vertex(centres[-1])
    for j in range(tube_segments):
        k = (j + 1) % tube_segments
        m.add_tri(c0, rings[0][j], rings[0][k])
        m.add_tri(c1, rings[-1][k], rings[-1][j])
    return m.orient_outward()


def mug(name="mug"):
    R, r, H, base = 40 * MM, 35 * MM, 90 * MM, 5 * MM
    h = H / 2
    cup = revolve([(0.0, -h), (R, -h), (R, h), (r, h), (r, -h + base), (0.0, -h + base)], 48, "cup")
    check_closed(cup)
    # The handle's centre line: radius 25 mm about (40 mm, 0, 0); its ends at x = 37.5 mm,
    # in the middle of the wall, so the end caps lie inside the wall's material.
    major, minor, wall_mid = 25 * MM, 6 * MM, (R + r) / 2
    theta0 = math.acos((wall_mid - R) / major)
    handle = torus_tube(R, major, minor, theta0, 24, 16, "handle")
    check_closed(handle)
    m = Mesh(name)
    m.append(cup)
    m.append(handle)
    return m


# ----------------------------------------------------------------------------
# Writers


def num(x):
    """Shortest text for a coordinate, rounded to 0.1 nm; no "-0"."""
    x = round(x, 10)
    if x == 0:
        return "0"
    s = repr(x)
    return s[:-2] if s.endswith(".0") else s


def f32(x):
    return struct.unpack("<f", struct.pack("<f", x))[0]


def facet_normal(mesh, t):
    n = cross(sub(mesh.v[t[1]], mesh.v[t[0]]), sub(mesh.v[t[2]], mesh.v[t[0]]))
    length = norm(n)
    return tuple(c / length for c in n)


def obj_bytes(mesh, comment):
    out = [f"# {line}\n" for line in comment.splitlines()]
    out.append(f"o {mesh.name}\n")
    out += [f"v {num(x)} {num(y)} {num(z)}\n" for x, y, z in mesh.v]
    out += [f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in mesh.f]
    return "".join(out).encode()


def stl_binary_bytes(mesh, comment):
    header = comment.encode()[:80].ljust(80, b" ")
    assert not header.startswith(b"solid")
    out = [header, struct.pack("<I", len(mesh.f))]
    for t in mesh.f:
        vals = facet_normal(mesh, t) + mesh.v[t[0]] + mesh.v[t[1]] + mesh.v[t[2]]
        out.append(struct.pack("<12fH", *vals, 0))
    return b"".join(out)


def stl_ascii_bytes(mesh):
    out = [f"solid {mesh.name}\n"]
    for t in mesh.f:
        n = facet_normal(mesh, t)
        out.append(f"  facet normal {num(n[0])} {num(n[1])} {num(n[2])}\n    outer loop\n")
        for i in t:
            out.append("      vertex {} {} {}\n".format(*map(num, mesh.v[i])))
        out.append("    endloop\n  endfacet\n")
    out.append(f"endsolid {mesh.name}\n")
    return "".join(out).encode()


def ply_bytes(mesh, comment):
    out = ["ply\n", "format ascii 1.0\n"]
    out += [f"comment {line}\n" for line in comment.splitlines()]
    out += [f"element vertex {len(mesh.v)}\n", "property float x\n", "property float y\n",
            "property float z\n", f"element face {len(mesh.f)}\n",
            "property list uchar int vertex_indices\n", "end_header\n"]
    out += [f"{num(x)} {num(y)} {num(z)}\n" for x, y, z in mesh.v]
    out += [f"3 {a} {b} {c}\n" for a, b, c in mesh.f]
    return "".join(out).encode()


def ply_binary_bytes(mesh):
    head = (f"ply\nformat binary_little_endian 1.0\nelement vertex {len(mesh.v)}\n"
            "property float x\nproperty float y\nproperty float z\n"
            f"element face {len(mesh.f)}\nproperty list uchar int vertex_indices\nend_header\n")
    body = b"".join(struct.pack("<3f", *p) for p in mesh.v)
    body += b"".join(struct.pack("<B3i", 3, *t) for t in mesh.f)
    return head.encode() + body


def off_bytes(mesh, comment):
    out = ["OFF\n"] + [f"# {line}\n" for line in comment.splitlines()]
    out.append(f"{len(mesh.v)} {len(mesh.f)} 0\n")
    out += [f"{num(x)} {num(y)} {num(z)}\n" for x, y, z in mesh.v]
    out += [f"3 {a} {b} {c}\n" for a, b, c in mesh.f]
    return "".join(out).encode()


def gltf_document(meshes, nodes, scene_nodes):
    """A glTF 2.0 document and its binary buffer. meshes: list of Mesh; nodes: list of
    glTF node dicts (referring to meshes by index); scene_nodes: the root nodes."""
    blob = bytearray()
    views, accessors, gmeshes = [], [], []
    for m in meshes:
        pos = b"".join(struct.pack("<3f", *p) for p in m.v)
        lo = [min(f32(p[i]) for p in m.v) for i in range(3)]
        hi = [max(f32(p[i]) for p in m.v) for i in range(3)]
        big = len(m.v) > 65535
        idx = b"".join(struct.pack("<3I" if big else "<3H", *t) for t in m.f)
        for data, target in ((pos, 34962), (idx, 34963)):
            views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(data),
                          "target": target})
            blob += data
            blob += b"\0" * (-len(blob) % 4)
        accessors.append({"bufferView": len(views) - 2, "componentType": 5126,
                          "count": len(m.v), "type": "VEC3", "min": lo, "max": hi})
        accessors.append({"bufferView": len(views) - 1, "componentType": 5125 if big else 5123,
                          "count": 3 * len(m.f), "type": "SCALAR"})
        gmeshes.append({"name": m.name, "primitives": [
            {"attributes": {"POSITION": len(accessors) - 2}, "indices": len(accessors) - 1,
             "mode": 4}]})
    doc = {"asset": {"version": "2.0", "generator": "grasp scripts/make_meshes.py (metres)"},
           "scene": 0, "scenes": [{"nodes": scene_nodes}], "nodes": nodes, "meshes": gmeshes,
           "buffers": [{"byteLength": len(blob)}], "bufferViews": views, "accessors": accessors}
    return doc, bytes(blob)


def gltf_bytes(doc, blob):
    doc = json.loads(json.dumps(doc))
    doc["buffers"][0]["uri"] = ("data:application/octet-stream;base64,"
                                + base64.b64encode(blob).decode())
    return (json.dumps(doc, indent=1) + "\n").encode()


def glb_bytes(doc, blob):
    js = json.dumps(doc, separators=(",", ":")).encode()
    js += b" " * (-len(js) % 4)
    blob = blob + b"\0" * (-len(blob) % 4)
    total = 12 + 8 + len(js) + 8 + len(blob)
    return (struct.pack("<4sII", b"glTF", 2, total) + struct.pack("<I4s", len(js), b"JSON") + js
            + struct.pack("<I4s", len(blob), b"BIN\0") + blob)


def dae_bytes(mesh, comment, matrix=None, unit_meter=1.0, unit_name="meter"):
    """COLLADA 1.4.1, Z up. matrix: an optional 4x4 row-major node transform."""
    pos = " ".join(num(c) for p in mesh.v for c in p)
    idx = " ".join(str(i) for t in mesh.f for i in t)
    mat = ""
    if matrix is not None:
        mat = "<matrix sid=\"transform\">" + " ".join(num(c) for row in matrix for c in row) + \
              "</matrix>"
    n = mesh.name
    return f"""<?xml version="1.0" encoding="utf-8"?>
<!-- {comment} -->
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset>
    <contributor><authoring_tool>grasp scripts/make_meshes.py</authoring_tool></contributor>
    <created>2000-01-01T00:00:00</created>
    <modified>2000-01-01T00:00:00</modified>
    <unit name="{unit_name}" meter="{unit_meter}"/>
    <up_axis>Z_UP</up_axis>
  </asset>
  <library_geometries>
    <geometry id="{n}-mesh" name="{n}">
      <mesh>
        <source id="{n}-positions">
          <float_array id="{n}-positions-array" count="{3 * len(mesh.v)}">{pos}</float_array>
          <technique_common>
            <accessor source="#{n}-positions-array" count="{len(mesh.v)}" stride="3">
              <param name="X" type="float"/>
              <param name="Y" type="float"/>
              <param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="{n}-vertices">
          <input semantic="POSITION" source="#{n}-positions"/>
        </vertices>
        <triangles count="{len(mesh.f)}">
          <input semantic="VERTEX" source="#{n}-vertices" offset="0"/>
          <p>{idx}</p>
        </triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene" name="scene">
      <node id="{n}" name="{n}" type="NODE">
        {mat}
        <instance_geometry url="#{n}-mesh"/>
      </node>
    </visual_scene>
  </library_visual_scenes>
  <scene>
    <instance_visual_scene url="#scene"/>
  </scene>
</COLLADA>
""".encode()


def threemf_bytes(mesh, unit="meter"):
    """A 3MF package. 3MF's default unit is the millimetre; these files say unit="meter"."""
    verts = "".join(f'<vertex x="{num(x)}" y="{num(y)}" z="{num(z)}"/>\n' for x, y, z in mesh.v)
    tris = "".join(f'<triangle v1="{a}" v2="{b}" v3="{c}"/>\n' for a, b, c in mesh.f)
    model = f"""<?xml version="1.0" encoding="UTF-8"?>
<model unit="{unit}" xml:lang="en-US" xmlns="http://schemas.microsoft.com/3dmanufacturing/core/2015/02">
<metadata name="Title">{mesh.name}</metadata>
<resources>
<object id="1" name="{mesh.name}" type="model">
<mesh>
<vertices>
{verts}</vertices>
<triangles>
{tris}</triangles>
</mesh>
</object>
</resources>
<build>
<item objectid="1"/>
</build>
</model>
"""
    content_types = """<?xml version="1.0" encoding="UTF-8"?>
<Types xmlns="http://schemas.openxmlformats.org/package/2006/content-types">
<Default Extension="rels" ContentType="application/vnd.openxmlformats-package.relationships+xml"/>
<Default Extension="model" ContentType="application/vnd.ms-package.3dmanufacturing-3dmodel+xml"/>
</Types>
"""
    rels = """<?xml version="1.0" encoding="UTF-8"?>
<Relationships xmlns="http://schemas.openxmlformats.org/package/2006/relationships">
<Relationship Target="/3D/3dmodel.model" Id="rel0" Type="http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel"/>
</Relationships>
"""
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as z:
        for name, text in (("[Content_Types].xml", content_types), ("_rels/.rels", rels),
                           ("3D/3dmodel.model", model)):
            info = zipfile.ZipInfo(name, date_time=(1980, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            z.writestr(info, text)
    return buf.getvalue()


def corrupt_3mf(data):
    """The package with one byte of the model's compressed data flipped (a CRC error)."""
    info = zipfile.ZipFile(io.BytesIO(data)).getinfo("3D/3dmodel.model")
    at = info.header_offset + 30 + len(info.filename.encode()) + len(info.extra)
    out = bytearray(data)
    out[at + info.compress_size // 3] ^= 0x55
    return bytes(out)


def write(path, data, limit=MAX_COMMITTED_BYTES):
    if limit is not None and len(data) > limit:
        raise AssertionError(f"{path}: {len(data)} bytes, over the {limit}-byte limit")
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    with open(path, "wb") as f:
        f.write(data)


# ----------------------------------------------------------------------------
# The meshes and fixtures


def scaled(mesh, s, name=None):
    m = Mesh(name or mesh.name)
    m.v = [tuple(s * c for c in p) for p in mesh.v]
    m.f = list(mesh.f)
    return m


def write_meshes(out_dir):
    meshes = {
        # The paper's example (a): the contacts sit 25 mm from the axis at the centres
        # of the flats, so the flats are 25 mm out and the corners 25 / cos(30 deg).
        "hex_nut": (hex_nut(25 * MM / math.cos(math.pi / 6), 10 * MM, 8 * MM, 24, name="hex_nut"),
                    "hex nut: flats 25 mm from the axis (corners 28.87 mm), height 10 mm, "
                    "hole r 8 mm (24-gon)"),
        "cylinder": (cylinder(30 * MM, 100 * MM, 48), "cylinder: r 30 mm, h 100 mm, 48 segments"),
        "box": (box(60 * MM, 40 * MM, 100 * MM), "box: 60 x 40 x 100 mm, centred"),
        "sphere": (icosphere(40 * MM, 3), "icosphere: r 40 mm, 3 subdivisions"),
        "mug": (mug(), "mug: cup R 40 / r 35 mm, h 90 mm, base 5 mm, torus-segment handle; "
                       "2 closed components"),
    }
    written = []
    for name, (m, what) in meshes.items():
        if name != "mug":
            check_closed(m)
        else:
            if not m.signed_volume() > 0:
                raise AssertionError("mug: negative volume")
        comment = (f"grasp {what}\nunits: metres; closed, counter-clockwise seen from outside\n"
                   f"{len(m.v)} vertices, {len(m.f)} triangles; written by scripts/make_meshes.py")
        path = os.path.join(out_dir, f"{name}.obj")
        write(path, obj_bytes(m, comment))
        written.append((path, len(m.f)))

    b = meshes["box"][0]
    note = "grasp box 60 x 40 x 100 mm, in metres, from scripts/make_meshes.py"
    doc, blob = gltf_document([b], [{"name": "box", "mesh": 0}], [0])
    for fname, data in (("box.stl", stl_binary_bytes(b, note)),
                        ("box_ascii.stl", stl_ascii_bytes(b)),
                        ("box.ply", ply_bytes(b, note)),
                        ("box.off", off_bytes(b, note)),
                        ("box.gltf", gltf_bytes(doc, blob)),
                        ("box.glb", glb_bytes(doc, blob)),
                        ("box.dae", dae_bytes(b, note)),
                        ("box.3mf", threemf_bytes(b))):
        path = os.path.join(out_dir, fname)
        write(path, data)
        written.append((path, len(b.f)))
    return written


def write_fixtures(fix_dir):
    """Small files for tests/mesh_test.cpp: special but valid ones, and broken ones."""
    b = box(60 * MM, 40 * MM, 100 * MM)
    files = {}

    # Units: the box in millimetres (load with scale 0.001).
    bmm = scaled(b, 1000.0, "box_mm")
    files["box_mm.obj"] = obj_bytes(bmm, "the grasp box in MILLIMETRES (60 x 40 x 100)")
    files["box_mm.stl"] = stl_binary_bytes(bmm, "the grasp box in MILLIMETRES, binary STL")

    # Two OBJ objects, each half of the box with its own copies of the vertices: the
    # loader must weld them into one closed box of 8 vertices.
    out = ["# two objects, each half of the box (z- and x-,y- faces / the rest), own vertices\n"]
    halves = (b.f[0:2] + b.f[4:6] + b.f[8:10], b.f[2:4] + b.f[6:8] + b.f[10:12])
    base = 1
    for name, tris in zip(("lower", "upper"), halves):
        out.append(f"o {name}\n")
        used = sorted({i for t in tris for i in t})
        local = {i: base + k for k, i in enumerate(used)}
        out += ["v {} {} {}\n".format(*map(num, b.v[i])) for i in used]
        out += [f"f {local[x]} {local[y]} {local[z]}\n" for x, y, z in tris]
        base += len(used)
    files["two_objects.obj"] = "".join(out).encode()

    # glTF with a node tree: a root translated by (0, 0, 1) with three children that
    # instance the box mesh: (a) translated +0.1 x, (b) translated -0.1 x and turned
    # 90 degrees about z, (c) translated +0.3 y and scaled (-1, 2, 1), a mirror.
    s = math.sqrt(0.5)
    nodes = [{"name": "root", "translation": [0, 0, 1], "children": [1, 2, 3]},
             {"name": "a", "mesh": 0, "translation": [0.1, 0, 0]},
             {"name": "b", "mesh": 0, "translation": [-0.1, 0, 0], "rotation": [0, 0, s, s]},
             {"name": "c", "mesh": 0, "translation": [0, 0.3, 0], "scale": [-1, 2, 1]}]
    doc, blob = gltf_document([b], nodes, [0])
    files["node_tree.gltf"] = gltf_bytes(doc, blob)

    # COLLADA with a node matrix (translate (1, 2, 3)) and unit "millimeter": the
    # file's coordinates are the box in mm.
    files["box_matrix_mm.dae"] = dae_bytes(
        bmm, "the box in mm, node matrix translating by (1000, 2000, 3000) mm",
        matrix=((1, 0, 0, 1000), (0, 1, 0, 2000), (0, 0, 1, 3000), (0, 0, 0, 1)),
        unit_meter=0.001, unit_name="millimeter")

    # 3MF in millimetres (the format's default unit, no unit attribute).
    files["box_mm.3mf"] = threemf_bytes(bmm, unit="millimeter")

    # A quad and a pentagon (to be triangulated) and degenerate triangles to drop.
    files["degenerate.obj"] = (
        b"# a unit square as a quad, plus degenerate triangles: a repeated index and a\n"
        b"# zero-area (collinear) one; and an unused vertex\n"
        b"v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 5 5 5\n"
        b"f 1 2 3 4\nf 1 2 2\nf 1 2 5\n")

    # Broken files.
    files["empty.stl"] = b""
    files["empty.obj"] = b""
    files["whitespace.obj"] = b"\n\n   \n"
    rng = random.Random(12345)
    noise = bytes(rng.getrandbits(8) for _ in range(4096))
    files["random.stl"] = noise
    files["random.obj"] = noise
    files["random.ply"] = noise
    files["random.glb"] = noise
    files["random.3mf"] = noise
    files["random.bin"] = noise
    full = stl_binary_bytes(b, "a box, truncated after 5 of its 12 facets")
    files["truncated.stl"] = full[:84 + 5 * 50 + 17]
    files["truncated_ascii.stl"] = stl_ascii_bytes(b)[:700]
    files["garbage_ascii.stl"] = (
        b"solid broken\n  facet normal 0 0 1\n    outer loop\n      vertex 0 0 0\n"
        b"      vertex one two three\n      vertex 0 1\n    endloop\n  endfacet\n"
        b"  this is not STL at all\n")
    files["truncated.ply"] = ply_bytes(b, "a box, cut off in its faces")[:-60]
    files["truncated_binary.ply"] = ply_binary_bytes(b)[:-30]  # assimp 5.2 crashes on it
    files["truncated.off"] = off_bytes(b, "a box, cut off in its faces")[:-30]
    files["truncated.3mf"] = threemf_bytes(b)[:-100]
    files["corrupt.3mf"] = corrupt_3mf(threemf_bytes(b))  # assimp 5.2 aborts on it
    files["truncated_header.ply"] = ply_bytes(b, "a box")[:60]  # assimp 5.2 loops forever
    files["bad_index_list.dae"] = dae_bytes(b, "a stray character in the <p> list").replace(
        b"<p>0 2 3 0 3 1", b"<p>0 2 3 0 3{1")  # assimp 5.2 loops forever
    files["truncated.glb"] = glb_bytes(*gltf_document([b], [{"mesh": 0}], [0]))[:-40]
    files["unknown.xyzzy"] = b"this is a text file, not a mesh in any format\n"
    files["not_a_mesh.txt"] = b"Hello. This is plain text and no mesh format at all.\n"
    files["only_vertices.obj"] = b"# vertices but no faces\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
    files["only_lines.obj"] = b"# a polyline, no faces\nv 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2 3\n"
    files["only_degenerate.obj"] = b"# collinear points only\nv 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n"
    files["nan.obj"] = b"v nan 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 3 4\nf 2 4 3\nf 1 4 2\n"
    files["inf.obj"] = b"v 1e39 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"
    files["bad_index.obj"] = b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n"
    for name, data in files.items():
        write(os.path.join(fix_dir, name), data, limit=20_000)
    return sorted(files)


def main(argv):
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out-dir", default=os.path.join(root, "meshes"),
                    help="where the meshes go (default: meshes/ of the repository)")
    ap.add_argument("--fixtures-dir", default=os.path.join(root, "tests", "data", "mesh"),
                    help="where the loader's test fixtures go (default: tests/data/mesh/)")
    ap.add_argument("--no-fixtures", action="store_true", help="do not write the fixtures")
    ap.add_argument("--sphere-triangles", type=int, metavar="N",
                    help="instead, write one UV sphere of exactly N triangles to OUT")
    ap.add_argument("--radius", type=float, default=40 * MM,
                    help="the sphere's radius in metres for --sphere-triangles (default 0.04)")
    ap.add_argument("--bumps", type=int, default=0, metavar="K",
                    help="with --sphere-triangles: displace the sphere radially by "
                         "20%% sin(K azimuth) sin(K polar), a lumpy non-convex object")
    ap.add_argument("out", nargs="?", metavar="OUT", help="the output .obj for --sphere-triangles")
    args = ap.parse_args(argv)

    if args.sphere_triangles is not None:
        if not args.out:
            ap.error("--sphere-triangles needs an output path OUT")
        try:
            m = uv_sphere_with_triangles(args.radius, args.sphere_triangles)
        except ValueError as e:
            ap.error(str(e))
        if args.bumps:
            m.v = [bump(p, args.bumps) for p in m.v]
        check_closed(m)
        comment = (f"UV sphere{' with %d bumps' % args.bumps if args.bumps else ''}, radius {args.radius} m, {len(m.f)} triangles, {len(m.v)} vertices\n"
                   "units: metres; closed, counter-clockwise seen from outside\n"
                   "written by scripts/make_meshes.py --sphere-triangles (not committed)")
        write(args.out, obj_bytes(m, comment), limit=None)
        print(f"{args.out}: {len(m.f)} triangles, {len(m.v)} vertices")
        return 0
    if args.out:
        ap.error(f"unexpected argument {args.out!r} (OUT goes with --sphere-triangles)")

    for path, n in write_meshes(args.out_dir):
        print(f"{os.path.relpath(path, root)}: {n} triangles, {os.path.getsize(path)} bytes")
    if not args.no_fixtures:
        names = write_fixtures(args.fixtures_dir)
        print(f"{os.path.relpath(args.fixtures_dir, root)}/: {len(names)} fixtures")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
