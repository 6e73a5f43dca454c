"""``graspling study``: reruns any part of the experiment as a study, with config overrides.

A study is a question a researcher asks of the experiment over seeds and backends, e.g. "how
many grid points can be grasped at all on ODE with 50 solver iterations?" It is a command,
never an environment variable read by a test:

    graspling study ceiling --backends bullet,ode --from own --set stage1.trial.world.solver_iterations=50
    graspling study ceiling --backends bullet --from network --seeds 1-5
    graspling study experiment --backends bullet,ode --seeds 1-5 --set stage2.trials=900
    graspling study replay --run studies/experiment/runs/bullet-seed1-0123abcd --seeds 1-4

Overrides (``--set PATH=VALUE``) name a key of the experiment config by its dotted path, as in
``config.json``; the value is JSON (``0.5``, ``true``, ``[7,3,7]``, ``"stop"``) or, when it
does not parse, a string. Every override is checked against the config's schema before
anything runs: an unknown path (with a did-you-mean), a wrong type or an out-of-range value
stops the command with exit code 2, naming the path.

Results go to ``--out`` (default ``studies/<kind>``), which the study locks while it runs (a
second study into the same folder is refused): one JSON file per (backend, seed, start),
a CSV with one row per grid point or run, and ``summary.md`` with mean ± SD over the seeds.
Finished results are cached there, keyed on the resolved config and the build: a study that
is interrupted and rerun continues where it stopped, and nothing already written is lost.
"""

from __future__ import annotations

import argparse
import csv
import difflib
import hashlib
import io
import json
import os
import signal
import statistics
import subprocess
import sys
import time
from collections.abc import Iterable, Iterator
from pathlib import Path
from typing import Any, Callable, TypeVar

from . import _graspling as g
from . import cluster
from ._util import atomic_write, folder_lock, nonempty

T = TypeVar("T")


class StudyError(ValueError):
    """A study's arguments are wrong (an override's path, a seed list, ...)."""


# ---- config overrides by dotted path ----


def _parse_value(text: str) -> Any:
    try:
        return json.loads(text)
    except json.JSONDecodeError:
        return text
    except RecursionError:  # nested too deep for Python's parser (the config allows 64 levels)
        raise StudyError(f"--set value {text[:40]!r}...: nested too deep") from None


def apply_overrides(
    config_json: str, sets: Iterable[str], source: str = "--set"
) -> g.experiment.ExperimentConfig:
    """The config of ``config_json`` with each ``PATH=VALUE`` of ``sets`` applied, validated
    strictly (ConfigError naming the path). The path must name an existing key."""
    tree = json.loads(config_json)
    for item in sets:
        if "=" not in item:
            raise StudyError(f"--set {item!r}: must be PATH=VALUE, e.g. stage2.trials=900")
        path, value = item.split("=", 1)
        keys = path.strip().split(".")
        node = tree
        for depth, key in enumerate(keys):
            if not isinstance(node, dict) or key not in node:
                where = ".".join(keys[:depth]) or "the config"
                choices = list(node) if isinstance(node, dict) else []
                near = difflib.get_close_matches(key, choices, n=1)
                hint = f' (did you mean "{".".join(keys[:depth] + [near[0]])}"?)' if near else ""
                raise g.ConfigError(f"{path}: unknown key {key!r} in {where}{hint} (in {source})")
            if depth == len(keys) - 1:
                old = node[key]
                new = _parse_value(value)
                if isinstance(old, dict):
                    raise g.ConfigError(f"{path}: is a section of keys, not a value (in {source})")
                node[key] = new
            else:
                node = node[key]
    return g.experiment.ExperimentConfig.from_json(json.dumps(tree), source)


def load_study_config(config: str | None, sets: Iterable[str]) -> g.experiment.ExperimentConfig:
    """The experiment config of ``--config`` (or the defaults) with ``--set`` overrides."""
    base = g.experiment.ExperimentConfig.load(config) if config else g.experiment.ExperimentConfig()
    return apply_overrides(
        base.to_json(), list(sets), "--set" if not config else f"--set on {config}"
    )


MAX_SEED = 2**64 - 1  # a seed is a whole number in [0, 2^64 - 1], as ExperimentConfig.seed


def parse_seeds(text: str) -> list[int]:
    """``"1-5"``, ``"1,3,7"`` or ``"2"`` as a list of seeds."""
    seeds: list[int] = []
    try:
        for part in text.split(","):
            part = part.strip()
            if "-" in part:
                a, b = part.split("-", 1)
                lo, hi = int(a), int(b)
                if hi < lo:
                    raise StudyError(f"--seeds {text!r}: range {part!r} runs backwards")
                seeds.extend(range(lo, hi + 1))
            elif part:
                seeds.append(int(part))
    except ValueError:
        raise StudyError(f"--seeds {text!r}: must be seeds like 1-5 or 1,3,7") from None
    if not seeds or any(s < 0 or s > MAX_SEED for s in seeds):
        raise StudyError(f"--seeds {text!r}: must name at least one seed, each in [0, 2^64 - 1]")
    return sorted(dict.fromkeys(seeds))


def parse_backends(text: str) -> list[str]:
    names = [b.strip() for b in text.split(",") if b.strip()]
    have = g.physics.available_backends()
    for b in names:
        if b not in have:
            raise g.BackendError(f"unknown backend {b!r}; this build has: {', '.join(have)}")
    if not names:
        raise StudyError("--backends: name at least one backend")
    return names


def parse_triple(text: str, kind: Callable[[str], T], what: str) -> list[T]:
    try:
        v = [kind(x) for x in text.split(",")]
    except ValueError:
        raise StudyError(f"{what} {text!r}: must be three numbers, e.g. 1,5,5") from None
    if len(v) != 3:
        raise StudyError(f"{what} {text!r}: must be three numbers (yaw, pitch, elbow)")
    return v


def build_key() -> str:
    """What identifies this build: the version and the extension module's bytes."""
    h = hashlib.sha256(g.VERSION.encode())
    with open(g.__file__, "rb") as f:
        h.update(f.read())
    return h.hexdigest()[:16]


def cache_key(*parts: str) -> str:
    h = hashlib.sha256()
    for p in parts:
        h.update(p.encode())
        h.update(b"\0")
    return h.hexdigest()[:16]


def runs(
    cfg: g.experiment.ExperimentConfig, backends: list[str], seeds: list[int]
) -> Iterator[tuple[str, int, str]]:
    """(backend, seed, the resolved config's JSON) for every run of a study."""
    for backend in backends:
        for seed in seeds:
            cfg.seed = seed
            yield backend, seed, cfg.to_json()


def mean_sd(values: list[float]) -> tuple[float, float]:
    if not values:
        return float("nan"), float("nan")
    return statistics.fmean(values), (statistics.stdev(values) if len(values) > 1 else 0.0)


def fmt_pct(values: list[float]) -> str:
    m, s = mean_sd([100 * v for v in values])
    return f"{m:.1f} ± {s:.1f} %" if len(values) > 1 else f"{m:.1f} %"


# ---- the grasp ceiling ----


def run_report(run: Path) -> dict[str, Any]:
    """A finished experiment run's report.json, checked to hold Stage 2's grid evaluation
    (``report["stage2"]["eval"]["points"]``, one per grid point, each with its ``goal``)."""
    if not run.is_dir():
        raise StudyError(
            f"--run {run}: not a folder (an experiment's run folder, with report.json and config.json)"
        )
    path = run / "report.json"
    try:
        report: dict[str, Any] = json.loads(path.read_text())
        points = report["stage2"]["eval"]["points"]
        if not points or any(len(p["goal"]) != 3 for p in points):
            raise KeyError("goal")
    except OSError as e:
        raise StudyError(f"--run {run}: cannot read report.json ({e.strerror})") from None
    except (json.JSONDecodeError, KeyError, TypeError):
        raise StudyError(
            f"--run {run}: report.json has no Stage 2 grid evaluation (a run that finished Stage 2)"
        ) from None
    return report


def trained_stage1(
    cfg: g.experiment.ExperimentConfig, backend: str, cache_dir: Path
) -> g.experiment.Stage1:
    """Stage 1 of ``cfg`` trained on ``backend``: from the cache when this config and build
    trained it before, else trained now and cached."""
    s1cfg = cfg.resolved_stage1()
    key = cache_key(
        json.dumps(json.loads(cfg.to_json())["stage1"], sort_keys=True),
        str(cfg.seed),
        backend,
        build_key(),
    )
    path = cache_dir / f"stage1-{backend}-seed{cfg.seed}-{key}.bin"
    stage = g.experiment.Stage1(s1cfg, backend)
    if path.exists():
        stage.restore(path.read_bytes(), str(path))
        return stage
    while stage.trials_done < s1cfg.trials:
        stage.run_trial()
    atomic_write(path, stage.state_bytes())
    return stage


def trial_summary(t: g.experiment.GraspTrialResult) -> dict[str, Any]:
    """What a study keeps of one grasp trial: enough to tell how it went."""
    return {
        "perturbation": [round(float(x), 4) for x in t.perturbation],
        "failure": t.failure,
        "reflex_part": t.reflex_part,
        "reflex_time": round(t.reflex_time, 4),
        "removal_time": round(t.removal_time, 4),
        "touched": bool(t.reach.touched),
        "first_touch_time": round(t.reach.first_touch_time, 4),
        "closest_gap_m": round(t.reach.closest_distance, 4),
        "target_max_shift_m": round(t.reach.target_max_shift, 4),
        "shift_closed_m": round(t.target_shift_closed, 4),
        "hand_to_axis_closed_m": round(t.hand_to_axis_closed, 4),
        "thumb_closed_n": round(t.thumb_touch_closed, 3),
        "finger_closed_n": round(t.finger_touch_closed, 3),
        "max_deviation_m": round(t.max_deviation, 4),
        "test": t.test.reason if t.tested else "",
        "drift_m": round(t.test.drift, 4) if t.tested else None,
        "max_slip_mps": round(t.test.max_slip, 4) if t.tested else None,
    }


def _ceiling_job(job: dict[str, Any]) -> dict[str, Any]:
    """One (backend, seed, start) ceiling search, in its own process."""
    cfg = g.experiment.ExperimentConfig.from_json(job["config"], "study")
    backend, start = job["backend"], job["start"]
    cc = g.experiment.GraspCeilingConfig()
    cc.points, cc.span, cc.stop_at_first, cc.threads = (
        job["points"],
        job["span"],
        job["stop_at_first"],
        job["threads"],
    )
    cc.center = job["center"]
    t0 = time.perf_counter()
    stage1 = (
        trained_stage1(cfg, backend, Path(job["cache_dir"]))
        if start == "network"
        else g.experiment.Stage1(cfg.resolved_stage1(), backend)
    )
    if start == "run":  # the goals the run's final reach network gave at its grid
        rep = g.experiment.grasp_ceiling(stage1, cfg.resolved_stage2(), job["goals"], cc)
    else:
        rep = g.experiment.grasp_ceiling(
            stage1, cfg.resolved_stage2(), getattr(g.experiment.CeilingStart, start), cc
        )
    points = [
        {
            "motor_state": [float(x) for x in p.where.motor_state[:3]],
            "position": [float(x) for x in p.where.position],
            "goal": [float(x) for x in p.goal],
            "graspable": p.graspable,
            "best": [float(x) for x in p.best],
            "tried": p.tried,
            "grasps": p.grasps,
            "outcomes": list(p.outcomes),
            "trials": [trial_summary(t) for t in p.trials],
        }
        for p in rep.points
    ]
    if (
        start == "run"
    ):  # the unperturbed candidate against the run's own evaluation of the same goals
        for p, was in zip(points, job["run_grasped"]):
            p["run_unperturbed_grasped"] = was
    return {
        "kind": "ceiling",
        "backend": backend,
        "seed": cfg.seed,
        "start": start,
        "run": job.get("run"),
        "grid": list(cfg.stage2.grid),
        "points_per_dof": list(cc.points),
        "span": list(cc.span),
        "center": list(cc.center),
        "stop_at_first": cc.stop_at_first,
        "ceiling": rep.ceiling,
        "graspable": rep.graspable,
        "locations": len(rep.points),
        "unperturbed_grasps": rep.unperturbed_grasps,
        "trials": rep.trials,
        "causes": dict(rep.causes),
        "wall_s": time.perf_counter() - t0,
        "build": build_key(),
        "points": points,
    }


def ray_options(args: argparse.Namespace, processes: int) -> cluster.RayOptions | None:
    """``--ray``'s options, checked before anything runs."""
    try:
        return cluster.options(args, processes)
    except ValueError as e:
        raise StudyError(str(e)) from None


class StudyRunError(RuntimeError):
    """Some of a study's runs failed; the others finished and are cached."""


def _run_jobs(
    jobs: list[dict[str, Any]],
    out: Path,
    fn: Callable[[dict[str, Any]], dict[str, Any]],
    processes: int,
    ray: cluster.RayOptions | None = None,
) -> list[dict[str, Any]]:
    """Runs each job not already cached in ``out`` (``job["file"]``), ``processes`` at once
    (or as Ray tasks, ``ray``), writing each result as it finishes; returns every result in
    job order. A job that fails is reported by name once the others have finished, and runs
    again when the same study is run again; nothing finished is lost."""
    results: dict[int, dict[str, Any]] = {}
    todo = []
    for i, job in enumerate(jobs):
        f = out / job["file"]
        if f.exists():
            try:
                r = json.loads(f.read_text())
                if r.get("key") == job["key"]:
                    results[i] = r
                    print(f"  cached: {job['file']}", file=sys.stderr)
                    continue
            except json.JSONDecodeError:
                pass  # a damaged result is run again
        todo.append(i)
    failed: list[str] = []
    for k, r in cluster.execute([jobs[i] for i in todo], fn, processes, out, ray):
        i = todo[k]
        if isinstance(r, BaseException):
            failed.append(f"{jobs[i]['file']}: {type(r).__name__}: {r}")
            print(f"  FAILED: {jobs[i]['file']}: {r}", file=sys.stderr)
            continue
        r["key"] = jobs[i]["key"]
        r["overrides"] = jobs[i]["overrides"]
        atomic_write(out / jobs[i]["file"], json.dumps(r, indent=1))
        results[i] = r
        print(f"  done: {jobs[i]['file']} ({r.get('wall_s', 0):.0f} s)", file=sys.stderr)
    if failed:
        raise StudyRunError(
            f"{len(failed)} of {len(jobs)} runs failed (the {len(results)} others are saved in {out}; "
            "the same command runs the failed ones again):\n  " + "\n  ".join(failed)
        )
    return [results[i] for i in range(len(jobs))]


def ceiling_summary(results: list[dict[str, Any]], command: str) -> str:
    causes = list(g.experiment.GRASP_FAILURES)
    lines = [
        "# Grasp ceiling",
        "",
        f"`{command}`",
        "",
        "| backend | start | seeds | ceiling (grid points with a grasping perturbation) | "
        "unperturbed grasps | trials | " + " | ".join(causes) + " |",
        "|---|---|---|---|---|---|" + "---|" * len(causes),
    ]
    groups: dict[tuple[str, str], list[dict[str, Any]]] = {}
    for r in results:
        groups.setdefault((r["backend"], r["start"]), []).append(r)
    for (backend, start), rs in groups.items():
        seeds = ",".join(str(r["seed"]) for r in rs) if start in ("network", "run") else "—"
        n = rs[0]["locations"]
        cnt = " ".join(f"{r['graspable']}" for r in rs)
        unp = " ".join(
            f"{r['unperturbed_grasps']}" if not any(r.get("center", [0, 0, 0])) else "—" for r in rs
        )
        tot = {c: sum(r["causes"][c] for r in rs) for c in causes}
        lines.append(
            f"| {backend} | {start} | {seeds} | {fmt_pct([r['ceiling'] for r in rs])} ({cnt} of {n}) | "
            f"{unp} | {sum(r['trials'] for r in rs)} | "
            + " | ".join(str(tot[c]) for c in causes)
            + " |"
        )
    lines.append("")
    lines.append(
        "Causes count every trial of the search by the first thing that went wrong (docs/study.md)."
    )
    for r in results:
        if r["start"] != "run" or any(r.get("center", [0, 0, 0])):
            continue
        pairs = [
            (p["outcomes"][0] == "grasped", p.get("run_unperturbed_grasped")) for p in r["points"]
        ]
        pairs = [(a, b) for a, b in pairs if b is not None]
        if not pairs:
            lines.append(
                f"- From run `{r['run']}`: its report has no evaluation without the perturbation to "
                "check the search against."
            )
            continue
        lines.append(
            f"- From run `{r['run']}`: its unperturbed goal grasped again at "
            f"{sum(a == b for a, b in pairs)} of {len(pairs)} grid points as in the run's own evaluation "
            f"without the perturbation ({sum(b for _, b in pairs)} grasped there, {sum(a for a, _ in pairs)} here)."
        )
    lines += perturbation_table(results)
    return "\n".join(lines) + "\n"


def perturbation_table(results: list[dict[str, Any]]) -> list[str]:
    """With every candidate tried (``--all``): per backend and start, the grid points each
    perturbation grasped on its own, best first. The top row is the best single perturbation,
    what a network that learnt one value for the whole grid would reach."""
    full = [r for r in results if not r["stop_at_first"]]
    if not full:
        return []
    lines = [
        "",
        "## Each perturbation on its own",
        "",
        "| backend | start | perturbation (yaw, pitch, elbow) rad | grid points grasped | rate |",
        "|---|---|---|---|---|",
    ]
    groups: dict[tuple[str, str], list[dict[str, Any]]] = {}
    for r in full:
        groups.setdefault((r["backend"], r["start"]), []).append(r)
    for (backend, start), rs in groups.items():
        counts: dict[tuple[float, ...], int] = {}
        n = 0
        for r in rs:
            n += len(r["points"])
            for p in r["points"]:
                for t in p["trials"]:
                    key = tuple(round(x, 4) for x in t["perturbation"])
                    counts[key] = counts.get(key, 0) + (t["failure"] == "grasped")
        for key, c in sorted(counts.items(), key=lambda kv: -kv[1]):
            lines.append(
                f"| {backend} | {start} | ({', '.join(f'{x:+.2f}' for x in key)}) | {c} of {n} | "
                f"{100.0 * c / max(1, n):.1f} % |"
            )
    lines += [
        "",
        "How smooth the map is over the grid: at each point, the perturbation that grasped at "
        "most of its neighbours (the other points within one grid step in every DOF, ties to the "
        "smaller perturbation) tried there. A learner that generalises from nearby targets can "
        "reach about this; the ceiling needs the right value at every point.",
        "",
    ]
    for (backend, start), rs in groups.items():
        hits = sum(neighbour_choice(r["points"]) for r in rs)
        n = sum(len(r["points"]) for r in rs)
        lines.append(f"- {backend}, from {start}: {hits} of {n} ({100.0 * hits / max(1, n):.1f} %)")
    return lines


def neighbour_choice(points: list[dict[str, Any]]) -> int:
    """Grid points whose neighbours' best perturbation (see perturbation_table) grasps there."""

    def index(d: int) -> list[int]:
        values = sorted({round(p["motor_state"][d], 6) for p in points})
        return [values.index(round(p["motor_state"][d], 6)) for p in points]

    idx = list(zip(index(0), index(1), index(2)))
    outcome = [[t["failure"] == "grasped" for t in p["trials"]] for p in points]
    hits = 0
    for i in range(len(points)):
        score = [0] * len(outcome[i])
        for j in range(len(points)):
            if (
                j != i
                and max(abs(a - b) for a, b in zip(idx[i], idx[j])) <= 1
                and len(outcome[j]) == len(score)
            ):
                score = [s + o for s, o in zip(score, outcome[j])]
        if score:
            hits += outcome[i][score.index(max(score))]
    return hits


def write_ceiling_csv(results: list[dict[str, Any]], path: Path) -> None:
    buf = io.StringIO(newline="")
    w = csv.writer(buf)
    w.writerow(
        [
            "backend",
            "start",
            "seed",
            "yaw",
            "pitch",
            "elbow",
            "goal_yaw",
            "goal_pitch",
            "goal_elbow",
            "graspable",
            "best_yaw",
            "best_pitch",
            "best_elbow",
            "tried",
            "grasps",
            "outcomes",
        ]
    )
    for r in results:
        for p in r["points"]:
            w.writerow(
                [
                    r["backend"],
                    r["start"],
                    r["seed"],
                    *[f"{x:.4f}" for x in p["motor_state"]],
                    *[f"{x:.4f}" for x in p["goal"]],
                    int(p["graspable"]),
                    *[f"{x:.3f}" for x in p["best"]],
                    p["tried"],
                    p["grasps"],
                    " ".join(p["outcomes"]),
                ]
            )
    atomic_write(path, buf.getvalue())


def _cmd_ceiling(args: argparse.Namespace) -> int:
    report = None
    if args.start == "run":
        if args.run is None:
            raise StudyError("--from run: name the run folder with --run DIR")
        for flag, value in (("--backends", args.backends), ("--seeds", args.seeds)):
            if value is not None:
                raise StudyError(f"{flag}: with --from run the backend and seed are the run's own")
        report = run_report(Path(args.run))
        cfg = load_study_config(args.config or str(Path(args.run) / "config.json"), args.set)
        if not isinstance(report.get("backend"), str) or not report["backend"]:
            raise StudyError(f"--run {args.run}: report.json names no backend")
        backends, seeds = (
            parse_backends(report["backend"]),
            [cfg.seed],
        )  # one this build lacks: refused by name
        grid = list(cfg.stage2.grid)
        n = grid[0] * grid[1] * grid[2]
        if len(report["stage2"]["eval"]["points"]) != n:
            raise StudyError(
                f"--run {args.run}: its report has {len(report['stage2']['eval']['points'])} grid "
                f"points, the config's stage2.grid {grid} has {n}"
            )
    else:
        if args.run is not None:
            raise StudyError(f"--run: only with --from run (not --from {args.start})")
        cfg = load_study_config(args.config, args.set)
        backends = parse_backends(args.backends or g.physics.default_backend())
        seeds = parse_seeds(args.seeds or "1") if args.start == "network" else [cfg.seed]
    points = parse_triple(args.points, int, "--points")
    span = parse_triple(args.span, float, "--span")
    center = parse_triple(args.center, float, "--center")
    cc = g.experiment.GraspCeilingConfig()
    cc.points, cc.span, cc.center = points, span, center  # validated here, before anything runs
    try:
        g.experiment.ceiling_candidates(cc)
    except g.ConfigError as e:
        field = str(e).split(":", 1)[0].rsplit(".", 1)[-1]  # "GraspCeilingConfig.span: ..."
        raise StudyError(f"--{field}: {e}") from None
    # Each search runs `threads` trials at once; the processes share the machine's cores.
    processes = max(1, (os.cpu_count() or 2) // max(1, args.threads))
    ray = ray_options(args, processes)
    out = Path(args.out or "studies/ceiling")
    with folder_lock(out, "study"):
        return _ceiling_locked(
            args, cfg, backends, seeds, points, span, center, out, processes, ray, report
        )


def _ceiling_locked(
    args: argparse.Namespace,
    cfg: g.experiment.ExperimentConfig,
    backends: list[str],
    seeds: list[int],
    points: list[int],
    span: list[float],
    center: list[float],
    out: Path,
    processes: int,
    ray: cluster.RayOptions | None,
    report: dict[str, Any] | None = None,
) -> int:
    build = build_key()
    jobs = []
    for backend, seed, text in runs(cfg, backends, seeds):
        job: dict[str, Any] = {
            "config": text,
            "backend": backend,
            "start": args.start,
            "points": points,
            "span": span,
            "center": center,
            "stop_at_first": not args.all,
            "threads": args.threads,
            "cache_dir": str(out / "cache"),
            "file": f"ceiling-{backend}-{args.start}-seed{seed}.json",
            "overrides": list(args.set),
        }
        extra = ""
        if report is not None:
            evaluated = report["stage2"]["eval"]
            job["goals"] = [[float(x) for x in p["goal"]] for p in evaluated["points"]]
            job["run"] = str(args.run)
            # None where the run has no evaluation without the perturbation: nothing to check against.
            without = evaluated.get("without_perturbation", {}).get("points", [])
            job["run_grasped"] = (
                [bool(p["grasped"]) for p in without]
                if len(without) == len(job["goals"])
                else [None] * len(job["goals"])
            )
            extra = json.dumps(job["goals"])
        job["key"] = cache_key(
            text,
            backend,
            args.start,
            str(points),
            str(span),
            str(center),
            str(not args.all),
            build,
            extra,
        )
        jobs.append(job)
    results = _run_jobs(jobs, out, _ceiling_job, processes, ray)
    command = "graspling study ceiling " + " ".join(
        sys.argv[3:] if sys.argv[1:3] == ["study", "ceiling"] else []
    )
    summary = ceiling_summary(results, command.strip())
    atomic_write(out / "summary.md", summary)
    write_ceiling_csv(results, out / "ceiling.csv")
    if args.json:
        print(
            json.dumps([{k: v for k, v in r.items() if k != "points"} for r in results], indent=2)
        )
    else:
        print(summary)
    return 0


# ---- the whole experiment over seeds and backends ----


def _stop_with_parent() -> None:
    """In a run's process, before it starts (Linux): a SIGTERM when the study's worker that
    started it dies, so that a killed study does not leave its runs going. A run stops cleanly
    on SIGTERM, and the study run again resumes it from its checkpoint."""
    if sys.platform.startswith("linux"):
        try:
            import ctypes

            ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
        except (OSError, AttributeError):
            pass


def _experiment_job(job: dict[str, Any]) -> dict[str, Any]:
    """One whole experiment run, in a child process (`graspling experiment --resume`), so an
    interrupted study continues each run from its checkpoint."""
    run_dir = Path(job["run_dir"])
    run_dir.mkdir(parents=True, exist_ok=True)
    cfg_path = run_dir / "study-config.json"
    atomic_write(cfg_path, job["config"])
    cmd = [
        sys.executable,
        "-m",
        "graspling",
        "experiment",
        "--backend",
        job["backend"],
        "--config",
        str(cfg_path),
        "--out",
        str(run_dir),
        "--quiet",
    ]
    if (run_dir / "checkpoint.bin").exists():
        cmd.append("--resume")
    elif (run_dir / "report.json").exists():
        cmd.append("--force")
    t0 = time.perf_counter()
    p = subprocess.run(
        cmd,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
        preexec_fn=_stop_with_parent,
    )
    if p.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} exited {p.returncode}: {p.stderr.strip()[-2000:]}")
    rep = json.loads((run_dir / "report.json").read_text())
    return {
        "kind": "experiment",
        "backend": job["backend"],
        "seed": job["seed"],
        "run_dir": str(run_dir),
        "wall_s": time.perf_counter() - t0,
        "headline": headline(rep),
    }


def headline(rep: dict[str, Any]) -> dict[str, Any]:
    """The numbers a study compares, from a run's report.json (docs/experiment_report.md)."""
    s1 = rep.get("stage1", {})
    e1 = s1.get("eval", {})
    s2 = rep.get("stage2", {})
    e2 = s2.get("eval", {})
    wo = e2.get("without_perturbation", {})
    return {
        "stage1_touch_success": e1.get("touch_success_rate"),
        "stage1_miss_mean_cm": e1.get("miss_distance_cm", {}).get("mean"),
        "grasp_with": e2.get("grasp_success_rate"),
        "grasp_without": wo.get("grasp_success_rate"),
        "ceiling": s2.get("ceiling", {}).get("ceiling"),
        "opposition_with": e2.get("opposition_touch_rate"),
        "opposition_without": wo.get("opposition_touch_rate"),
        "stage2_stable": s2.get("stable_trials"),
        "stage2_failed": s2.get("failed_trials"),
        "wall_s": rep.get("timing", {}).get("wall_s"),
    }


def experiment_summary(results: list[dict[str, Any]], command: str) -> str:
    cols = [
        ("stage1_touch_success", "Stage 1 touch success", True),
        ("stage1_miss_mean_cm", "misses' gap (cm)", False),
        ("grasp_with", "grid grasps with perturbation", True),
        ("grasp_without", "without", True),
        ("ceiling", "grasp ceiling", True),
        ("opposition_with", "opposition with", True),
        ("opposition_without", "without", True),
        ("stage2_stable", "Stage 2 stable grasps in training", False),
        ("stage2_failed", "failed (torn) training trials", False),
    ]
    lines = [
        "# Experiment study",
        "",
        f"`{command}`",
        "",
        "| backend | seeds | " + " | ".join(c[1] for c in cols) + " |",
        "|---|---|" + "---|" * len(cols),
    ]
    groups: dict[str, list[dict[str, Any]]] = {}
    for r in results:
        groups.setdefault(r["backend"], []).append(r)
    for backend, rs in groups.items():
        cells = []
        for key, _, pct in cols:
            vals = [r["headline"][key] for r in rs if r["headline"].get(key) is not None]
            if not vals:
                cells.append("—")
            elif pct:
                cells.append(fmt_pct(vals))
            else:
                m, s = mean_sd([float(v) for v in vals])
                cells.append(f"{m:.2f} ± {s:.2f}")
        lines.append(
            f"| {backend} | {','.join(str(r['seed']) for r in rs)} | " + " | ".join(cells) + " |"
        )
    lines += [
        "",
        "Per run:",
        "",
        "| backend | seed | " + " | ".join(c[0] for c in cols) + " | wall s |",
        "|---|---|" + "---|" * (len(cols) + 1),
    ]
    for r in results:
        h = r["headline"]
        lines.append(
            f"| {r['backend']} | {r['seed']} | "
            + " | ".join(
                "—" if h.get(k) is None else (f"{100 * h[k]:.1f} %" if p else f"{h[k]:.2f}")
                for k, _, p in cols
            )
            + f" | {r['wall_s']:.0f} |"
        )
    return "\n".join(lines) + "\n"


def _cmd_experiment(args: argparse.Namespace) -> int:
    cfg = load_study_config(args.config, args.set)
    backends = parse_backends(args.backends)
    seeds = parse_seeds(args.seeds)
    ray = ray_options(args, args.processes)
    out = Path(args.out or "studies/experiment")
    with folder_lock(out, "study"):
        return _experiment_locked(args, cfg, backends, seeds, out, ray)


def _experiment_locked(
    args: argparse.Namespace,
    cfg: g.experiment.ExperimentConfig,
    backends: list[str],
    seeds: list[int],
    out: Path,
    ray: cluster.RayOptions | None,
) -> int:
    build = build_key()
    jobs = []
    for backend, seed, text in runs(cfg, backends, seeds):
        key = cache_key(text, backend, build)
        jobs.append(
            {
                "config": text,
                "backend": backend,
                "seed": seed,
                "run_dir": str(out / "runs" / f"{backend}-seed{seed}-{key[:8]}"),
                "file": f"experiment-{backend}-seed{seed}.json",
                "key": key,
                "overrides": list(args.set),
            }
        )
    results = _run_jobs(jobs, out, _experiment_job, args.processes, ray)
    command = "graspling study experiment " + " ".join(
        sys.argv[3:] if sys.argv[1:3] == ["study", "experiment"] else []
    )
    summary = experiment_summary(results, command.strip())
    atomic_write(out / "summary.md", summary)
    buf = io.StringIO(newline="")
    w = csv.writer(buf)
    keys = list(results[0]["headline"]) if results else []
    w.writerow(["backend", "seed", *keys, "run_dir"])
    for r in results:
        w.writerow([r["backend"], r["seed"], *[r["headline"].get(k) for k in keys], r["run_dir"]])
    atomic_write(out / "experiment.csv", buf.getvalue())
    print(json.dumps(results, indent=2) if args.json else summary)
    return 0


def add_common_arguments(
    q: argparse.ArgumentParser, out: str, seeds: bool = True, from_run: bool = False
) -> None:
    """The arguments every study kind takes: backends, seeds (where anything is drawn at
    random), the config and its overrides, the output folder, JSON, and --ray. With
    ``from_run`` the backends and seeds default to None (the command resolves them: a run
    folder brings its own)."""
    tail = "; with --from run: the run's" if from_run else ""
    q.add_argument(
        "--backends",
        default=None if from_run else g.physics.default_backend(),
        help=f"comma-separated (default: {g.physics.default_backend()}{tail})",
    )
    if seeds:
        q.add_argument(
            "--seeds", default=None if from_run else "1", help=f"e.g. 1-5 or 1,3 (default: 1{tail})"
        )
    q.add_argument(
        "--config",
        type=nonempty("a config file"),
        default=None,
        help="an experiment config file (default: the defaults)",
    )
    q.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="PATH=VALUE",
        help="override one config key by its dotted path (repeatable)",
    )
    q.add_argument(
        "--out",
        type=nonempty("a folder"),
        default=None,
        help=f"the study's folder (default: {out})",
    )
    q.add_argument("--json", action="store_true", help="print the results as JSON")
    cluster.add_arguments(q)


def add_parser(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    p = sub.add_parser(
        "study",
        help="rerun part of the experiment over seeds and backends, with config overrides",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    kinds = p.add_subparsers(dest="study", required=True)
    common = add_common_arguments

    c = kinds.add_parser(
        "ceiling", help="search each grid point for a perturbation that grasps (the grasp ceiling)"
    )
    common(c, "studies/ceiling", from_run=True)
    c.add_argument(
        "--from",
        dest="start",
        choices=["own", "network", "run"],
        default="own",
        help="start each search at the target's own motor state, a trained Stage 1 "
        "network's goal, or the goal a finished run's final reach network gave "
        "(report.json; with --run) (default: %(default)s; --seeds only matters for network)",
    )
    c.add_argument(
        "--run",
        type=nonempty("a run folder"),
        default=None,
        help="with --from run: an experiment's run folder (report.json, config.json); its "
        "backend, seed and config (--config replaces it, --set applies on top)",
    )
    c.add_argument(
        "--points",
        default="1,5,5",
        help="candidates per DOF yaw,pitch,elbow (default: %(default)s)",
    )
    c.add_argument(
        "--span",
        default="0.4,0.6,0.6",
        help="largest perturbation per DOF, rad (default: %(default)s)",
    )
    c.add_argument(
        "--center",
        default="0,0,0",
        help="the perturbation the candidates are spread around, rad (default: %(default)s)",
    )
    c.add_argument(
        "--all", action="store_true", help="try every candidate, not only up to the first grasp"
    )
    c.add_argument(
        "--threads", type=int, default=2, help="trials at once per search (default: %(default)s)"
    )
    c.set_defaults(func=_cmd_ceiling)

    e = kinds.add_parser(
        "experiment", help="the whole experiment per (backend, seed), summarised mean ± SD"
    )
    common(e, "studies/experiment")
    e.add_argument(
        "--processes",
        type=int,
        default=1,
        help="runs at once (each uses the config's threads for its evaluations; default: %(default)s)",
    )
    e.set_defaults(func=_cmd_experiment)

    from . import soak  # its own module: the soak is a study of the trial, not of learning

    soak.add_parser(kinds, common)
    from . import speed_accuracy  # its own module: a study of the engines, not of learning

    speed_accuracy.add_parser(kinds)
    from . import replay  # its own module: a study of the learner alone, no physics

    replay.add_parser(kinds)
