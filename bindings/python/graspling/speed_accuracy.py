"""``graspling study speed-accuracy``: each engine's wall time per simulated second against
its accuracy, over time steps and solver iterations (after Erez, Tassa and Todorov, ICRA 2015):

    graspling study speed-accuracy --backends bullet,ode
    graspling study speed-accuracy --backends ode --time-steps 0.001,0.002 --iterations 20,50

Per backend and setting (time step × solver iterations), and at a reference setting much
finer than any of them (``--reference``), it runs:

- the **free swing**: the arm's links and hinges without limits, motors, damping or contacts,
  let go under gravity. Its *consistency* (RMS hinge-angle error against the reference's
  swing, rad) and its *energy drift* (largest change of the total energy over the largest
  kinetic energy it reached);
- the **reach**: the PID reach from rest to a goal, no pads; its consistency (rad);
- the **grasp scene**: the hand closes on a 4 cm cylinder, lets it go, lifts and holds it;
  its consistency (m: the cylinder in the palm's frame and the palm, at each phase's end) and
  its outcome (stable, or why not);
- the **grid trials**: Stage 2's grasp trial at each point of ``--grid`` from the target's own
  motor state, with each of a fixed set of perturbations (``--points``, ``--span``,
  ``--center``, as in ``study ceiling``); their outcomes (stable grasp or the failure's
  cause) against the reference's, trial by trial.

Every scene is built as everywhere else in graspling, with the experiment config's trial setup
(``--config``, ``--set``); only the world's time step and solver iterations change (every
duration is in seconds, the grasp test's grace too, so each lasts as long at every step).
Results go to ``--out`` (default
``studies/speed-accuracy``): one JSON per (backend, setting), cached there keyed on the config
and the build; ``speed-accuracy.csv``; ``summary.md``; and ``speed-accuracy.png``.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import sys
import time
from pathlib import Path
from typing import Any, Callable, TypeVar

from . import _graspling as g
from . import study as st
from ._util import atomic_write, folder_lock

SCENES = ("swing", "reach", "grasp")
GRASPED: str = g.experiment.GRASP_FAILURES[0]  # the outcome of a stable grasp ("grasped")

T = TypeVar("T")


def parse_list(text: str, kind: Callable[[str], T], what: str) -> list[T]:
    try:
        v = [kind(x) for x in text.split(",") if x.strip()]
    except ValueError:
        raise st.StudyError(f"{what} {text!r}: must be numbers separated by commas") from None
    if not v:
        raise st.StudyError(f"{what} {text!r}: name at least one value")
    return v


def world_config(time_step: float, iterations: int) -> g.physics.WorldConfig:
    w = g.physics.WorldConfig()
    w.time_step, w.solver_iterations = time_step, iterations
    return w


def setting_config(config_json: str, time_step: float, iterations: int) -> str:
    """The experiment config at one setting: its world's step and iterations."""
    return st.apply_overrides(
        config_json,
        [
            f"stage1.trial.world.time_step={time_step!r}",
            f"stage1.trial.world.solver_iterations={iterations}",
        ],
        "the setting",
    ).to_json()


def trace_dict(t: g.experiment.SimTrace) -> dict[str, Any]:
    return {
        "time_step": t.time_step,
        "solver_iterations": t.solver_iterations,
        "steps": t.steps,
        "simulated_s": t.simulated,
        "wall_s": t.wall,
        "engine_s": t.engine,
        "wall_per_sim_s": t.wall_per_simulated_second,
        "ok": bool(t.status),
        "status": str(t.status.code).split(".")[-1],
        "outcome": t.outcome,
        "times": list(t.times),
        "states": [[float(x) for x in s] for s in t.states],
        "energy": list(t.energy),
        "kinetic": list(t.kinetic),
    }


def trace_from(d: dict[str, Any]) -> g.experiment.SimTrace:
    t = g.experiment.SimTrace()
    t.times, t.energy, t.kinetic = d["times"], d["energy"], d["kinetic"]
    t.states = [list(s) for s in d["states"]]
    return t


def _setting_job(job: dict[str, Any]) -> dict[str, Any]:
    """One (backend, setting): the three scenes and the grid trials, in its own process."""
    backend, dt, iters = job["backend"], job["time_step"], job["iterations"]
    cfg = g.experiment.ExperimentConfig.from_json(job["config"], "study")
    world = world_config(dt, iters)
    t0 = time.perf_counter()
    scene = g.touch.GraspScenarioConfig()
    scenes = {
        "swing": trace_dict(g.experiment.free_swing(backend, world)),
        "reach": trace_dict(g.experiment.reach_trace(backend, world)),
        "grasp": trace_dict(g.experiment.grasp_trace(backend, world, scene)),
    }
    cc = g.experiment.GraspCeilingConfig()
    cc.points, cc.span, cc.center = job["points"], job["span"], job["center"]
    cc.stop_at_first, cc.threads = False, 1
    stage1 = g.experiment.Stage1(cfg.resolved_stage1(), backend)
    t1 = time.perf_counter()
    rep = g.experiment.grasp_ceiling(
        stage1, cfg.resolved_stage2(), g.experiment.CeilingStart.own, cc
    )
    grid_wall = time.perf_counter() - t1
    outcomes = [o for p in rep.points for o in p.outcomes]
    steps = sum(t.reach.steps for p in rep.points for t in p.trials)
    return {
        "kind": "speed-accuracy",
        "backend": backend,
        "time_step": dt,
        "iterations": iters,
        "reference": job["reference"],
        "scenes": scenes,
        "grid": {
            "trials": len(outcomes),
            "outcomes": outcomes,
            "grasps": outcomes.count(GRASPED),
            "causes": dict(rep.causes),
            "steps": steps,
            "wall_s": grid_wall,
            "wall_per_sim_s": grid_wall / (steps * dt) if steps else 0.0,
        },
        "wall_s": time.perf_counter() - t0,
        "build": st.build_key(),
    }


def compare(results: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Per backend and setting, the measures against that backend's reference run."""
    refs = {r["backend"]: r for r in results if r["reference"]}
    rows = []
    for r in results:
        ref = refs[r["backend"]]
        row: dict[str, Any] = {
            "backend": r["backend"],
            "time_step": r["time_step"],
            "iterations": r["iterations"],
            "reference": r["reference"],
        }
        for scene in SCENES:
            s, rs = r["scenes"][scene], ref["scenes"][scene]
            row[f"{scene}_wall_per_sim_s"] = s["wall_per_sim_s"]
            row[f"{scene}_ok"] = s["ok"]
            row[f"{scene}_consistency"] = (
                g.experiment.consistency_error(trace_from(s), trace_from(rs))
                if s["states"] and rs["states"]
                else math.nan
            )
        row["swing_energy_drift"] = g.experiment.energy_drift(trace_from(r["scenes"]["swing"]))
        row["grasp_outcome"] = r["scenes"]["grasp"]["outcome"]
        row["grasp_outcome_same"] = row["grasp_outcome"] == ref["scenes"]["grasp"]["outcome"]
        a, b = r["grid"]["outcomes"], ref["grid"]["outcomes"]
        row["grid_trials"] = len(a)
        row["grid_agree"] = sum(x == y for x, y in zip(a, b))
        row["grid_differ"] = len(a) - row["grid_agree"]
        row["grid_grasps"] = a.count(GRASPED)
        row["grid_grasp_agree"] = sum((x == GRASPED) == (y == GRASPED) for x, y in zip(a, b))
        row["grid_wall_per_sim_s"] = r["grid"]["wall_per_sim_s"]
        rows.append(row)
    rows.sort(key=lambda x: (x["backend"], not x["reference"], x["time_step"], x["iterations"]))
    return rows


CSV_FIELDS = [
    "backend",
    "time_step",
    "iterations",
    "reference",
    "swing_wall_per_sim_s",
    "swing_consistency",
    "swing_energy_drift",
    "reach_wall_per_sim_s",
    "reach_consistency",
    "grasp_wall_per_sim_s",
    "grasp_consistency",
    "grasp_outcome",
    "grasp_outcome_same",
    "grid_trials",
    "grid_agree",
    "grid_grasp_agree",
    "grid_grasps",
    "grid_wall_per_sim_s",
]


def summary(rows: list[dict[str, Any]], command: str) -> str:
    lines = [
        "# Speed against accuracy",
        "",
        f"`{command}`",
        "",
        "Wall time per simulated second (s/s, one core) and accuracy against each backend's "
        "reference run (the first row of each backend). Consistency: RMS state error against "
        "the reference (swing and reach: rad of hinge angle; grasp: mm). Energy drift: the "
        "free swing's largest |E(t) − E(0)| over its largest kinetic energy. Grid: trials "
        "whose outcome (a stable grasp or the failure's cause) is the reference's; in "
        "brackets, those whose grasped-or-not is.",
        "",
        "| backend | step ms | iterations | swing s/s | swing rad | energy drift | reach s/s | "
        "reach rad | grasp s/s | grasp mm | grasp outcome | grid s/s | grid same | grid grasps |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]

    def num(v: float | None, fmt: str) -> str:
        return "—" if v is None or (isinstance(v, float) and math.isnan(v)) else format(v, fmt)

    for r in rows:
        ref = " (reference)" if r["reference"] else ""

        def bad(s: str, r: dict[str, Any] = r) -> str:
            return "" if r[f"{s}_ok"] else " failed"

        lines.append(
            f"| {r['backend']} | {1e3 * r['time_step']:g}{ref} | {r['iterations']} | "
            f"{num(r['swing_wall_per_sim_s'], '.3f')}{bad('swing')} | {num(r['swing_consistency'], '.2e')} | "
            f"{num(r['swing_energy_drift'], '.2e')} | {num(r['reach_wall_per_sim_s'], '.3f')}{bad('reach')} | "
            f"{num(r['reach_consistency'], '.2e')} | {num(r['grasp_wall_per_sim_s'], '.3f')}{bad('grasp')} | "
            f"{num(1e3 * r['grasp_consistency'], '.2f')} | {r['grasp_outcome']} | "
            f"{num(r['grid_wall_per_sim_s'], '.3f')} | {r['grid_agree']} of {r['grid_trials']} "
            f"({r['grid_grasp_agree']}) | {r['grid_grasps']} |"
        )
    lines.append("")
    return "\n".join(lines)


def plot(rows: list[dict[str, Any]], path: Path) -> None:
    """Three panels against wall time per simulated second: the reach's consistency, the free
    swing's energy drift, and the grid trials whose outcome differs from the reference's. One
    line per backend and iteration count, through the time steps."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(15, 4.5))
    panels = [
        ("reach_consistency", "reach_wall_per_sim_s", "reach: RMS hinge error (rad)", True),
        ("swing_energy_drift", "swing_wall_per_sim_s", "free swing: energy drift", True),
        ("grid_differ", "grid_wall_per_sim_s", "grid trials with another outcome", False),
    ]
    colours: dict[str, str] = {}
    for ax, (y, x, title, log) in zip(axes, panels):
        groups: dict[tuple[str, int], list[dict[str, Any]]] = {}
        for r in rows:
            if not r["reference"]:
                groups.setdefault((r["backend"], r["iterations"]), []).append(r)
        for (backend, iters), rs in sorted(groups.items()):
            rs.sort(key=lambda r: r["time_step"])
            xs = [r[x] for r in rs]
            ys = [r[y] if not (log and r[y] <= 0) else math.nan for r in rs]
            colour = colours.setdefault(backend, f"C{len(colours)}")
            style = ["-", "--", ":", "-."][
                sorted({k[1] for k in groups if k[0] == backend}).index(iters) % 4
            ]
            ax.plot(xs, ys, style, marker="o", color=colour, label=f"{backend}, {iters} iterations")
            for r, xv, yv in zip(rs, xs, ys):
                ax.annotate(
                    f"{1e3 * r['time_step']:g} ms",
                    (xv, yv),
                    fontsize=7,
                    xytext=(3, 3),
                    textcoords="offset points",
                )
        ax.set_xscale("log")
        if log:
            ax.set_yscale("log")
        ax.set_xlabel("wall s per simulated s (one core)")
        ax.set_title(title)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write_csv(rows: list[dict[str, Any]], path: Path) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=CSV_FIELDS, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow(r)


def _cmd_speed_accuracy(args: argparse.Namespace) -> int:
    grid = st.parse_triple(args.grid, int, "--grid")
    cfg = st.load_study_config(args.config, list(args.set) + [f"stage2.grid={json.dumps(grid)}"])
    backends = st.parse_backends(args.backends)
    steps = parse_list(args.time_steps, float, "--time-steps")
    iterations = parse_list(args.iterations, int, "--iterations")
    if any(not (s > 0 and math.isfinite(s)) for s in steps):
        raise st.StudyError(f"--time-steps {args.time_steps!r}: every time step must be > 0 s")
    ref = parse_list(args.reference, float, "--reference")
    if len(ref) != 2 or not (ref[0] > 0 and math.isfinite(ref[0])) or ref[1] != int(ref[1]):
        raise st.StudyError(
            f"--reference {args.reference!r}: must be TIME_STEP,ITERATIONS, e.g. 0.00025,50"
        )
    ref_step, ref_iters = ref[0], int(ref[1])
    ray = st.ray_options(args, args.processes)
    points = st.parse_triple(args.points, int, "--points")
    span = st.parse_triple(args.span, float, "--span")
    center = st.parse_triple(args.center, float, "--center")
    cc = g.experiment.GraspCeilingConfig()
    cc.points, cc.span, cc.center = points, span, center
    try:
        g.experiment.ceiling_candidates(cc)
        settings = [(ref_step, ref_iters, True)] + [
            (s, i, False) for s in steps for i in iterations
        ]
        configs = {
            (s, i): setting_config(cfg.to_json(), s, i) for s, i, _ in settings
        }  # validates each
        for s, i, _ in settings:
            g.physics.create_world(backends[0], world_config(s, i))
    except g.ConfigError as e:
        raise st.StudyError(f"{e}") from None
    if any(s <= ref_step for s in steps):
        raise st.StudyError(
            f"--reference {args.reference!r}: its time step must be below every --time-steps value"
        )
    out = Path(args.out or "studies/speed-accuracy")
    with folder_lock(out, "study"):
        build = st.build_key()
        jobs = []
        for backend in backends:
            for s, i, is_ref in settings:
                job = {
                    "config": configs[(s, i)],
                    "backend": backend,
                    "time_step": s,
                    "iterations": i,
                    "reference": is_ref,
                    "grid": grid,
                    "points": points,
                    "span": span,
                    "center": center,
                    "file": f"speed-accuracy-{backend}-{s:g}s-{i}it.json",
                    "overrides": list(args.set),
                }
                job["key"] = st.cache_key(
                    json.dumps({k: v for k, v in job.items() if k != "overrides"}), build
                )
                jobs.append(job)
        results = st._run_jobs(jobs, out, _setting_job, args.processes, ray)
        rows = compare(results)
        command = "graspling study speed-accuracy " + " ".join(
            sys.argv[3:] if sys.argv[1:3] == ["study", "speed-accuracy"] else []
        )
        text = summary(rows, command.strip())
        atomic_write(out / "summary.md", text)
        write_csv(rows, out / "speed-accuracy.csv")
        plot(rows, out / "speed-accuracy.png")
    print(json.dumps(rows, indent=2) if args.json else text)
    return 0


def add_parser(kinds: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    s = kinds.add_parser(
        "speed-accuracy",
        help="wall time per simulated second against accuracy, per engine",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    # No --seeds: nothing here is drawn at random (the grid trials are noise-free).
    st.add_common_arguments(s, "studies/speed-accuracy", seeds=False)
    s.add_argument(
        "--time-steps",
        default="0.0005,0.001,0.002",
        help="s, comma-separated (default: %(default)s)",
    )
    s.add_argument(
        "--iterations",
        default="10,20,40",
        help="solver iterations, comma-separated (default: %(default)s)",
    )
    s.add_argument(
        "--reference",
        default="0.00025,50",
        help="the fine setting everything is compared with: TIME_STEP,ITERATIONS (default: %(default)s)",
    )
    s.add_argument(
        "--grid",
        default="3,1,3",
        help="grid points yaw,pitch,elbow of the grid trials (stage2.grid; default: %(default)s)",
    )
    s.add_argument(
        "--points",
        default="1,1,2",
        help="perturbations per DOF of the grid trials (default: %(default)s)",
    )
    s.add_argument(
        "--span", default="0,0,0.3", help="rad, as in study ceiling (default: %(default)s)"
    )
    s.add_argument(
        "--center",
        default="0,0,0.3",
        help="rad; with the defaults the grid trials perturb the elbow by 0 and +0.6 rad (default: %(default)s)",
    )
    s.add_argument(
        "--processes", type=int, default=2, help="settings run at once (default: %(default)s)"
    )
    s.set_defaults(func=_cmd_speed_accuracy)
