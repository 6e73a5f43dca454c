"""``ReachGraspEnv``: one episode is one trial of the experiment, on any backend.

The action is, by the ``action`` option:

- ``"goal"``: the goal arm state (shoulder yaw, shoulder pitch, elbow; rad), as Stage 1's reach
  network gives it. The episode is one step: the trial runs to its end (the experiment's own
  trial, with the same numbers) and the reward is its tactile reward.
- ``"perturbation"``: the perturbation (rad) added to a given reach network's goal until the
  hand comes near the target, as Stage 2's perturbation network gives it (``task="grasp"``). One
  step, as ``"goal"``.
- ``"joints"``: the goal motor state (yaw, pitch, elbow, twist in rad; closure 0 open to 1 closed)
  for the PID, every control step (``control_period`` s). The PID's goal moves towards it at
  most ``goal_rate_limit`` per second (as the experiment's reaches ramp their goal: a goal that
  jumps across a joint's range in one step slams the hand into the target and can tear the
  pads); the reward is the frame's tactile reward; the episode is truncated after
  ``episode_time`` s, and ends (terminated, reward 0, ``info["failed"]``) when a step fails.

Actions are clipped into the action space (the controller would clamp them into the joints'
ranges anyway); a non-finite action or one of the wrong shape is refused with a ValueError.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Union, cast

import gymnasium
import numpy as np
import numpy.typing as npt
from gymnasium import spaces

from .. import experiment as ex
from .. import learn, physics, scene

TASKS = ("grasp", "touch")
ACTION_MODES = ("goal", "perturbation", "joints")

Observation = dict[str, npt.NDArray[np.float64]]
ConfigLike = Union[ex.ExperimentConfig, str, Path, None]


def _box(shape: tuple[int, ...], low: float = -np.inf, high: float = np.inf) -> spaces.Box:
    return spaces.Box(low=low, high=high, shape=shape, dtype=np.float64)


class ReachGraspEnv(gymnasium.Env[Observation, npt.NDArray[np.float64]]):
    """The hand/arm, its touch and its retina as a Gymnasium environment.

    Parameters
    ----------
    task:
        ``"grasp"``: Stage 2's trial (reach, grasp reflex, stable-grasp test; the reward is
        ``TactileRewardConfig.stable_reward`` for a stable grasp, else the best frame's graded
        touch). ``"touch"``: Stage 1's trial (the whole hand's touch; the fingers stay open).
    action:
        ``"goal"``, ``"perturbation"`` or ``"joints"`` (module docstring).
    backend:
        A physics backend (``graspling.available_backends()``); the build's default when None.
    config:
        The experiment's config (an ``ExperimentConfig`` or a config file's path): the trial,
        the target, the sampler and Stage 2's grasp trial come from it. The defaults when None.
    reach_network:
        The reach network whose goal a perturbation bends (``action="perturbation"``), e.g.
        ``Experiment(...).stage1.network`` or a ``ReachNetwork`` loaded from a file.
    control_period:
        s of simulated time per step in ``"joints"`` mode (a whole number of physics steps).
    episode_time:
        s after which a ``"joints"`` episode is truncated; the trial's timeout when None.
    goal_rate_limit:
        rad/s (1/s for the closure): how fast the PID's goal follows a ``"joints"`` action,
        moved linearly over the control step's physics steps; None: at once. The default, 3,
        is about the peak goal speed of the experiment's minimum-jerk reach ramps.

    Observation (a dict of float64 arrays): ``retina_location`` (3,) (x, y normalised, z in m;
    zero when the retina did not see the target), ``motor_state`` (5,) and ``motor_rate`` (5,)
    (rad and rad/s; the closure as a fraction), ``meissner`` (pads, links) N, ``pacinian``
    (pads, links) m, ``slip`` (pads, links) m/s, ``part_touch`` (parts,) N. ``info`` has
    ``seen``, ``target_position`` (m), ``time`` (s) and, at the end of a one-step episode,
    ``outcome`` (``"grasped"``, ``"dropped"``, ``"touched"``, ...) and ``steps``; the trial's
    whole ``TrialResult`` or ``GraspTrialResult`` is then ``env.unwrapped.last_result`` (not in
    ``info``: its wall-clock timings differ between two runs of the same trial).
    """

    metadata: dict[str, Any] = {"render_modes": []}

    def __init__(
        self,
        task: str = "grasp",
        action: str = "goal",
        backend: str | None = None,
        config: ConfigLike = None,
        reach_network: learn.ReachNetwork | None = None,
        control_period: float = 0.02,
        episode_time: float | None = None,
        goal_rate_limit: float | None = 3.0,
    ) -> None:
        if task not in TASKS:
            raise ValueError(f"ReachGraspEnv.task: must be one of {', '.join(TASKS)}, got {task!r}")
        if action not in ACTION_MODES:
            raise ValueError(
                f"ReachGraspEnv.action: must be one of {', '.join(ACTION_MODES)}, got {action!r}"
            )
        if action == "perturbation" and task != "grasp":
            raise ValueError(
                "ReachGraspEnv.action: 'perturbation' is Stage 2's: needs task='grasp'"
            )
        if action == "perturbation" and reach_network is None:
            raise ValueError(
                "ReachGraspEnv.reach_network: action='perturbation' bends a reach network's goal: "
                "pass one (e.g. Experiment(...).stage1.network)"
            )
        if isinstance(config, (str, Path)):
            config = ex.ExperimentConfig.load(Path(config))
        cfg = config if config is not None else ex.ExperimentConfig()
        cfg.validate()
        self.task = task
        self.action_mode = action
        self.backend = backend if backend is not None else physics.default_backend()
        stage1_config = cfg.resolved_stage1()
        self._stage1 = ex.Stage1(stage1_config, self.backend)
        self._setup = self._stage1.setup
        self._grasp = cfg.resolved_stage2().trial
        self._reach_network = reach_network
        self._sampler = scene.TargetSampler(self._setup.arm, stage1_config.sampler)
        dt = self._setup.config.world.time_step
        if not (np.isfinite(control_period) and control_period >= dt):
            raise ValueError(
                f"ReachGraspEnv.control_period: must be at least the time step {dt} s, "
                f"got {control_period}"
            )
        self._substeps = max(1, int(round(control_period / dt)))
        self.control_period = self._substeps * dt
        self.episode_time = self._setup.config.timeout if episode_time is None else episode_time
        if not (np.isfinite(self.episode_time) and self.episode_time > 0):
            raise ValueError(f"ReachGraspEnv.episode_time: must be > 0 s, got {episode_time}")
        if goal_rate_limit is not None and not (
            np.isfinite(goal_rate_limit) and goal_rate_limit > 0
        ):
            raise ValueError(
                f"ReachGraspEnv.goal_rate_limit: must be > 0 (rad/s) or None, got {goal_rate_limit}"
            )
        self.goal_rate_limit = goal_rate_limit

        ranges = self._setup.arm.spec.ranges
        low = np.array([r.lower for r in ranges], dtype=np.float64)
        high = np.array([r.upper for r in ranges], dtype=np.float64)
        if action == "goal":
            self.action_space = spaces.Box(low=low[:3], high=high[:3], dtype=np.float64)
        elif action == "perturbation":
            net = cfg.resolved_stage2().network
            self.action_space = spaces.Box(
                low=np.asarray(net.perturbation_min, dtype=np.float64).reshape(3),
                high=np.asarray(net.perturbation_max, dtype=np.float64).reshape(3),
                dtype=np.float64,
            )
        else:
            self.action_space = spaces.Box(low=low, high=high, dtype=np.float64)

        # The readings' shapes, from a world built once.
        probe = self._new_episode(self._sampler.grid()[0])
        touch = probe.touch
        pads_links = tuple(np.asarray(touch.meissner).shape)
        parts = len(touch.part_names)
        self.part_names: tuple[str, ...] = tuple(touch.part_names)
        # gymnasium types a Dict space by its values' dtype, not as the dict it samples.
        self.observation_space = cast(
            "spaces.Space[Observation]",
            spaces.Dict(
                {
                    "retina_location": _box((3,)),
                    "motor_state": _box((5,)),
                    "motor_rate": _box((5,)),
                    "meissner": _box(pads_links, 0.0),
                    "pacinian": _box(pads_links, 0.0),
                    "slip": _box(pads_links, 0.0),
                    "part_touch": _box((parts,), 0.0),
                }
            ),
        )
        self._episode: ex.Episode | None = None
        self._where: scene.TargetSample | None = None
        self.last_result: ex.TrialResult | ex.GraspTrialResult | None = None

    # ---- Gymnasium's interface ----

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[Observation, dict[str, Any]]:
        """A fresh trial: a target drawn from the training set (``options["where"]``, a
        ``graspling.scene.TargetSample``, presents that one instead), presented and seen."""
        super().reset(seed=seed)
        where = (options or {}).get("where")
        if where is None:
            stream = scene.TargetStream.training(int(self.np_random.integers(0, 2**62)))
            where = self._sampler.draw(stream)
        elif not isinstance(where, scene.TargetSample):
            raise ValueError(
                "ReachGraspEnv.reset: options['where'] must be a graspling.scene.TargetSample"
            )
        self._where = where
        self._episode = self._new_episode(where)
        return self._observe(), self._info()

    def step(self, action: npt.ArrayLike) -> tuple[Observation, float, bool, bool, dict[str, Any]]:
        ep = self._episode
        if ep is None or ep.over:
            raise RuntimeError("ReachGraspEnv.step: call reset() first (the episode is over)")
        a = self._checked(action)
        if self.action_mode == "joints":
            self._follow(ep, a)
            reward = 0.0 if ep.failed else self._frame_reward(ep)
            truncated = not ep.failed and ep.time >= self.episode_time - 1e-9
            info = self._info()
            info["failed"] = bool(ep.failed)
            return self._observe(), reward, ep.failed, truncated, info
        info = self._info()
        r: ex.TrialResult | ex.GraspTrialResult
        if self.task == "touch":
            r = ep.reach_to_touch(a)
            reward, outcome = r.best_reward, r.end.name
        else:
            zero = np.zeros(3)
            if self.action_mode == "goal":
                g = ep.reach_to_grasp(self._grasp, a, zero)
            else:
                assert self._reach_network is not None
                goal = self._reach_network.goal(ep.retina_location).reshape(3)
                g = ep.reach_to_grasp(self._grasp, goal, a)
            r, reward, outcome = g, g.reward, g.outcome
        self.last_result = r
        info.update(outcome=outcome, steps=int(ep.steps), time=ep.time)
        return self._observe(), float(reward), True, False, info

    # ---- helpers ----

    def _new_episode(self, where: scene.TargetSample) -> ex.Episode:
        if self.task == "grasp":
            return ex.Episode(self._setup, where, self._grasp.presenter)
        return ex.Episode(self._setup, where)

    def _follow(self, ep: ex.Episode, action: npt.NDArray[np.float64]) -> None:
        """One control step: the PID's goal towards `action` (rate-limited), then the steps."""
        if self.goal_rate_limit is None:
            ep.set_goal(action)
            ep.step(self._substeps)
            return
        start = np.asarray(ep.goal, dtype=np.float64).reshape(5)
        reach = self.goal_rate_limit * self.control_period
        end = start + np.clip(action - start, -reach, reach)
        for i in range(1, self._substeps + 1):
            ep.set_goal(start + (end - start) * (i / self._substeps))
            ep.step(1)
            if ep.over:
                return

    def _checked(self, action: npt.ArrayLike) -> npt.NDArray[np.float64]:
        space = self.action_space
        assert isinstance(space, spaces.Box)
        a = np.asarray(action, dtype=np.float64)
        if a.shape != space.shape:
            raise ValueError(
                f"ReachGraspEnv.step: the action must have shape {space.shape}, got {a.shape}"
            )
        if not np.all(np.isfinite(a)):
            raise ValueError(f"ReachGraspEnv.step: the action must be finite, got {a}")
        return np.clip(a, space.low, space.high)

    def _frame_reward(self, ep: ex.Episode) -> float:
        if self.task == "touch":
            return float(ep.whole_hand_reward())
        return float(ep.reward().value)

    def _observe(self) -> Observation:
        ep = self._episode
        assert ep is not None
        t = ep.touch

        def copy(a: npt.ArrayLike) -> npt.NDArray[np.float64]:
            return np.array(a, dtype=np.float64, copy=True)

        return {
            "retina_location": copy(ep.retina_location).reshape(3),
            "motor_state": copy(ep.motor_state).reshape(5),
            "motor_rate": copy(ep.motor_rate).reshape(5),
            "meissner": copy(t.meissner),
            "pacinian": copy(t.pacinian),
            "slip": copy(t.slip),
            "part_touch": copy(t.part_touch),
        }

    def _info(self) -> dict[str, Any]:
        ep = self._episode
        assert ep is not None and self._where is not None
        return {
            "seen": bool(ep.seen),
            "target_position": np.array(self._where.position, dtype=np.float64).reshape(3),
            "time": float(ep.time),
        }
