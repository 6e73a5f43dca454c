"""Gymnasium environments: the platform as an agent sees it.

Importing this module registers two environments::

    import gymnasium as gym
    import graspling.envs  # noqa: F401  (registers graspling/ReachGrasp-v0, ReachTouch-v0)

    env = gym.make("graspling/ReachGrasp-v0", action="perturbation", backend="ode")

``gym.make("graspling.envs:graspling/ReachTouch-v0")`` imports it for you. Both are
``ReachGraspEnv``: ``graspling/ReachGrasp-v0`` with ``task="grasp"`` (Stage 2's trial: the grasp
reflex and the stable-grasp test), ``graspling/ReachTouch-v0`` with ``task="touch"`` (Stage 1's).
docs/gym.md describes the spaces, the rewards and the action modes.
"""

from __future__ import annotations

import gymnasium

from .reach_grasp import ACTION_MODES, TASKS, ReachGraspEnv

__all__ = ["ACTION_MODES", "TASKS", "ReachGraspEnv"]

for _id, _task in (("graspling/ReachGrasp-v0", "grasp"), ("graspling/ReachTouch-v0", "touch")):
    if _id not in gymnasium.registry:
        gymnasium.register(
            id=_id, entry_point="graspling.envs.reach_grasp:ReachGraspEnv", kwargs={"task": _task}
        )
