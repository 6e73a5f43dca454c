"""``graspling stage1``: Stage 1 of the experiment, reaching to touch (paper §5).

Trains the reach network for ``--trials`` trials from touch alone, with a learning curve
(RMSE of the hand's closest approach to held-out targets, the paper's Fig. 4b), then
evaluates it on ``--eval-targets`` held-out targets: the touch success rate, and for the
misses the mean and SD of the closest distance (cm).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from typing import Any

from . import _graspling as g
from ._util import nonempty


def report_to_dict(
    rep: g.experiment.Stage1Report, config: g.experiment.Stage1Config, wall_s: float
) -> dict[str, Any]:
    e = rep.final_evaluation
    return {
        "backend": rep.backend,
        "seed": config.seed,
        "trials": rep.trials,
        "rewarded_trials": rep.rewarded_trials,
        "failed_trials": rep.failed_trials,
        "held_out_targets": e.targets,
        "touch_success_rate": e.success_rate,
        "touched": e.touched,
        "miss_mean_cm": e.miss_mean_cm,
        "miss_sd_cm": e.miss_sd_cm,
        "rmse_cm": e.rmse_cm,
        "evaluation_failed": e.failed,
        "evaluation_touched_then_failed": e.touched_then_failed,
        "learning_curve": [
            {"trials": p.trials, "rmse_cm": p.rmse_cm, "success_rate": p.success_rate}
            for p in rep.curve
        ],
        "training_wall_s": rep.training_wall_time,
        "evaluation_wall_s": e.wall_time,
        "wall_s": wall_s,
        "threads": config.threads,
    }


def run(args: argparse.Namespace) -> int:
    backend = args.backend if args.backend is not None else g.physics.default_backend()
    c = g.experiment.Stage1Config()
    c.trials = args.trials
    c.seed = args.seed
    c.eval_targets = args.eval_targets
    c.curve_interval = args.curve_interval
    c.curve_targets = args.curve_targets
    c.threads = args.threads
    if args.timeout is not None:
        c.trial.timeout = args.timeout
    t0 = time.perf_counter()
    stage = g.experiment.Stage1(c, backend)

    def progress(i: int, r: g.experiment.TrialResult) -> None:
        if not args.json and not args.quiet and (i + 1) % 25 == 0:
            print(
                f"  trial {i + 1}/{c.trials}: {stage.rewarded_trials} touched so far",
                file=sys.stderr,
            )

    rep = stage.run(progress)
    d = report_to_dict(rep, c, time.perf_counter() - t0)
    if args.json:
        print(json.dumps(d, indent=2))
        return 0
    print(
        f"Stage 1 (reach-to-touch) on {d['backend']}, seed {d['seed']}: {d['trials']} trials, "
        f"{d['rewarded_trials']} touched and trained, {d['failed_trials']} failed"
    )
    print(
        f"  held-out targets: {d['held_out_targets']}; touch success {100 * d['touch_success_rate']:.1f} %"
    )
    if d["evaluation_failed"]:
        print(
            f"  {d['evaluation_failed']} held-out trials failed (torn pads), "
            f"{d['evaluation_touched_then_failed']} of them after touching (counted as misses)"
        )
    print(
        f"  misses: closest distance mean {d['miss_mean_cm']:.2f} cm, SD {d['miss_sd_cm']:.2f} cm; "
        f"RMSE over all {d['rmse_cm']:.2f} cm"
    )
    if d["learning_curve"]:
        print(
            "  learning curve (trials: RMSE cm, success %): "
            + ", ".join(
                f"{p['trials']}: {p['rmse_cm']:.1f}, {100 * p['success_rate']:.0f}"
                for p in d["learning_curve"]
            )
        )
    print(
        f"  wall time {d['wall_s']:.1f} s (training {d['training_wall_s']:.1f} s, "
        f"final evaluation {d['evaluation_wall_s']:.1f} s on {d['threads']} threads)"
    )
    return 0


def add_parser(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    p = sub.add_parser(
        "stage1", help="Stage 1: learn to reach to touch, then evaluate on held-out targets"
    )
    p.add_argument(
        "--backend",
        type=nonempty("a backend"),
        default=None,
        help="physics backend (default: %s)" % g.physics.default_backend(),
    )
    p.add_argument(
        "--trials", type=int, default=300, help="training trials (default: %(default)s, paper §5)"
    )
    p.add_argument("--seed", type=int, default=1, help="the run's seed (default: %(default)s)")
    p.add_argument(
        "--eval-targets",
        type=int,
        default=100,
        help="held-out targets at the end (default: %(default)s)",
    )
    p.add_argument(
        "--curve-interval",
        type=int,
        default=50,
        help="trials between learning-curve points, 0 for none (default: %(default)s)",
    )
    p.add_argument(
        "--curve-targets",
        type=int,
        default=20,
        help="held-out targets per learning-curve point (default: %(default)s)",
    )
    p.add_argument(
        "--threads",
        type=int,
        default=2,
        help="threads for held-out evaluation (default: %(default)s)",
    )
    p.add_argument(
        "--timeout", type=float, default=None, help="simulated seconds per reach (default: 3)"
    )
    p.add_argument("--quiet", action="store_true", help="no progress lines")
    p.add_argument("--json", action="store_true", help="print the numbers as JSON")
    p.set_defaults(func=run)
