"""``graspling retina``: present a target at a position and write what the retina sees (paper §5).

The target (the default cylinder, or ``--mesh FILE``) is held by the presenter at
``--target X Y Z`` (m, world frame) on the chosen backend; after a few steps the retina, a
fixed pinhole camera above the arm, rasterises it. The PNG shows the target's pixels in
white and the centroid of the projection as a red cross; the printed location is the
retina-centred (x, y, z) the reach network takes: x and y normalised to [-1, 1] across the
image (x right, y down), z the depth in metres along the optical axis, from the physics state.
"""

from __future__ import annotations

import argparse
import json
import struct
import zlib
from collections.abc import Sequence
from typing import Any

import numpy as np
import numpy.typing as npt

from . import _graspling as g
from ._util import int_in, nonempty


def write_png(path: str, rgb: npt.ArrayLike) -> None:
    """Writes an H x W x 3 uint8 array as an 8-bit RGB PNG (no dependency beyond zlib)."""
    pixels = np.ascontiguousarray(rgb, dtype=np.uint8)
    h, w, _ = pixels.shape
    raw = b"".join(b"\x00" + pixels[i].tobytes() for i in range(h))  # filter type 0 per row

    def chunk(tag: bytes, data: bytes) -> bytes:
        return (
            struct.pack(">I", len(data))
            + tag
            + data
            + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)
        )

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)))
        f.write(chunk(b"IDAT", zlib.compress(raw, 9)))
        f.write(chunk(b"IEND", b""))


def retina_image(frame: g.vision.RetinaFrame, scale: int = 4) -> npt.NDArray[np.uint8]:
    """The frame as an RGB array, `scale` x enlarged, target white, centroid a red cross."""
    img = np.asarray(frame.image)
    # (annotated: numpy's stubs type np.full of a shape of unknown length as 0-d)
    rgb: npt.NDArray[np.uint8] = np.full(img.shape + (3,), 40, dtype=np.uint8)
    rgb[img > 0] = 255
    rgb = np.repeat(np.repeat(rgb, scale, axis=0), scale, axis=1)
    if frame.pixel_count > 0:
        cu, cv = (float(c) * scale for c in frame.centroid_pixels)
        u, v = int(cu), int(cv)
        arm = 3 * scale
        hgt, wid = rgb.shape[:2]
        for d in range(-arm, arm + 1):
            for du, dv in ((d, 0), (0, d)):
                x, y = u + du, v + dv
                if 0 <= x < wid and 0 <= y < hgt:
                    rgb[y, x] = (255, 0, 0) if frame.seen else (255, 160, 0)
    return rgb


def look(
    backend: str | None,
    position: Sequence[float] | npt.NDArray[np.float64],
    mesh: str | None = None,
    scale: float = 1.0,
    steps: int = 10,
) -> tuple[g.vision.RetinaFrame, g.vision.Retina, dict[str, Any]]:
    """Presents the target at `position` (m) on `backend` and looks at it; returns the frame,
    the retina and a summary dict."""
    backend = backend if backend is not None else g.physics.default_backend()
    world = g.physics.create_world(backend)
    target = g.scene.Target.from_mesh(mesh, scale) if mesh else g.scene.Target()
    presenter = g.scene.Presenter()
    body = presenter.present(
        world, target, g.physics.Pose(np.asarray(position, float), np.array([1.0, 0, 0, 0]))
    )
    states = g.physics.BodyStates()
    for _ in range(steps):
        world.read_body_states(states)
        presenter.apply(world, states)
        world.step()
    world.read_body_states(states)
    retina = g.vision.Retina()
    frame = retina.look_at_body(target, states, body)
    loc = frame.location
    summary = {
        "backend": backend,
        "target_m": [float(x) for x in states.position[body.index]],
        "seen": bool(frame.seen),
        "visibility": frame.visibility.name,
        "pixel_count": int(frame.pixel_count),
        "centroid_px": [float(c) for c in frame.centroid_pixels] if frame.pixel_count else None,
        "location": [float(c) for c in loc] if loc is not None else None,
        "depth_m": float(frame.depth),
        "image_size_px": [retina.spec.width, retina.spec.height],
    }
    return frame, retina, summary


def _cmd_retina(args: argparse.Namespace) -> int:
    frame, _, s = look(args.backend, args.target, args.mesh, args.scale)
    if args.png:
        write_png(args.png, retina_image(frame, args.zoom))
        s["png"] = args.png
    if args.json:
        print(json.dumps(s, indent=2))
        return 0
    x, y, z = s["target_m"]
    print(f"retina on {s['backend']}: target at ({x:.3f}, {y:.3f}, {z:.3f}) m")
    if s["seen"]:
        rx, ry, rz = s["location"]
        u, v = s["centroid_px"]
        print(f"  seen: {s['pixel_count']} px, centroid ({u:.2f}, {v:.2f}) px")
        print(f"  retina-centred location: x={rx:+.4f}, y={ry:+.4f} (normalised), z={rz:.4f} m")
    else:
        print(f"  NOT seen ({s['visibility']}); depth along the axis {s['depth_m']:.4f} m")
    if args.png:
        print(f"  image written to {args.png}")
    return 0


def add_parser(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Registers ``graspling retina`` on the CLI's subparsers."""
    r = subparsers.add_parser(
        "retina", help="present a target and write the retina image with its centroid"
    )
    r.add_argument(
        "--backend",
        type=nonempty("a backend"),
        default=None,
        help="physics backend (default: %s)" % g.physics.default_backend(),
    )
    r.add_argument(
        "--target",
        type=float,
        nargs=3,
        default=[0.4, 0.0, -0.1],
        metavar=("X", "Y", "Z"),
        help="target position in m, world frame (default: %(default)s)",
    )
    r.add_argument(
        "--mesh",
        type=nonempty("a mesh file"),
        default=None,
        help="a mesh file as the target (default: the cylinder)",
    )
    r.add_argument("--scale", type=float, default=1.0, help="m per mesh file unit (default: 1)")
    r.add_argument(
        "--png",
        type=nonempty("a PNG file"),
        default=None,
        help="write the retina image to this PNG file",
    )
    r.add_argument(
        "--zoom", type=int_in(1, 64), default=4, help="enlargement of the PNG, 1 to 64 (default: 4)"
    )
    r.add_argument("--json", action="store_true", help="print the result as JSON")
    r.set_defaults(func=_cmd_retina)
