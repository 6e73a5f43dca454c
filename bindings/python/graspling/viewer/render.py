"""Headless drawing of a trial: each frame from a fixed camera beside the retina's viewpoint,
into PNG, GIF or MP4, with no display and no GPU.

The renderer is a small painter's-algorithm rasteriser (numpy for the projection and shading,
Pillow for the polygons, drawn at twice the size and scaled down to smooth the edges): the
bodies as the engine simulates them, every pad cube, the target, and the contact forces as red
lines. A few hundred bodies draw in well under a second a frame.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import numpy.typing as npt
from PIL import Image, ImageDraw

from .. import _graspling as g
from .geometry import Part, rotation
from .record import Frame

FloatArray = npt.NDArray[np.float64]
FORMATS = (".png", ".gif", ".mp4")
BACKGROUND = (246, 246, 243)
FORCE_SCALE = 0.01  # m of arrow per N of contact force
LIGHT = np.array([0.3, -0.5, 0.8]) / np.linalg.norm([0.3, -0.5, 0.8])


@dataclass(frozen=True)
class Camera:
    """A pinhole camera: world-to-camera map (x right, y down, z forward; m) and the image."""

    rotation: FloatArray  # (3, 3): camera = rotation @ (world - position)
    position: FloatArray  # (3,) m
    focal: float  # pixels
    width: int
    height: int

    @staticmethod
    def looking_at(
        eye: Sequence[float],
        centre: Sequence[float],
        width: int = 640,
        height: int = 480,
        horizontal_fov: float = 0.9,
        up: Sequence[float] = (0.0, 0.0, 1.0),
    ) -> Camera:
        """A camera at `eye` (m) looking at `centre`, `up` up the image, fov in rad."""
        e, c = np.asarray(eye, float), np.asarray(centre, float)
        z = c - e
        z /= np.linalg.norm(z)
        x = np.cross(z, np.asarray(up, float))
        if np.linalg.norm(x) < 1e-9:
            x = np.cross(z, [0.0, 1.0, 0.0])
        x /= np.linalg.norm(x)
        y = np.cross(z, x)
        focal = (width / 2) / np.tan(horizontal_fov / 2)
        return Camera(np.stack([x, y, z]), e, float(focal), width, height)

    @staticmethod
    def of_retina(retina: g.vision.Retina, width: int = 480) -> Camera:
        """The retina's own viewpoint and field of view, drawn `width` pixels wide."""
        spec = retina.spec
        origin = np.asarray(spec.position, float)
        rot = np.stack([np.asarray(retina.to_camera(origin + e), float) for e in np.eye(3)], axis=1)
        rot -= np.asarray(retina.to_camera(origin), float)[:, None]
        height = max(1, round(width * spec.height / spec.width))
        focal = (width / 2) / np.tan(spec.horizontal_fov / 2)
        return Camera(rot, origin, float(focal), width, int(height))

    def project(self, points: FloatArray) -> tuple[FloatArray, FloatArray]:
        """Pixel coordinates (N, 2) and depths (N,) of world points (N, 3)."""
        cam = (points - self.position) @ self.rotation.T
        z = cam[:, 2]
        safe = np.where(z > 1e-6, z, 1e-6)
        uv = np.stack(
            [
                self.width / 2 + self.focal * cam[:, 0] / safe,
                self.height / 2 + self.focal * cam[:, 1] / safe,
            ],
            axis=1,
        )
        return uv, z


def default_camera(
    frames: Frame | Sequence[Frame], parts: list[Part], width: int = 640, height: int = 480
) -> Camera:
    """A three-quarter view from in front of and above the arm, framing the arm, the hand and
    the target over all the frames given (so a fixed camera keeps the whole trial in view)."""
    seq = [frames] if isinstance(frames, Frame) else list(frames)
    slots = [p.slot for p in parts if p.kind in ("arm", "hand", "pad", "target")]
    pts = np.concatenate([f.positions[slots] if slots else f.positions for f in seq])
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    centre = (lo + hi) / 2
    span = max(0.3, float(np.linalg.norm(hi - lo)))
    eye = centre + span * np.array([0.8, -1.4, 0.9])
    return Camera.looking_at(eye, centre, width, height, horizontal_fov=0.8)


def _shade(colour: tuple[float, float, float], normals: FloatArray) -> npt.NDArray[np.uint8]:
    lambert = np.clip(np.abs(normals @ LIGHT), 0.0, 1.0)
    k = 0.45 + 0.55 * lambert
    rgb = np.clip(np.outer(k, colour) * 255, 0, 255)
    out: npt.NDArray[np.uint8] = rgb.astype(np.uint8)
    return out


def draw(
    frame: Frame,
    parts: list[Part],
    camera: Camera,
    forces: bool = True,
    supersample: int = 2,
) -> Image.Image:
    """One frame through one camera, as an RGB image."""
    s = supersample
    big = Camera(
        camera.rotation, camera.position, camera.focal * s, camera.width * s, camera.height * s
    )
    tris, depths, colours = [], [], []
    for part in parts:
        if part.kind == "other" or len(part.faces) == 0:
            continue
        r = rotation(frame.orientations[part.slot])
        world = part.vertices @ r.T + frame.positions[part.slot]
        uv, z = big.project(world)
        f = part.faces
        if np.all(z[f] <= 1e-3):
            continue
        a, b, c = world[f[:, 0]], world[f[:, 1]], world[f[:, 2]]
        n = np.cross(b - a, c - a)
        n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)
        visible = np.all(z[f] > 1e-3, axis=1)
        tris.append(uv[f][visible])
        depths.append(z[f].mean(axis=1)[visible])
        colours.append(_shade(part.colour, n[visible]))
    img = Image.new("RGB", (big.width, big.height), BACKGROUND)
    pen = ImageDraw.Draw(img)
    if tris:
        all_t = np.concatenate(tris)
        all_d = np.concatenate(depths)
        all_c = np.concatenate(colours)
        for i in np.argsort(-all_d):
            pen.polygon([tuple(p) for p in all_t[i]], fill=tuple(int(v) for v in all_c[i]))
    if forces and len(frame.contact_points):
        start, _ = big.project(frame.contact_points)
        end, _ = big.project(frame.contact_points + FORCE_SCALE * frame.contact_forces)
        for p, q in zip(start, end):
            pen.line([tuple(p), tuple(q)], fill=(210, 30, 30), width=2 * s)
    return img.resize((camera.width, camera.height), Image.Resampling.LANCZOS)


def compose(
    frame: Frame,
    parts: list[Part],
    scene_camera: Camera,
    retina_camera: Camera | None,
    caption: str = "",
) -> Image.Image:
    """The fixed camera's view beside the retina's, with a caption line above them."""
    left = draw(frame, parts, scene_camera)
    right = draw(frame, parts, retina_camera, forces=False) if retina_camera else None
    width = left.width + (right.width + 8 if right else 0)
    height = max(left.height, right.height if right else 0) + 24
    out = Image.new("RGB", (width, height), (255, 255, 255))
    out.paste(left, (0, 24))
    pen = ImageDraw.Draw(out)
    if right is not None:
        out.paste(right, (left.width + 8, 24))
        pen.text((left.width + 12, 28), "retina's view", fill=(60, 60, 60))
    pen.text((6, 28), "fixed camera", fill=(60, 60, 60))
    pen.text((6, 6), caption, fill=(0, 0, 0))
    return out


def write(images: list[Image.Image], out: str | Path, fps: float = 25.0) -> Path:
    """Writes one image (PNG: the last) or a sequence (GIF, MP4) to `out` by its suffix."""
    path = Path(out)
    suffix = path.suffix.lower()
    if suffix not in FORMATS:
        raise ValueError(f"--out {path}: the suffix must be one of {', '.join(FORMATS)}")
    if not images:
        raise ValueError("render: no frames to write")
    path.parent.mkdir(parents=True, exist_ok=True)
    if suffix == ".png":
        images[-1].save(path)
    elif suffix == ".gif":
        images[0].save(
            path, save_all=True, append_images=images[1:], duration=int(1000 / fps), loop=0
        )
    else:
        import imageio_ffmpeg

        w, h = images[0].size
        w2, h2 = w - w % 2, h - h % 2  # H.264 wants even sizes
        writer = imageio_ffmpeg.write_frames(
            str(path),
            (w2, h2),
            fps=fps,
            quality=7,
            macro_block_size=1,
            output_params=["-loglevel", "error"],
        )
        writer.send(None)
        for im in images:
            writer.send(np.ascontiguousarray(np.asarray(im)[:h2, :w2]))
        writer.close()
    return path
