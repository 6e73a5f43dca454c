"""A run folder read for replay: its config, the trials it logged, and each trial re-simulated.

A logged trial is re-run from its row of trials.csv alone: the target is rebuilt from its motor
state by the run's sampler (TargetSampler.sample_at), and the trial runs from the goal and the
perturbation the run logged, on a fresh world as the experiment built it. On the build that
wrote the run, a replay ends in the same outcome and the same final state hash (the row's
``state_hash``). Nothing is written into the folder: the networks of a run are read from a copy
of its checkpoint in a temporary folder.
"""

from __future__ import annotations

import csv
import json
import shutil
import tempfile
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from .. import _graspling as g
from .geometry import Part, parts_of
from .record import Frame, Recorder

FloatArray = npt.NDArray[np.float64]
DOFS = ("yaw", "pitch", "elbow")
REPORT_FORMAT = "graspling-experiment-report"
REPORT_FORMAT_VERSION = 1
# Columns a replay needs; trials.csv gained motor_twist and state_hash with the viewer.
NEEDED = (
    "stage",
    "phase",
    "index",
    "target_x",
    "motor_yaw",
    "motor_twist",
    "goal_yaw",
    "pert_yaw",
    "end",
    "state_hash",
)


class RunError(ValueError):
    """A run folder that cannot be replayed, or a trial it does not have (the message says which)."""


@dataclass(frozen=True)
class LoggedTrial:
    """One row of a run's trials.csv, as a replay needs it."""

    row: int  # 0-based row of trials.csv (the --trial number)
    stage: int
    phase: str
    index: int
    position: FloatArray  # (3,) m, where the target was presented
    motor_state: FloatArray  # (5,) the target's own motor state (closure 0)
    goal: FloatArray  # (3,) rad, the reach goal (clamped, before the perturbation)
    perturbation: FloatArray  # (3,) rad, as applied (0 in Stage 1)
    end: str  # the trial's outcome as logged (Stage 2: grasped, dropped, ...)
    steps: int
    state_hash: int
    best_reward: float

    @property
    def label(self) -> str:
        return f"#{self.row}: stage {self.stage} {self.phase} {self.index} ({self.end})"


@dataclass
class Replay:
    """A re-simulated trial: its outcome and hash beside the logged ones, and its frames."""

    trial: LoggedTrial
    outcome: str
    state_hash: int
    steps: int
    frames: list[Frame] = field(default_factory=list)
    parts: list[Part] = field(default_factory=list)  # the bodies the frames' rows are
    result: Any = None  # TrialResult (Stage 1) or GraspTrialResult (Stage 2)
    removal_time: float = -1.0  # s, when the perturbation was removed (-1: never)

    @property
    def matches(self) -> bool:
        """Same outcome and the same final state hash as the run logged."""
        return self.outcome == self.trial.end and self.state_hash == self.trial.state_hash


def run_recorded(
    episode: g.experiment.Episode,
    trial: LoggedTrial,
    grasp: g.experiment.GraspTrialConfig,
    every_steps: int = 20,
    on_frame: Callable[[Frame], None] | None = None,
) -> Replay:
    """Finishes a fresh episode as `trial`'s stage does (Stage 2: reach_to_grasp with `grasp`,
    the trial's goal and perturbation; Stage 1: reach_to_touch to its goal), recording it."""
    parts = parts_of(episode)
    result: Any
    with Recorder(episode, every_steps, on_frame) as rec:
        if trial.stage == 2:
            gr = episode.reach_to_grasp(grasp, trial.goal, trial.perturbation)
            result, outcome, reach, removal = gr, gr.outcome, gr.reach, gr.removal_time
        else:
            tr = episode.reach_to_touch(trial.goal)
            result, outcome, reach, removal = tr, tr.end.name, tr, -1.0
    return Replay(
        trial=trial,
        outcome=outcome,
        state_hash=int(reach.final_state_hash),
        steps=int(reach.steps),
        frames=rec.frames,
        parts=parts,
        result=result,
        removal_time=float(removal),
    )


def _read_json(path: Path, what: str) -> Any:
    try:
        return json.loads(path.read_text())
    except OSError as e:
        raise RunError(f"{path}: cannot read the run's {what} ({e.strerror})") from None
    except json.JSONDecodeError as e:
        raise RunError(f"{path}: the run's {what} is not JSON ({e.msg}, line {e.lineno})") from None


def _float(row: dict[str, str], key: str, line: int) -> float:
    try:
        return float(row[key])
    except (KeyError, TypeError, ValueError):
        raise RunError(f"trials.csv line {line}: column {key} is missing or not a number") from None


class RunFolder:
    """An experiment's run folder opened for replay (read only).

    RunError, naming what is wrong, for a folder that is not a run, a run written by another
    version of graspling, or a damaged file."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        if not self.path.is_dir():
            raise RunError(
                f"--run {self.path}: not a folder (an experiment's run folder, with report.json, "
                "trials.csv and config.json)"
            )
        report = _read_json(self.path / "report.json", "report")
        if not isinstance(report, dict) or report.get("format") != REPORT_FORMAT:
            raise RunError(f"--run {self.path}: report.json is not a graspling experiment report")
        version = report.get("graspling_version")
        if report.get("format_version") != REPORT_FORMAT_VERSION or version != g.VERSION:
            raise RunError(
                f"--run {self.path}: written by graspling {version} (report format "
                f"{report.get('format_version')}); this is graspling {g.VERSION}, whose "
                "replays would not reproduce it: rerun the experiment with this version"
            )
        self.report: dict[str, Any] = report
        self.backend: str = str(report.get("backend", ""))
        try:
            self.config = g.experiment.ExperimentConfig.load(self.path / "config.json")
        except (g.ConfigError, OSError) as e:
            raise RunError(f"--run {self.path}: config.json: {e}") from None
        self.trials = self._read_trials()
        self._stage1: Any = None
        self._networks: tuple[Any, Any] | None = None

    def _read_trials(self) -> list[LoggedTrial]:
        path = self.path / "trials.csv"
        try:
            with open(path, newline="") as f:
                reader = csv.DictReader(f)
                missing = [k for k in NEEDED if k not in (reader.fieldnames or [])]
                if missing:
                    raise RunError(
                        f"--run {self.path}: trials.csv has no {', '.join(missing)} column: written "
                        "by an older graspling; rerun the experiment with this version to replay it"
                    )
                rows = list(reader)
        except OSError as e:
            raise RunError(f"--run {self.path}: cannot read trials.csv ({e.strerror})") from None
        out = []
        for i, r in enumerate(rows):
            line = i + 2
            try:
                stage, index, steps = int(r["stage"]), int(r["index"]), int(r["steps"])
                state_hash = int(r["state_hash"], 16)
            except (KeyError, TypeError, ValueError):
                raise RunError(f"trials.csv line {line}: not a trial row") from None
            motor = np.zeros(5)
            for k, name in enumerate((*DOFS, "twist")):
                motor[k] = _float(r, f"motor_{name}", line)
            out.append(
                LoggedTrial(
                    row=i,
                    stage=stage,
                    phase=r["phase"],
                    index=index,
                    position=np.array([_float(r, f"target_{a}", line) for a in "xyz"]),
                    motor_state=motor,
                    goal=np.array([_float(r, f"goal_{d}", line) for d in DOFS]),
                    perturbation=np.array([_float(r, f"pert_{d}", line) for d in DOFS]),
                    end=r["end"],
                    steps=steps,
                    state_hash=state_hash,
                    best_reward=_float(r, "best_reward", line),
                )
            )
        return out

    def trial(self, number: int) -> LoggedTrial:
        """The trial on row `number` (0-based) of trials.csv; RunError when there is none."""
        if not 0 <= number < len(self.trials):
            span = f"0-{len(self.trials) - 1}" if self.trials else "none"
            raise RunError(
                f"--trial {number}: the run {self.path} logged {len(self.trials)} trials "
                f"(numbers {span})"
            )
        return self.trials[number]

    def find(self, stage: int, phase: str, end: str | None = None) -> list[LoggedTrial]:
        """The logged trials of a stage and phase, those that ended as `end` when given."""
        return [
            t
            for t in self.trials
            if t.stage == stage and t.phase == phase and (end is None or t.end == end)
        ]

    # --- re-simulation -------------------------------------------------------------------------
    def stage1(self, backend: str | None = None) -> g.experiment.Stage1:
        """A fresh Stage 1 of the run's config (its trial setup and sampler; untrained)."""
        b = backend or self.backend
        if self._stage1 is None or self._stage1.setup.backend != b:
            self._stage1 = g.experiment.Stage1(self.config.resolved_stage1(), b)
        stage1: g.experiment.Stage1 = self._stage1
        return stage1

    def sampler(self, backend: str | None = None) -> g.scene.TargetSampler:
        setup = self.stage1(backend).setup
        return g.scene.TargetSampler(setup.arm, self.config.resolved_stage1().sampler)

    def where(self, trial: LoggedTrial, backend: str | None = None) -> g.scene.TargetSample:
        """The target as the run presented it, rebuilt from its motor state."""
        where = self.sampler(backend).sample_at(trial.motor_state)
        if np.abs(np.asarray(where.position) - trial.position).max() > 1e-9:
            raise RunError(
                f"trial {trial.label}: its target at {trial.position.tolist()} m is not where "
                "the run's sampler puts it for its motor state; the config does not match the run"
            )
        return where

    def episode(self, trial: LoggedTrial, backend: str | None = None) -> g.experiment.Episode:
        """A fresh Episode presenting the trial's target as the run did."""
        setup = self.stage1(backend).setup
        where = self.where(trial, backend)
        if trial.stage == 2:
            return g.experiment.Episode(setup, where, self.config.resolved_stage2().trial.presenter)
        return g.experiment.Episode(setup, where)

    def replay(
        self,
        trial: LoggedTrial,
        every_steps: int = 20,
        on_frame: Callable[[Frame], None] | None = None,
        backend: str | None = None,
    ) -> Replay:
        """Re-simulates a logged trial from its inputs, recording a frame every `every_steps`."""
        grasp = self.config.resolved_stage2().trial
        return run_recorded(self.episode(trial, backend), trial, grasp, every_steps, on_frame)

    def networks(self, backend: str | None = None) -> tuple[Any, Any]:
        """The run's trained reach network and perturbation network (None before Stage 2), read
        from a copy of its checkpoint: the run folder is not touched."""
        if self._networks is not None:
            return self._networks
        if not (self.path / "checkpoint.bin").is_file():
            raise RunError(
                f"--run {self.path}: no checkpoint.bin, so no networks to run trials with"
            )
        with tempfile.TemporaryDirectory(prefix="graspling-view-") as tmp:
            copy = Path(tmp) / "run"
            copy.mkdir()
            for name in ("report.json", "trials.csv", "config.json", "checkpoint.bin"):
                if (self.path / name).is_file():
                    shutil.copy2(self.path / name, copy / name)
            options = g.experiment.RunOptions()
            options.out_dir = copy
            options.resume = True
            try:
                exp = g.experiment.Experiment(self.config, backend or self.backend, options)
            except g.Error as e:
                raise RunError(f"--run {self.path}: cannot read its checkpoint: {e}") from None
            s2 = exp.stage2  # None before Stage 2 began
            reach = s2.reach_network if s2 is not None else exp.stage1.network
            perturb = s2.perturbation_network if s2 is not None else None
            self._networks = (reach, perturb)
        return self._networks
