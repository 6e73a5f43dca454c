"""Frames of a trial as it runs: an Episode watched every few steps (Episode.watch), each frame
a copy of what the viewer and the renderer show: body poses, contacts with their forces, the
touch channels per pad link, touch per hand part, the graded reward, the motor state and goal.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from .. import _graspling as g

FloatArray = npt.NDArray[np.float64]

CHANNELS = ("meissner", "pacinian", "slip")
CHANNEL_UNITS = {"meissner": "N", "pacinian": "m", "slip": "m/s"}


@dataclass(frozen=True)
class Frame:
    """One frame of an episode (copies: it stays valid after the episode has gone on)."""

    step: int
    time: float  # s since the target was presented
    positions: FloatArray  # (N, 3) m, one row per body slot
    orientations: FloatArray  # (N, 4) quaternion (w, x, y, z)
    contact_points: FloatArray  # (M, 3) m, world
    contact_forces: FloatArray  # (M, 3) N, world: normal plus friction force on body a
    meissner: FloatArray  # (L,) N per pad link
    pacinian: FloatArray  # (L,) m per pad link
    slip: FloatArray  # (L,) m/s per pad link
    part_touch: FloatArray  # (P,) N per hand part (TouchSystem.part_names)
    reward: float
    grade: str
    motor_state: FloatArray  # (5,) rad (closure: fraction)
    goal: FloatArray  # (5,)
    hand_point: FloatArray  # (3,) m

    def channel(self, name: str) -> FloatArray:
        """One touch channel per pad link by name ('meissner', 'pacinian', 'slip')."""
        if name not in CHANNELS:
            raise ValueError(f"channel: must be one of {', '.join(CHANNELS)}, got {name!r}")
        values: FloatArray = getattr(self, name)
        return values


def capture(episode: g.experiment.Episode) -> Frame:
    """The episode's current frame."""
    states = episode.body_states
    touch = episode.touch
    contacts = touch.contacts
    if contacts:
        points = np.array([c.position for c in contacts], float)
        forces = np.array(
            [
                np.asarray(c.normal) * c.normal_force + np.asarray(c.friction_force)
                for c in contacts
            ],
            float,
        )
    else:
        points = forces = np.zeros((0, 3))
    reward = episode.reward()
    return Frame(
        step=int(episode.steps),
        time=float(episode.time),
        positions=np.array(states.position, float),
        orientations=np.array(states.orientation, float),
        contact_points=points,
        contact_forces=forces,
        meissner=np.array(touch.meissner, float),
        pacinian=np.array(touch.pacinian, float),
        slip=np.array(touch.slip, float),
        part_touch=np.array(touch.part_touch, float),
        reward=float(reward.value),
        grade=reward.grade.name,
        motor_state=np.array(episode.motor_state, float),
        goal=np.array(episode.goal, float),
        hand_point=np.array(episode.hand_point, float),
    )


class Recorder:
    """Keeps a frame every `every_steps` physics steps of an episode, and the first one.

    ``with Recorder(episode, 20) as rec: episode.reach_to_grasp(...)``; then ``rec.frames``.
    `on_frame`, when given, is called with each new frame (a live view)."""

    def __init__(
        self,
        episode: g.experiment.Episode,
        every_steps: int = 20,
        on_frame: Callable[[Frame], None] | None = None,
    ) -> None:
        if every_steps < 1:
            raise ValueError(f"Recorder.every_steps: must be at least 1, got {every_steps}")
        self.episode = episode
        self.every_steps = every_steps
        self.on_frame = on_frame
        self.frames: list[Frame] = []
        self._keep(capture(episode))

    def _keep(self, frame: Frame) -> None:
        self.frames.append(frame)
        if self.on_frame is not None:
            self.on_frame(frame)

    def __enter__(self) -> Recorder:
        self.episode.watch(lambda: self._keep(capture(self.episode)), self.every_steps)
        return self

    def __exit__(self, *exc: object) -> None:
        # Unwatched so the closure (which holds the episode) lets it go.
        self.episode.watch(None)
        if not self.frames or self.frames[-1].step != self.episode.steps:
            self._keep(capture(self.episode))
