"""Seeing trials: the browser viewer with the manual controller (``graspling view``), replays
of a run's logged trials, and headless drawings of a trial to PNG, GIF or MP4
(``graspling render``). docs/viewer.md says how to use them.

- geometry: each body of an Episode's world as a triangle mesh, coloured by what it is;
- record: frames of an episode as it runs (Recorder, on Episode.watch);
- runs: a run folder read for replay (RunFolder, RunError), a logged trial re-simulated;
- render: the headless painter's renderer (Camera, draw, compose, write);
- panels: the live touch, joints and retina panels;
- app: the viser server and GUI (imported on use: ``graspling.viewer.app.Viewer``).
"""

from .geometry import Part, parts_of, triangulate
from .record import Frame, Recorder, capture
from .render import Camera, compose, default_camera, draw, write
from .runs import LoggedTrial, Replay, RunError, RunFolder

__all__ = [
    "Camera",
    "Frame",
    "LoggedTrial",
    "Part",
    "Recorder",
    "Replay",
    "RunError",
    "RunFolder",
    "capture",
    "compose",
    "default_camera",
    "draw",
    "parts_of",
    "triangulate",
    "write",
]
