"""``graspling view`` and ``graspling render``: the command-line side of the viewer."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from .. import _graspling as g
from .._util import int_in, nonempty
from .render import FORMATS, Camera, compose, default_camera, write
from .runs import LoggedTrial, Replay, RunError, RunFolder, run_recorded


def _config(path: str | None) -> g.experiment.ExperimentConfig:
    return (
        g.experiment.ExperimentConfig.load(Path(path)) if path else g.experiment.ExperimentConfig()
    )


def _inside(path: Path, folder: Path) -> bool:
    try:
        path.resolve().relative_to(folder.resolve())
        return True
    except ValueError:
        return False


# m: how far the hand's touch point may end from a typed target position.
REACH_TOLERANCE = 0.01


def target_at(
    arm: g.body.ArmModel, sampler: g.scene.TargetSampler, position: Sequence[float]
) -> g.scene.TargetSample:
    """The target the sampler would present at `position` (m, world): at the arm state whose
    touch point reaches it; RunError when the arm cannot reach it."""
    p = np.asarray(position, float)
    ik = g.scene.solve_touch_ik(arm, sampler.config.touch_point, p)
    if not (np.all(np.isfinite(p)) and ik.error <= REACH_TOLERANCE):
        raise RunError(
            f"--target {p.tolist()}: the hand cannot reach it (its touch point stays "
            f"{100 * ik.error:.1f} cm away; the arm's reach is about 0.1-0.6 m from the shoulder)"
        )
    return sampler.sample_at(ik.motor_state)


def fresh_trial(
    config: g.experiment.ExperimentConfig,
    backend: str,
    target: list[float],
    stage: int,
    goal: list[float] | None,
    perturbation: list[float],
    every_steps: int,
) -> tuple[Replay, g.experiment.TrialSetup]:
    """A new trial at `target` (m), and the setup it ran in: the goal the one given, else the
    target's own motor state (the arm state that brings the hand's touch point to it)."""
    s1 = config.resolved_stage1()
    setup = g.experiment.Stage1(s1, backend).setup
    sampler = g.scene.TargetSampler(setup.arm, s1.sampler)
    where = target_at(setup.arm, sampler, target)
    q = np.asarray(goal if goal is not None else np.asarray(where.motor_state)[:3], float)
    pert = np.asarray(perturbation, float)
    grasp = config.resolved_stage2().trial
    episode = g.experiment.Episode(setup, where, grasp.presenter if stage == 2 else None)
    motor = np.zeros(5)
    motor[:4] = np.asarray(where.motor_state)[:4]
    trial = LoggedTrial(
        -1, stage, "fresh", 0, np.asarray(where.position), motor, q, pert, "", 0, 0, 0.0
    )
    return run_recorded(episode, trial, grasp, every_steps), setup


def render_replay(
    rep: Replay,
    retina: g.vision.Retina | None,
    out: Path,
    fps: float,
    time: float | None = None,
) -> Path:
    """Draws a replay's frames (a PNG: the frame nearest `time`, else the last) to `out`."""
    frames = rep.frames
    if out.suffix.lower() == ".png" and frames:
        k = (
            len(frames) - 1
            if time is None
            else int(np.argmin([abs(f.time - time) for f in frames]))
        )
        frames = [frames[k]]
    parts = rep.parts
    camera = default_camera(rep.frames, parts)
    rcam = Camera.of_retina(retina, 320) if retina is not None else None
    t = rep.trial
    head = f"stage {t.stage} {t.phase} {t.index}" if t.row >= 0 else f"fresh stage {t.stage} trial"
    images = [
        compose(f, parts, camera, rcam, f"{head}: {rep.outcome}   t = {f.time:.2f} s")
        for f in frames
    ]
    return write(images, out, fps)


def _cmd_render(args: argparse.Namespace) -> int:
    out = Path(args.out)
    if out.suffix.lower() not in FORMATS:
        print(
            f"graspling render: error: --out {out}: must end in {', '.join(FORMATS)}",
            file=sys.stderr,
        )
        return 2
    try:
        if args.run is not None:
            if args.trial is None:
                raise RunError("--run needs --trial K (a row of the run's trials.csv, from 0)")
            run = RunFolder(args.run)
            if _inside(out, run.path):
                raise RunError(
                    f"--out {out}: inside the run folder {run.path}; graspling never writes there"
                )
            trial = run.trial(args.trial)
            backend = args.backend or run.backend
            rep = run.replay(trial, every_steps=args.every, backend=backend)
            setup = run.stage1(backend).setup
        else:
            if args.target is None:
                raise RunError(
                    "give --run DIR --trial K, or --target X Y Z (with --config) for a fresh trial"
                )
            config = _config(args.config)
            backend = args.backend or g.physics.default_backend()
            rep, setup = fresh_trial(
                config, backend, args.target, args.stage, args.goal, args.perturbation, args.every
            )
    except RunError as e:
        print(f"graspling render: error: {e}", file=sys.stderr)
        return 2
    path = render_replay(
        rep, setup.retina if args.camera == "both" else None, out, args.fps, args.time
    )
    same = ""
    if rep.trial.row >= 0:
        same = (
            " (the same as logged)"
            if rep.matches
            else f" (logged: {rep.trial.end}, {rep.trial.state_hash:016x})"
        )
    print(
        f"graspling render: {path}: {len(rep.frames)} frames, {rep.outcome}, state hash {rep.state_hash:016x}{same}"
    )
    return 0


def _cmd_view(args: argparse.Namespace) -> int:
    from .app import Viewer, ViewerError, serve

    try:
        run = RunFolder(args.run) if args.run else None
        config = _config(args.config) if args.config else None
        viewer = Viewer(args.backend, config, run, args.host, args.port)
    except (RunError, ViewerError) as e:
        print(f"graspling view: error: {e}", file=sys.stderr)
        return 2
    serve(viewer)
    return 0


def _add_backend(p: argparse.ArgumentParser) -> None:
    backends = ", ".join(g.physics.available_backends())
    p.add_argument(
        "--backend",
        type=nonempty("a backend"),
        default=None,
        help=f"physics backend ({backends}; default: the run's, else {g.physics.default_backend()})",
    )


def add_parsers(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Registers ``graspling view`` and ``graspling render``."""
    v = subparsers.add_parser(
        "view",
        help="watch and steer the hand/arm in a browser (the manual controller, live touch, replays)",
    )
    _add_backend(v)
    v.add_argument(
        "--run",
        type=nonempty("a run folder"),
        default=None,
        help="an experiment's run folder: its networks for trials, its logged trials for replay (read only)",
    )
    v.add_argument(
        "--config",
        type=nonempty("a config file"),
        default=None,
        help="an experiment config file (default: the run's, else the defaults)",
    )
    v.add_argument(
        "--port",
        type=int_in(0, 65535),
        default=8080,
        help="port to listen on (default: %(default)s)",
    )
    v.add_argument(
        "--host",
        type=nonempty("a host"),
        default="127.0.0.1",
        help="address to listen on (default: %(default)s, this machine only; 0.0.0.0 for every interface)",
    )
    v.set_defaults(func=_cmd_view)

    r = subparsers.add_parser(
        "render", help="draw a logged or a fresh trial to PNG, GIF or MP4, headless"
    )
    r.add_argument(
        "--run",
        type=nonempty("a run folder"),
        default=None,
        help="an experiment's run folder (read only)",
    )
    r.add_argument(
        "--trial",
        type=int_in(0, 10**9),
        default=None,
        help="with --run: the row of trials.csv to replay, from 0",
    )
    r.add_argument(
        "--config",
        type=nonempty("a config file"),
        default=None,
        help="without --run: the experiment config (default: the defaults)",
    )
    r.add_argument(
        "--target",
        type=float,
        nargs=3,
        default=None,
        metavar=("X", "Y", "Z"),
        help="without --run: where to present the target (m, world)",
    )
    r.add_argument(
        "--stage",
        type=int_in(1, 2),
        default=2,
        help="without --run: a Stage 1 reach or a Stage 2 grasp trial (default: %(default)s)",
    )
    r.add_argument(
        "--goal",
        type=float,
        nargs=3,
        default=None,
        metavar=("YAW", "PITCH", "ELBOW"),
        help="without --run: the reach goal (rad; default: the target's own arm state)",
    )
    r.add_argument(
        "--perturbation",
        type=float,
        nargs=3,
        default=[0.0, 0.0, 0.0],
        metavar=("YAW", "PITCH", "ELBOW"),
        help="without --run: the Stage 2 perturbation (rad; default: none)",
    )
    _add_backend(r)
    r.add_argument(
        "--out",
        type=nonempty("an output file"),
        required=True,
        help="FILE.png (one frame), FILE.gif or FILE.mp4 (the trial)",
    )
    r.add_argument(
        "--every",
        type=int_in(1, 10**6),
        default=20,
        help="physics steps per frame (default: %(default)s)",
    )
    r.add_argument(
        "--fps",
        type=float,
        default=25.0,
        help="frames per second of a GIF or MP4 (default: %(default)s)",
    )
    r.add_argument(
        "--time",
        type=float,
        default=None,
        help="for a PNG: the frame nearest this time (s; default: the last)",
    )
    r.add_argument(
        "--camera",
        choices=("both", "fixed"),
        default="both",
        help="the fixed camera beside the retina's view, or the fixed camera alone (default: %(default)s)",
    )
    r.set_defaults(func=_cmd_render)
