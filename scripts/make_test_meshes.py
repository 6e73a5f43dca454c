#!/usr/bin/env python3
"""Writes the small test meshes of data/meshes/ (pure Python, no downloads).

    python3 scripts/make_test_meshes.py [OUTDIR]

Every solid is closed and wound counter-clockwise seen from outside. Units: metres, except
hex_prism.stl, which is in millimetres (load it with MeshSpec.scale = 0.001, as STL files
from CAD tools usually are).

  box.obj          a 6 x 4 x 3 cm box (m), centred on the origin
  hex_prism.stl    a hexagonal prism, circumradius 25 mm, 50 mm tall along z (binary STL, mm)
  icosphere.ply    an icosphere of radius 3 cm, one subdivision: 42 vertices, 80 faces (ASCII PLY, m)
  wedge.gltf       a triangular prism: triangle of 6 cm base (x) and 4 cm depth (y), 3 cm tall (z) (glTF 2.0, embedded buffer, m)
  open_box.obj     box.obj with its top face missing: not closed, for the error test
"""

from __future__ import annotations

import base64
import math
import os
import struct
import sys


def box(hx, hy, hz):
    v = [(sx * hx, sy * hy, sz * hz) for sz in (-1, 1) for sy in (-1, 1) for sx in (-1, 1)]
    # vertex index = x + 2 y + 4 z bits
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    t = []
    for a, b, c, d in quads:
        t += [(a, b, c), (a, c, d)]
    return v, t


def prism(polygon, h):
    """A right prism over a counter-clockwise polygon in the xy plane, from z=-h/2 to h/2."""
    n = len(polygon)
    v = [(x, y, -h / 2) for x, y in polygon] + [(x, y, h / 2) for x, y in polygon]
    t = []
    for i in range(1, n - 1):
        t.append((0, i + 1, i))  # bottom, facing -z
        t.append((n, n + i, n + i + 1))  # top, facing +z
    for i in range(n):
        j = (i + 1) % n
        t += [(i, j, n + j), (i, n + j, n + i)]
    return v, t


def icosphere(r, subdivisions=1):
    p = (1 + math.sqrt(5)) / 2
    v = [
        (-1, p, 0),
        (1, p, 0),
        (-1, -p, 0),
        (1, -p, 0),
        (0, -1, p),
        (0, 1, p),
        (0, -1, -p),
        (0, 1, -p),
        (p, 0, -1),
        (p, 0, 1),
        (-p, 0, -1),
        (-p, 0, 1),
    ]
    t = [
        (0, 11, 5),
        (0, 5, 1),
        (0, 1, 7),
        (0, 7, 10),
        (0, 10, 11),
        (1, 5, 9),
        (5, 11, 4),
        (11, 10, 2),
        (10, 7, 6),
        (7, 1, 8),
        (3, 9, 4),
        (3, 4, 2),
        (3, 2, 6),
        (3, 6, 8),
        (3, 8, 9),
        (4, 9, 5),
        (2, 4, 11),
        (6, 2, 10),
        (8, 6, 7),
        (9, 8, 1),
    ]
    v = [tuple(c / math.sqrt(sum(x * x for x in q)) for c in q) for q in v]
    for _ in range(subdivisions):
        mid = {}

        def m(a, b, mid=mid):
            k = (min(a, b), max(a, b))
            if k not in mid:
                q = [(x + y) / 2 for x, y in zip(v[a], v[b])]
                n = math.sqrt(sum(x * x for x in q))
                v.append(tuple(x / n for x in q))
                mid[k] = len(v) - 1
            return mid[k]

        nt = []
        for a, b, c in t:
            ab, bc, ca = m(a, b), m(b, c), m(c, a)
            nt += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        t = nt
    return [tuple(r * x for x in q) for q in v], t


def fmt(x):
    return f"{x:.9g}"


def write_obj(path, v, t, comment):
    with open(path, "w") as f:
        f.write(f"# {comment}\n")
        for q in v:
            f.write("v " + " ".join(fmt(x) for x in q) + "\n")
        for a, b, c in t:
            f.write(f"f {a + 1} {b + 1} {c + 1}\n")


def normal(v, tri):
    a, b, c = (v[i] for i in tri)
    u = [b[k] - a[k] for k in range(3)]
    w = [c[k] - a[k] for k in range(3)]
    n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]]
    ln = math.sqrt(sum(x * x for x in n)) or 1.0
    return [x / ln for x in n]


def write_stl(path, v, t, comment):
    with open(path, "wb") as f:
        f.write(comment.encode()[:80].ljust(80, b" "))
        f.write(struct.pack("<I", len(t)))
        for tri in t:
            f.write(struct.pack("<3f", *normal(v, tri)))
            for i in tri:
                f.write(struct.pack("<3f", *v[i]))
            f.write(b"\0\0")


def write_ply(path, v, t, comment):
    with open(path, "w") as f:
        f.write(
            f"ply\nformat ascii 1.0\ncomment {comment}\nelement vertex {len(v)}\n"
            "property float x\nproperty float y\nproperty float z\n"
            f"element face {len(t)}\nproperty list uchar int vertex_indices\nend_header\n"
        )
        for q in v:
            f.write(" ".join(fmt(x) for x in q) + "\n")
        for a, b, c in t:
            f.write(f"3 {a} {b} {c}\n")


def write_gltf(path, v, t, comment):
    import json

    pos = b"".join(struct.pack("<3f", *q) for q in v)
    idx = b"".join(struct.pack("<3H", *tri) for tri in t)
    pad = (4 - len(pos) % 4) % 4
    buf = pos + b"\0" * pad + idx
    lo = [min(q[k] for q in v) for k in range(3)]
    hi = [max(q[k] for q in v) for k in range(3)]
    doc = {
        "asset": {
            "version": "2.0",
            "generator": "graspling scripts/make_test_meshes.py",
            "extras": {"comment": comment},
        },
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "mode": 4}]}],
        "buffers": [
            {
                "byteLength": len(buf),
                "uri": "data:application/octet-stream;base64," + base64.b64encode(buf).decode(),
            }
        ],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": len(pos), "target": 34962},
            {"buffer": 0, "byteOffset": len(pos) + pad, "byteLength": len(idx), "target": 34963},
        ],
        "accessors": [
            {
                "bufferView": 0,
                "componentType": 5126,
                "count": len(v),
                "type": "VEC3",
                "min": lo,
                "max": hi,
            },
            {"bufferView": 1, "componentType": 5123, "count": 3 * len(t), "type": "SCALAR"},
        ],
    }
    with open(path, "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")


def main(out):
    os.makedirs(out, exist_ok=True)
    v, t = box(0.03, 0.02, 0.015)
    write_obj(os.path.join(out, "box.obj"), v, t, "graspling test mesh: 6 x 4 x 3 cm box, metres")
    write_obj(
        os.path.join(out, "open_box.obj"),
        v,
        [x for x in t if x not in [(4, 5, 7), (4, 7, 6)]],
        "graspling test mesh: box with its top face missing (not closed), metres",
    )
    hexagon = [(25 * math.cos(k * math.pi / 3), 25 * math.sin(k * math.pi / 3)) for k in range(6)]
    v, t = prism(hexagon, 50)
    write_stl(os.path.join(out, "hex_prism.stl"), v, t, "graspling hex prism r25 h50 mm")
    v, t = icosphere(0.03, 1)
    write_ply(
        os.path.join(out, "icosphere.ply"), v, t, "graspling icosphere r 0.03 m, 1 subdivision"
    )
    v, t = prism([(-0.03, -0.02), (0.03, -0.02), (0.0, 0.02)], 0.03)
    # a triangular cross-section in the xy plane (6 cm base along x, 4 cm deep), 3 cm tall along z
    write_gltf(os.path.join(out, "wedge.gltf"), v, t, "graspling wedge, metres")


if __name__ == "__main__":
    main(
        sys.argv[1]
        if len(sys.argv) > 1
        else os.path.join(os.path.dirname(__file__), "..", "data", "meshes")
    )
