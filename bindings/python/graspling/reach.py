"""One reach from the rest pose to a goal motor state, as plain data."""

from __future__ import annotations

import time
from collections.abc import Sequence

import numpy as np

from . import _graspling as g


def reach(
    goal: Sequence[float],
    backend: str | None = None,
    timeout: float = 4.0,
    spec: g.ArmSpec | None = None,
) -> dict:
    """Builds the default arm on `backend`, drives it from rest to `goal` (shoulder yaw,
    shoulder pitch, elbow, forearm twist in rad; closure in [0, 1]) and returns the result
    as a dict of plain numbers. Raises ConfigError for a goal outside its range and
    BackendError for an unknown backend."""
    backend = backend if backend is not None else g.default_backend()
    goal = np.asarray(goal, dtype=float)
    if goal.shape != (5,):
        raise g.ConfigError(
            f"goal: expected 5 values (one per DOF: {', '.join(g.DOF_NAMES)}), got {goal.size}"
        )
    world = g.create_world(backend)
    arm = g.HandArm.build(world, spec or g.ArmSpec())
    arm_model = g.ArmModel(spec or g.ArmSpec())
    arm_model.check_in_range(goal)
    controller = g.ArmController(arm)
    options = g.ReachOptions()
    options.timeout = timeout
    t0 = time.perf_counter()
    r = g.run_reach(world, arm, controller, goal, options)
    wall = time.perf_counter() - t0
    return {
        "backend": backend,
        "goal": goal.tolist(),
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
