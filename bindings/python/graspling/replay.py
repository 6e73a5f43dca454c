"""``graspling study replay``: a run's Stage 2 perturbation items, replayed offline through the
perturbation network of the run's config (with ``--set`` overrides), once per weight seed. No
physics: the items are the trials the run logged (``trials.csv``), so every replay learns from
the same goals, perturbations and rewards, in the same order, and differs only in the
network's starting weights and shuffles, and in what the overrides change in the learner.

It measures how much the learnt perturbation at each grid point depends on those: the mean
difference between the replays' choices per DOF, the share of grid points where two replays
choose more than ``--apart`` apart, and how often a replay keeps the run's own choice where that
choice grasped. A learner whose grid choices move with its starting weights is one whose grid
success is partly chance::

    graspling study replay --run studies/experiment/runs/bullet-seed1-0123abcd --seeds 1-4
    graspling study replay --run DIR --set stage2.learning_rate_factor.shape=exponential \\
        --set stage2.learning_rate_factor.final_value=0.1

It covers the paper's rule with logged goals (``stage2.perturbation_rule=rewarded_choices``,
``stage2.perturbation_input=logged_goal``) and learns from a row as Stage 2 does: a trial after
``reach_phase`` whose reward (the stable-grasp reward for a grasp, else its best frame's)
reaches ``min_reward`` logs its goal and perturbation, and the network trains on its buffer at
``train.learning_rate`` times ``learning_rate_factor``. The run's own perturbations were chosen
by its own network: a replay says how stable the learning is on those items, not what a
changed learner would have explored.
"""

from __future__ import annotations

import argparse
import csv
import itertools
import json
import sys
from pathlib import Path
from typing import Any, Callable

from . import _graspling as g
from . import study as st
from ._util import atomic_write, folder_lock, nonempty

DOFS = ("yaw", "pitch", "elbow")


def _rows(run: Path) -> list[dict[str, str]]:
    path = run / "trials.csv"
    try:
        with open(path, newline="") as f:
            rows = [
                r for r in csv.DictReader(f) if r.get("stage") == "2" and r.get("phase") == "train"
            ]
    except OSError as e:
        raise st.StudyError(f"--run {run}: cannot read trials.csv ({e.strerror})") from None
    if not rows:
        raise st.StudyError(
            f"--run {run}: trials.csv has no Stage 2 training trials (a run that finished Stage 2)"
        )
    return rows


def _grid(run: Path) -> list[dict[str, Any]]:
    points: list[dict[str, Any]] = st.run_report(run)["stage2"]["eval"]["points"]
    return points


def _items(
    rows: list[dict[str, str]], s2: g.experiment.Stage2Config, stable_reward: float
) -> list[tuple[int, list[float], list[float], float]]:
    """(trial index, goal, perturbation, reward) of every row Stage 2 would have learnt from."""
    items = []
    for r in rows:
        try:
            i = int(r["index"])
            goal = [float(r[f"goal_{k}"]) for k in DOFS]
            pert = [float(r[f"pert_{k}"]) for k in DOFS]
            reward = stable_reward if r["grasped"] == "1" else float(r["best_reward"])
        except (KeyError, ValueError):
            raise st.StudyError(
                f"trials.csv: row {r.get('index', '?')} is not a Stage 2 trial row"
            ) from None
        if i >= s2.reach_phase and r["end"] not in ("failed", "unseen") and reward >= s2.min_reward:
            items.append((i, goal, pert, reward))
    return items


def replay(
    cfg: g.experiment.ExperimentConfig,
    items: list[tuple[int, list[float], list[float], float]],
    grid_goals: list[list[float]],
    seed: int,
) -> list[list[float]]:
    """The grid's choices of a perturbation network whose weights start from ``seed``, after
    learning from ``items`` as Stage 2 does."""
    s1, s2 = cfg.resolved_stage1(), cfg.resolved_stage2()
    net_cfg = s2.network
    net_cfg.goal_min = [s1.arm.ranges[k].lower for k in range(3)]
    net_cfg.goal_max = [s1.arm.ranges[k].upper for k in range(3)]
    net = g.learn.PerturbationNetwork(net_cfg, g.learn.Rng(seed))
    buffer = g.learn.TrainingBuffer(s2.buffer)
    train = s2.train
    base_rate = train.learning_rate
    factor = g.learn.AnnealingSchedule(s2.learning_rate_factor)
    shuffle = g.learn.Rng(seed ^ 0x5EED)
    for i, goal, pert, reward in items:
        buffer.log(goal, pert, reward)
        train.learning_rate = base_rate * factor.value(i - s2.reach_phase)
        net.train(buffer, train, shuffle)
    return [[float(x) for x in net.best(q).perturbation] for q in grid_goals]


def compare(
    choices: dict[int, list[list[float]]],
    own: list[list[float]],
    grasped: list[bool],
    apart: list[float],
) -> dict[str, Any]:
    """How far the replays' grid choices lie from each other and from the run's own."""
    seeds = sorted(choices)
    n = len(own)

    def far(a: list[float], b: list[float]) -> bool:
        return any(abs(x - y) > t for x, y, t in zip(a, b, apart))

    pairs = list(itertools.combinations(seeds, 2))
    diff = [
        [sum(abs(choices[a][p][k] - choices[b][p][k]) for p in range(n)) / n for k in range(3)]
        for a, b in pairs
    ]
    split = [sum(far(choices[a][p], choices[b][p]) for p in range(n)) / n for a, b in pairs]
    to_own = [
        [sum(abs(choices[s][p][k] - own[p][k]) for p in range(n)) / n for k in range(3)]
        for s in seeds
    ]
    won = [p for p in range(n) if grasped[p]]
    kept = [
        sum(not far(choices[s][p], own[p]) for p in won) / len(won) if won else float("nan")
        for s in seeds
    ]
    mean: Callable[[list[list[float]]], list[float]] = lambda rows: (
        [sum(r[k] for r in rows) / len(rows) for k in range(3)] if rows else [float("nan")] * 3
    )
    return {
        "between_replays_rad": mean(diff),
        "split_points": sum(split) / len(split) if split else float("nan"),
        "to_run_rad": mean(to_own),
        "keeps_run_grasps": sum(kept) / len(kept) if kept else float("nan"),
        "run_grasped_points": len(won),
    }


def summary(result: dict[str, Any], command: str) -> str:
    c = result["compare"]
    f: Callable[[list[float]], str] = lambda v: " / ".join(f"{x:.3f}" for x in v)
    apart = " / ".join(f"{x:g}" for x in result["apart"])
    return "\n".join(
        [
            "# Replay of a run's Stage 2 perturbation items",
            "",
            f"`{command}`",
            "",
            f"Run `{result['run']}`: {result['items']} items logged over {result['trials']} training trials; "
            f"{len(result['seeds'])} replays (weight seeds {', '.join(map(str, result['seeds']))}).",
            "",
            "| | value |",
            "|---|---|",
            f"| mean difference between two replays' grid choices, yaw / pitch / elbow | {f(c['between_replays_rad'])} rad |",
            f"| grid points where two replays choose more than {apart} rad apart | {100 * c['split_points']:.1f} % |",
            f"| mean difference from the run's own choices | {f(c['to_run_rad'])} rad |",
            f"| the run's grasping choices a replay keeps (within {apart} rad) | {100 * c['keeps_run_grasps']:.1f} % of {c['run_grasped_points']} |",
            "",
        ]
    )


def _cmd(args: argparse.Namespace) -> int:
    run = Path(args.run)
    if not run.is_dir():
        raise st.StudyError(
            f"--run {run}: not a folder (an experiment's run folder, with trials.csv and report.json)"
        )
    config = args.config if args.config else str(run / "config.json")
    cfg = st.load_study_config(config, args.set)
    s2 = cfg.resolved_stage2()
    if (
        s2.perturbation_rule != g.experiment.PerturbationRule.rewarded_choices
        or s2.perturbation_input != g.experiment.PerturbationInput.logged_goal
    ):
        raise st.StudyError(
            "study replay covers stage2.perturbation_rule=rewarded_choices with "
            "stage2.perturbation_input=logged_goal (the items it replays are the trials' own goals)"
        )
    seeds = st.parse_seeds(args.seeds)
    if len(seeds) < 2:
        raise st.StudyError("--seeds: a replay compares at least two weight seeds, e.g. 1-4")
    apart = [float(x) for x in args.apart.split(",")]
    if len(apart) != 3 or not all(x >= 0 for x in apart):
        raise st.StudyError(
            f"--apart: three distances >= 0 in rad (yaw,pitch,elbow), got {args.apart!r}"
        )
    rows = _rows(run)
    points = _grid(run)
    items = _items(rows, s2, cfg.resolved_stage1().trial.reward.stable_reward)
    if not items:
        raise st.StudyError(
            f"--run {run}: no training trial reached stage2.min_reward ({s2.min_reward}): nothing to replay"
        )
    goals = [p["goal"] for p in points]
    choices = {s: replay(cfg, items, goals, s) for s in seeds}
    result = {
        "kind": "replay",
        "run": str(run),
        "overrides": list(args.set),
        "seeds": seeds,
        "apart": apart,
        "items": len(items),
        "trials": len(rows),
        "compare": compare(
            choices,
            [p["perturbation"] for p in points],
            [bool(p["grasped"]) for p in points],
            apart,
        ),
        "choices": {str(s): c for s, c in choices.items()},
    }
    out = Path(args.out) if args.out else Path("studies/replay")
    out.mkdir(parents=True, exist_ok=True)
    with folder_lock(out):
        command = "graspling study replay " + " ".join(
            sys.argv[3:] if sys.argv[1:3] == ["study", "replay"] else []
        )
        text = summary(result, command.strip())
        atomic_write(out / "replay.json", json.dumps(result, indent=1))
        atomic_write(out / "summary.md", text)
    print(json.dumps(result["compare"], indent=2) if args.json else text)
    return 0


def add_parser(kinds: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    r = kinds.add_parser(
        "replay", help="replay a run's Stage 2 perturbation items offline, once per weight seed"
    )
    r.add_argument(
        "--run",
        required=True,
        type=nonempty("a run folder"),
        help="an experiment's run folder (trials.csv, report.json, config.json)",
    )
    r.add_argument(
        "--seeds", default="1-4", help="weight seeds of the replays (default: %(default)s)"
    )
    r.add_argument(
        "--config",
        type=nonempty("a config file"),
        default=None,
        help="the config to replay with (default: the run's own config.json)",
    )
    r.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="PATH=VALUE",
        help="override one config key of the learner by its dotted path (repeatable)",
    )
    r.add_argument(
        "--apart",
        default="0.1,0.3,0.3",
        help="rad per DOF beyond which two choices count as different (default: %(default)s)",
    )
    r.add_argument(
        "--out",
        type=nonempty("a folder"),
        default=None,
        help="the study's folder (default: studies/replay)",
    )
    r.add_argument("--json", action="store_true", help="print the comparison as JSON")
    r.set_defaults(func=_cmd)
