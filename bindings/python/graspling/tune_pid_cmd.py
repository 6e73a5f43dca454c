"""``graspling tune-pid``: optimise the PID gains for reach speed and accuracy (paper §4.4)."""

from __future__ import annotations

import argparse
import json
import time
from typing import Any

from . import _graspling as g
from ._util import atomic_write, nonempty


def gains_to_dict(config: g.control.ArmControllerConfig) -> dict[str, dict[str, float]]:
    return {
        name: {"kp": p.kp, "ki": p.ki, "kd": p.kd, "integral_limit": p.integral_limit}
        for name, p in zip(g.body.DOF_NAMES, config.gains)
    }


def measure_to_dict(m: g.control.ReachMeasure) -> dict[str, float]:
    return {
        "value_s": m.value,
        "mean_settle_time_s": m.mean_settle_time,
        "mean_max_joint_error_rad": m.mean_max_joint_error,
        "mean_overshoot_rad": m.mean_overshoot,
        "settled": m.settled,
        "failed": m.failed,
        "goals": m.goals,
    }


def run(args: argparse.Namespace) -> int:
    backend = args.backend if args.backend is not None else g.physics.default_backend()
    cfg = g.control.PidTuningConfig()
    if args.goals < 1:
        raise g.ConfigError(f"--goals: must be >= 1, got {args.goals}")
    if args.evaluations < 12:
        raise g.ConfigError(
            f"--evaluations: must be >= 12 (the simplex needs 11), got {args.evaluations}"
        )
    cfg.goals = args.goals
    cfg.seed = args.seed
    search = cfg.search
    search.max_evaluations = args.evaluations
    cfg.search = search
    start = g.control.tuned_gains(backend) if args.from_tuned else g.control.ArmControllerConfig()
    t0 = time.perf_counter()
    r = g.control.tune_pid(backend, g.body.ArmSpec(), start, cfg)
    wall = time.perf_counter() - t0
    out: dict[str, Any] = {
        "backend": backend,
        "backend_description": g.physics.backend_description(backend),
        "measure": "mean over goals of settle time (s; the timeout if unsettled) + "
        f"{cfg.error_weight} s/rad x largest final joint error",
        "goals": cfg.goals,
        "seed": cfg.seed,
        "evaluations": r.evaluations,
        "wall_s": wall,
        "measure_before": measure_to_dict(r.measure_before),
        "measure_after": measure_to_dict(r.measure_after),
        "gains_before": gains_to_dict(r.before),
        "gains": gains_to_dict(r.after),
    }
    if args.out:
        atomic_write(args.out, json.dumps(out, indent=2) + "\n")
    if args.json:
        print(json.dumps(out, indent=2))
        return 0
    b, a = r.measure_before, r.measure_after
    print(
        f"tune-pid on {backend}: {r.evaluations} evaluations of {cfg.goals} reaches, {wall:.1f} s"
    )
    print(
        f"  measure before: {b.value:.4f} s (settle {b.mean_settle_time:.3f} s, error {b.mean_max_joint_error:.5f} rad, "
        f"settled {b.settled}/{b.goals})"
    )
    print(
        f"  measure after:  {a.value:.4f} s (settle {a.mean_settle_time:.3f} s, error {a.mean_max_joint_error:.5f} rad, "
        f"settled {a.settled}/{a.goals})"
    )
    for name, p in zip(g.body.DOF_NAMES, r.after.gains):
        print(f"  {name:15s} kp {p.kp:10.5g}  ki {p.ki:10.5g}  kd {p.kd:10.5g}")
    if args.out:
        print(f"  gains written to {args.out}")
    return 0


def add_parser(subparsers: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    p = subparsers.add_parser(
        "tune-pid", help="optimise the PID gains for reach speed and accuracy"
    )
    p.add_argument(
        "--backend",
        type=nonempty("a backend"),
        default=None,
        help="physics backend (default: the default backend)",
    )
    p.add_argument("--evaluations", type=int, default=120, help="budget of the Nelder-Mead search")
    p.add_argument("--goals", type=int, default=10, help="random goal motor states per evaluation")
    p.add_argument("--seed", type=int, default=4, help="seed of the goal stream")
    p.add_argument(
        "--from-tuned",
        action="store_true",
        help="start from the backend's tuned gains, not the defaults",
    )
    p.add_argument(
        "--out",
        type=nonempty("a file"),
        default=None,
        help="write the result and the gains as JSON to this file",
    )
    p.add_argument("--json", action="store_true", help="print the result as JSON")
    p.set_defaults(func=run)
