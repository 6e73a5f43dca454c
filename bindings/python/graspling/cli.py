"""The ``graspling`` command line."""

from __future__ import annotations

import argparse
import json
import sys
from typing import Callable

from . import _graspling as g
from . import (
    bench,
    cluster,
    config_cmd,
    experiment_cmd,
    retina_cmd,
    stage1_cmd,
    study,
    touch_demo,
    tune_pid_cmd,
)
from ._util import LockedError, nonempty
from .reach import reach
from .viewer import cli as viewer_cli

DEFAULT_GOAL = [0.4, 0.6, 1.2, 0.3, 0.5]


def _cmd_backends(args: argparse.Namespace) -> int:
    names = g.physics.available_backends()
    if args.json:
        print(json.dumps({n: g.physics.backend_description(n) for n in names}, indent=2))
    else:
        for n in names:
            print(f"{n:8s} {g.physics.backend_description(n)}")
    return 0


def _cmd_reach(args: argparse.Namespace) -> int:
    r = reach(args.goal, backend=args.backend, timeout=args.timeout)
    if args.json:
        print(json.dumps(r, indent=2))
        return 0 if r["settled"] else 1
    names = g.body.DOF_NAMES
    print(
        f"reach on {r['backend']} to goal "
        + ", ".join(f"{n}={v:.3f}" for n, v in zip(names, r["goal"]))
    )
    print(
        f"  settled: {'yes' if r['settled'] else 'NO'} after {r['settle_time_s']:.3f} s simulated "
        f"({r['steps']} steps, {r['wall_s']:.2f} s wall)"
    )
    print("  final error: " + ", ".join(f"{n}={e:+.5f}" for n, e in zip(names, r["final_error"])))
    print(f"  largest joint error: {r['max_joint_error_rad']:.5f} rad")
    print(
        "  overshoot (rad): " + ", ".join(f"{n}={o:.4f}" for n, o in zip(names, r["overshoot_rad"]))
    )
    x, y, z = r["hand_position_m"]
    print(
        f"  hand position: ({x:.4f}, {y:.4f}, {z:.4f}) m; forward kinematics agrees within {r['fk_gap_mm']:.3f} mm"
    )
    return 0 if r["settled"] else 1


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="graspling", description=__doc__)
    sub = p.add_subparsers(dest="command", required=True)

    b = sub.add_parser("backends", help="list the physics backends of this build")
    b.add_argument("--json", action="store_true")
    b.set_defaults(func=_cmd_backends)

    r = sub.add_parser(
        "reach", help="drive the hand/arm from rest to a goal motor state with the PID"
    )
    r.add_argument(
        "--backend",
        type=nonempty("a backend"),
        default=None,
        help="physics backend (default: %s)" % g.physics.default_backend(),
    )
    r.add_argument(
        "--goal",
        type=float,
        nargs=5,
        default=DEFAULT_GOAL,
        metavar=("YAW", "PITCH", "ELBOW", "TWIST", "CLOSURE"),
        help="goal motor state: four angles in rad and the closure in [0, 1] (default: %(default)s)",
    )
    r.add_argument("--timeout", type=float, default=4.0, help="simulated seconds before giving up")
    r.add_argument("--json", action="store_true", help="print the result as JSON")
    r.set_defaults(func=_cmd_reach)

    config_cmd.add_parser(sub)
    tune_pid_cmd.add_parser(sub)
    touch_demo.add_parser(sub)
    retina_cmd.add_parser(sub)
    stage1_cmd.add_parser(sub)
    experiment_cmd.add_parser(sub)
    experiment_cmd.add_compare_parser(sub)
    study.add_parser(sub)
    bench.add_parser(sub)
    viewer_cli.add_parsers(sub)
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    args.argv = list(sys.argv[1:] if argv is None else argv)  # as typed, for reports
    func: Callable[[argparse.Namespace], int] = args.func  # each command's set_defaults(func=)
    try:
        return func(args)
    except (
        g.ConfigError,
        g.BackendError,
        g.UnsupportedError,
        study.StudyError,
        LockedError,
        cluster.ClusterError,
    ) as e:
        print(f"graspling: error: {e}", file=sys.stderr)
        return 2
    except study.StudyRunError as e:  # some runs failed; the rest are saved
        print(f"graspling: error: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
