"""What the viewer and the renderer draw: each body of an Episode's world as a triangle mesh in
its body frame, with a colour by what it is, and the poses of a frame as arrays.

Shapes are triangulated here from their dimensions (box, sphere, capsule, cylinder, convex
hull), so a drawing shows the collision geometry the engine simulates, pad cube by pad cube.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from .. import _graspling as g

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]

# RGB in [0, 1] by body kind: skin for the arm and hand, a lighter pink for the pad cubes (so
# a deforming lattice stands out), the target in blue, the presenter grey.
COLOURS: dict[str, tuple[float, float, float]] = {
    "arm": (0.86, 0.70, 0.58),
    "hand": (0.93, 0.76, 0.64),
    "pad": (0.98, 0.55, 0.55),
    "target": (0.25, 0.50, 0.85),
    "presenter": (0.60, 0.60, 0.60),
    "other": (0.70, 0.70, 0.70),
}
ARM_LINKS = ("base", "torso", "shoulder", "upper_arm", "forearm", "wrist")
HAND_LINKS = ("palm", "thumb", "index", "middle", "ring", "little", "finger")


def kind_of(name: str) -> str:
    """The kind of a body by its name: 'pad', 'hand', 'arm', 'target', 'presenter', 'other'."""
    n = name.lower()
    if "_pad_" in n:
        return "pad"
    if "target" in n:
        return "target"
    if "presenter" in n:
        return "presenter"
    if any(n.startswith(k) for k in ARM_LINKS):
        return "arm"
    if any(n.startswith(k) for k in HAND_LINKS):
        return "hand"
    return "other"


def _sphere(radius: float, rings: int = 8, segments: int = 12) -> tuple[FloatArray, IntArray]:
    verts = [(0.0, 0.0, radius)]
    for i in range(1, rings):
        th = np.pi * i / rings
        for j in range(segments):
            ph = 2 * np.pi * j / segments
            verts.append(
                (
                    radius * np.sin(th) * np.cos(ph),
                    radius * np.sin(th) * np.sin(ph),
                    radius * np.cos(th),
                )
            )
    verts.append((0.0, 0.0, -radius))
    faces = []
    for j in range(segments):
        faces.append((0, 1 + j, 1 + (j + 1) % segments))
    for i in range(rings - 2):
        a, b = 1 + i * segments, 1 + (i + 1) * segments
        for j in range(segments):
            k = (j + 1) % segments
            faces += [(a + j, b + j, b + k), (a + j, b + k, a + k)]
    last = len(verts) - 1
    base = 1 + (rings - 2) * segments
    for j in range(segments):
        faces.append((base + j, last, base + (j + 1) % segments))
    return np.array(verts, float), np.array(faces, np.int64)


def _tube(
    radius: float, length: float, caps: str, segments: int = 16
) -> tuple[FloatArray, IntArray]:
    """A cylinder along x, as graspling's shapes lie (`caps` 'flat'), or a capsule (`caps`
    'round': hemispheres added)."""
    h = length / 2
    ring = [
        (radius * np.cos(a), radius * np.sin(a))
        for a in np.linspace(0, 2 * np.pi, segments, endpoint=False)
    ]
    verts = [(x, y, -h) for x, y in ring] + [(x, y, h) for x, y in ring]
    faces = []
    for j in range(segments):
        k = (j + 1) % segments
        faces += [(j, k, segments + k), (j, segments + k, segments + j)]
    if caps == "flat":
        bottom, top = len(verts), len(verts) + 1
        verts += [(0.0, 0.0, -h), (0.0, 0.0, h)]
        for j in range(segments):
            k = (j + 1) % segments
            faces += [(bottom, k, j), (top, segments + j, segments + k)]
        return _along_x(np.array(verts, float)), np.array(faces, np.int64)
    sv, sf = _sphere(radius, 8, segments)
    out_v, out_f = [np.array(verts, float)], [np.array(faces, np.int64)]
    n = len(verts)
    for sign in (-1.0, 1.0):
        keep = sv[:, 2] * sign >= -1e-12
        v = sv.copy()
        v[:, 2] += sign * h
        idx = np.full(len(sv), -1)
        idx[keep] = np.arange(keep.sum()) + n
        f = sf[np.all(keep[sf], axis=1)]
        out_v.append(v[keep])
        out_f.append(idx[f])
        n += int(keep.sum())
    return _along_x(np.vstack(out_v)), np.vstack(out_f)


def _along_x(v: FloatArray) -> FloatArray:
    """Built along z, turned to lie along x (a cyclic swap of the axes keeps the winding)."""
    return v[:, [2, 0, 1]]


def _box(half: FloatArray) -> tuple[FloatArray, IntArray]:
    x, y, z = half
    verts = np.array(
        [[sx * x, sy * y, sz * z] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], float
    )
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    faces = [(a, b, c) for a, b, c, _ in quads] + [(a, c, d) for a, _, c, d in quads]
    return verts, np.array(faces, np.int64)


def _hull(points: FloatArray) -> tuple[FloatArray, IntArray]:
    """The convex hull's triangles (gift wrapping over point triples; hulls here are small)."""
    p = np.asarray(points, float)
    n = len(p)
    centre = p.mean(axis=0)
    scale = max(1e-12, float(np.ptp(p, axis=0).max()))
    faces: list[tuple[int, int, int]] = []
    for i in range(n):
        for j in range(i + 1, n):
            for k in range(j + 1, n):
                normal = np.cross(p[j] - p[i], p[k] - p[i])
                norm = np.linalg.norm(normal)
                if norm < 1e-12 * scale * scale:
                    continue
                normal /= norm
                side = (p - p[i]) @ normal
                tol = 1e-9 * scale
                if np.all(side <= tol):
                    faces.append((i, j, k) if (centre - p[i]) @ normal < 0 else (i, k, j))
                elif np.all(side >= -tol):
                    faces.append((i, k, j) if (centre - p[i]) @ normal > 0 else (i, j, k))
    return p, np.array(faces, np.int64).reshape(-1, 3)


def triangulate(shape: object) -> tuple[FloatArray, IntArray]:
    """Vertices (V, 3; m, body frame) and triangles (F, 3; outward, counter-clockwise) of a shape."""
    if isinstance(shape, g.physics.Box):
        return _box(np.asarray(shape.half_extents, float))
    if isinstance(shape, g.physics.Sphere):
        return _sphere(float(shape.radius))
    if isinstance(shape, g.physics.Capsule):
        return _tube(float(shape.radius), float(shape.length), "round")
    if isinstance(shape, g.physics.Cylinder):
        return _tube(float(shape.radius), float(shape.length), "flat")
    if isinstance(shape, g.physics.ConvexHull):
        return _hull(np.array([np.asarray(q, float) for q in shape.points]))
    raise TypeError(f"triangulate: not a graspling shape: {type(shape).__name__}")


@dataclass(frozen=True)
class Part:
    """One body to draw: its slot (row of the frame's poses), name, kind, colour and mesh."""

    slot: int
    name: str
    kind: str
    colour: tuple[float, float, float]
    vertices: FloatArray  # (V, 3), m, body frame
    faces: IntArray  # (F, 3)


def parts_of(episode: g.experiment.Episode) -> list[Part]:
    """Every live body of an episode's world as a Part, in slot order."""
    parts = []
    for b in episode.bodies():
        v, f = triangulate(b.shape)
        kind = kind_of(b.name)
        parts.append(Part(int(b.slot), b.name, kind, COLOURS[kind], v, f))
    return parts


def rotation(wxyz: npt.ArrayLike) -> FloatArray:
    """The rotation matrix (3, 3) of a unit quaternion (w, x, y, z); (N, 3, 3) for (N, 4)."""
    q = np.asarray(wxyz, float)
    w, x, y, z = np.moveaxis(q, -1, 0)
    m = np.stack(
        [
            1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
            2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
            2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y),
        ],
        axis=-1,
    )  # fmt: skip
    return m.reshape(q.shape[:-1] + (3, 3))
