"""One reach from the rest pose to a goal motor state, as plain data."""

from __future__ import annotations

import time
from collections.abc import Sequence
from typing import TypedDict

import numpy as np
import numpy.typing as npt

from . import _graspling as g


class ReachResult(TypedDict):
    """What ``reach`` returns: plain numbers (lists of floats per DOF or per axis), as JSON."""

    backend: str
    goal: list[float]
    final_state: list[float]
    final_error: list[float]
    max_joint_error_rad: float
    settled: bool
    settle_time_s: float
    overshoot_rad: list[float]
    hand_position_m: list[float]
    hand_position_fk_m: list[float]
    fk_gap_mm: float
    steps: int
    simulated_s: float
    wall_s: float
    status: str


def reach(
    goal: Sequence[float] | npt.NDArray[np.float64],
    backend: str | None = None,
    timeout: float = 4.0,
    spec: g.body.ArmSpec | None = None,
) -> ReachResult:
    """Builds the default arm on `backend`, drives it from rest to `goal` (shoulder yaw,
    shoulder pitch, elbow, forearm twist in rad; closure in [0, 1]) and returns the result
    as a dict of plain numbers. Raises ConfigError for a goal outside its range and
    BackendError for an unknown backend."""
    backend = backend if backend is not None else g.physics.default_backend()
    goal_state: npt.NDArray[np.float64] = np.asarray(goal, dtype=float)
    if goal_state.shape != (5,):
        raise g.ConfigError(
            f"goal: expected 5 values (one per DOF: {', '.join(g.body.DOF_NAMES)}), got {goal_state.size}"
        )
    world = g.physics.create_world(backend)
    arm = g.body.HandArm.build(world, spec or g.body.ArmSpec())
    arm_model = g.body.ArmModel(spec or g.body.ArmSpec())
    arm_model.check_in_range(goal_state)
    controller = g.control.ArmController(arm)
    options = g.control.ReachOptions()
    options.timeout = timeout
    t0 = time.perf_counter()
    r = g.control.run_reach(world, arm, controller, goal_state, options)
    wall = time.perf_counter() - t0
    return {
        "backend": backend,
        "goal": goal_state.tolist(),
        "final_state": np.asarray(r.final_state).tolist(),
        "final_error": np.asarray(r.final_error).tolist(),
        "max_joint_error_rad": r.max_joint_error,
        "settled": r.settled,
        "settle_time_s": r.settle_time,
        "overshoot_rad": list(r.overshoot),
        "hand_position_m": np.asarray(r.hand_position).tolist(),
        "hand_position_fk_m": np.asarray(r.hand_position_fk).tolist(),
        "fk_gap_mm": float(
            np.linalg.norm(np.asarray(r.hand_position) - np.asarray(r.hand_position_fk)) * 1e3
        ),
        "steps": r.steps,
        "simulated_s": r.duration,
        "wall_s": wall,
        "status": r.status.code,
    }
