"""The viewer's live panels as images and Markdown: the tactile heatmap per pad (the paper's
Fig. 2, live), touch per hand part, the joints against their goals, the retina's image."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from .. import _graspling as g
from .geometry import Part
from .record import CHANNEL_UNITS, Frame

CELL = 18  # pixels per pad link in the heatmap
# The full-scale value of each channel's colour map (N, m, m/s): a firm press, a 1 mm
# deformation, a slip speed well above the sensor's threshold.
FULL_SCALE = {"meissner": 1.0, "pacinian": 1e-3, "slip": 0.02}
MOTOR_NAMES = ("yaw", "pitch", "elbow", "twist", "closure")


def _colour(x: npt.NDArray[np.float64]) -> npt.NDArray[np.uint8]:
    """Pale blue-grey (0) through orange to dark red (1 and above)."""
    t = np.clip(x, 0.0, 1.0)[..., None]
    lo, mid, hi = np.array([236, 240, 246]), np.array([253, 141, 60]), np.array([128, 0, 38])
    rgb = np.where(t < 0.5, lo + (mid - lo) * (t / 0.5), mid + (hi - mid) * ((t - 0.5) / 0.5))
    out: npt.NDArray[np.uint8] = rgb.astype(np.uint8)
    return out


def heatmap(frame: Frame, channel: str, pads: g.touch.PadSpec) -> npt.NDArray[np.uint8]:
    """One block per pad (rows x columns of surface links), side by side, coloured by the
    channel's value against FULL_SCALE."""
    values = np.atleast_2d(frame.channel(channel))
    n, links = values.shape
    rows, cols = int(pads.rows), int(pads.columns)
    if rows * cols != links:
        rows, cols = 1, links
    gap = 6
    img = np.full((rows * CELL, n * (cols * CELL + gap) - gap, 3), 255, np.uint8)
    for p in range(n):
        block = _colour(values[p].reshape(rows, cols) / FULL_SCALE[channel])
        block = np.repeat(np.repeat(block, CELL, axis=0), CELL, axis=1)
        block[::CELL, :] = block[:, ::CELL] = 170  # the cell borders
        x = p * (cols * CELL + gap)
        img[:, x : x + cols * CELL] = block[::-1]  # tip up
    return img


def parts_table(frame: Frame, names: list[str]) -> str:
    rows = "\n".join(f"| {n} | {v:.3f} |" for n, v in zip(names, frame.part_touch))
    return f"| hand part | touch (N) |\n|---|---|\n{rows}"


def joints_table(frame: Frame) -> str:
    rows = "\n".join(
        f"| {n} | {a:+.3f} | {b:+.3f} |"
        for n, a, b in zip(MOTOR_NAMES, frame.motor_state, frame.goal)
    )
    return f"| DOF | now | goal |\n|---|---|---|\n{rows}"


def channel_caption(channel: str) -> str:
    return f"{channel} per pad link, full scale {FULL_SCALE[channel]:g} {CHANNEL_UNITS[channel]}"


def retina_image(
    setup: g.experiment.TrialSetup, frame: Frame, parts: list[Part]
) -> tuple[npt.NDArray[np.uint8], bool]:
    """What the retina sees of the target in this frame (white on black, the centroid as a red
    cross) and whether it sees it."""
    target = next((p for p in parts if p.kind == "target"), None)
    spec = setup.retina.spec
    if target is None:
        return np.zeros((int(spec.height), int(spec.width), 3), np.uint8), False
    pose = g.physics.Pose(frame.positions[target.slot], frame.orientations[target.slot])
    seen = setup.retina.look(setup.target, pose)
    mask = np.asarray(seen.image)
    rgb = np.repeat((mask > 0).astype(np.uint8)[..., None] * 255, 3, axis=2)
    if seen.seen:
        cx, cy = (int(round(v)) for v in np.asarray(seen.centroid_pixels))
        h, w = mask.shape[:2]
        for d in range(-4, 5):
            if 0 <= cy < h and 0 <= cx + d < w:
                rgb[cy, cx + d] = (230, 30, 30)
            if 0 <= cy + d < h and 0 <= cx < w:
                rgb[cy + d, cx] = (230, 30, 30)
    return rgb, bool(seen.seen)
