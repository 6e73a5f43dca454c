"""``graspling bench``: where an experiment's time goes, per backend (docs/benchmarks.md).

It runs a short experiment per backend on one thread (every trial on the calling thread, so a
stage's wall time is its trials', its learning and the rest) and splits it: per trial kind
(Stage 1 training and evaluation reaches, Stage 2 training trials, grid trials), the wall time
per trial by phase (building the world, the reach, the hand closing, the grasp test) and the
part of it inside the backend's step (the engine's and the backend's per-step work); per stage, the time spent learning and writing the run's
files. With ``--build-dir`` it also runs that build's ``bench_touch`` (steps per second with no
pads, live pads and sleeping pads, and the touch readout's share of a pad step) and
``bench_physics --paired-only --paired-pads`` (steps per second through graspling and directly on the
engine). With ``--profile`` it samples the short runs with Linux perf and splits each kind of
trial into the engine's step, engine code called outside it and graspling's own code
(perf_split). It builds nothing.
"""

from __future__ import annotations

import argparse
import csv
import datetime
import io
import json
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any, Callable

from . import _graspling as g
from . import perf_split
from ._util import atomic_write
from .study import StudyError, load_study_config, parse_backends

# (trials.csv stage, phases) -> the kind of trial the bench reports.
KINDS = [
    ("stage 1 training", "1", ("train",)),
    ("stage 1 evaluation", "1", ("curve", "eval")),
    ("stage 2 training", "2", ("train",)),
    ("grid", "2", ("eval", "eval_noperturb")),
]
PHASES = ("build", "reach", "close", "test")
CSV_FIELDS = [
    "backend",
    "kind",
    "trials",
    "wall_ms",
    "build_ms",
    "reach_ms",
    "close_ms",
    "test_ms",
    "engine_pct",
    "steps",
    "steps_per_s",
    "real_time_factor",
    # From --profile's sampling profile (empty without it): shares of the kind's samples.
    "profile_samples",
    "engine_step_pct",
    "engine_outside_step_pct",
    "graspling_pct",
]
PROFILE_FIELDS = {
    "engine_step_pct": "engine step",
    "engine_outside_step_pct": "engine outside the step",
    "graspling_pct": "graspling",
}


def short_run_overrides(stage1_trials: int, stage2_trials: int, grid: str) -> list[str]:
    """The --set overrides of the bench's short run, before the user's own."""
    return [
        "threads=1",
        f"stage1.trials={stage1_trials}",
        f"stage1.curve_interval={max(stage1_trials // 2, 1)}",
        "stage1.curve_targets=10",
        "stage1.eval_targets=20",
        f"stage2.trials={stage2_trials}",
        f"stage2.reach_phase={stage2_trials // 2}",
        f"stage2.curve_interval={max(stage2_trials // 2, 1)}",
        f"stage2.grid=[{grid}]",
    ]


def trial_kinds(rows: list[dict[str, str]], dt: float) -> list[dict[str, Any]]:
    """Per kind of trial, its count, mean wall time per trial by phase (ms), the engine's share
    of it, steps per trial, steps per wall second and the real-time factor."""
    out = []
    for kind, stage, phases in KINDS:
        sel = [r for r in rows if r["stage"] == stage and r["phase"] in phases]
        if not sel:
            continue
        n = len(sel)
        wall = sum(float(r["wall_s"]) for r in sel)
        engine = sum(float(r["engine_s"]) for r in sel)
        steps = sum(int(r["steps"]) for r in sel)
        d: dict[str, Any] = {"kind": kind, "trials": n, "wall_ms": 1e3 * wall / n}
        for p in PHASES:
            d[f"{p}_ms"] = 1e3 * sum(float(r[f"{p}_s"]) for r in sel) / n
        d["engine_pct"] = 100 * engine / wall if wall > 0 else 0.0
        d["steps"] = steps / n
        d["steps_per_s"] = steps / wall if wall > 0 else 0.0
        d["real_time_factor"] = steps * dt / wall if wall > 0 else 0.0
        out.append(d)
    return out


def stage_split(rows: list[dict[str, str]], timing: dict[str, Any]) -> list[dict[str, Any]]:
    """Per stage: its wall time, its trials', its learning, and the rest (I/O is the run's)."""
    out = []
    for stage in ("1", "2"):
        wall = timing.get(f"stage{stage}_wall_s")
        if wall is None:
            continue
        trials = sum(float(r["wall_s"]) for r in rows if r["stage"] == stage)
        learning = timing.get(f"stage{stage}_learning_s", 0.0)
        out.append(
            {
                "stage": int(stage),
                "wall_s": wall,
                "trials_s": trials,
                "learning_s": learning,
                "rest_s": wall - trials - learning,
            }
        )
    return out


def run_short(
    backend: str, config_json: str, work: Path, profile: bool = False
) -> tuple[list[dict[str, str]], dict[str, Any], dict[str, Any] | None]:
    """Runs the short experiment in a child process; its trials.csv rows, report.json and, with
    ``profile``, perf_split.split_trials of a sampling profile of it."""
    cfg_path = work / f"{backend}-config.json"
    cfg_path.write_text(config_json)
    out = work / backend
    cmd = [
        sys.executable,
        "-m",
        "graspling",
        "experiment",
        "--backend",
        backend,
        "--config",
        str(cfg_path),
        "--out",
        str(out),
        "--quiet",
    ]
    split = None
    if profile:
        try:
            split = perf_split.split_trials(
                perf_split.profile_command(cmd, work / f"{backend}.perf.data")
            )
        except RuntimeError as e:
            raise StudyError(str(e)) from None
        (work / f"{backend}.perf.data").unlink(missing_ok=True)
    else:
        p = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if p.returncode != 0:
            raise StudyError(f"{' '.join(cmd)} exited {p.returncode}: {p.stderr.strip()[-2000:]}")
    rows = list(csv.DictReader(io.StringIO((out / "trials.csv").read_text())))
    return rows, json.loads((out / "report.json").read_text()), split


def with_profile(kinds: list[dict[str, Any]], split: dict[str, Any] | None) -> list[dict[str, Any]]:
    """trial_kinds rows with the profile's shares per kind (None where there is no profile)."""
    by_kind = {k["kind"]: k for k in (split or {}).get("kinds", [])}
    for k in kinds:
        p = by_kind.get(k["kind"])
        k["profile_samples"] = p["samples"] if p else None
        for field, part in PROFILE_FIELDS.items():
            k[field] = p[part] if p else None
    return kinds


def benchmark_program(build_dir: Path, name: str) -> Path:
    """The benchmark program ``name`` of a CMake build tree; StudyError naming it if absent."""
    exe = build_dir / "benchmarks" / name
    if not exe.exists():
        raise StudyError(
            f"--build-dir {build_dir}: no benchmarks/{name} there "
            "(configure with -DGRASPLING_BUILD_BENCHMARKS=ON and build)"
        )
    return exe


def run_benchmark(build_dir: Path, name: str, *args: str) -> str:
    """What a build tree's benchmark program prints; StudyError when it fails."""
    exe = benchmark_program(build_dir, name)
    p = subprocess.run([str(exe), *args], capture_output=True, text=True)
    if p.returncode != 0:
        raise StudyError(
            f"{exe} {' '.join(args)} exited {p.returncode}: {p.stderr.strip()[-2000:]}"
        )
    return p.stdout


def paired_physics(build_dir: Path) -> str:
    """bench_physics --paired-only --paired-pads of a CMake build tree, as it prints it: the
    hand/arm without pads and with live pads, through graspling and on the raw engine."""
    return run_benchmark(build_dir, "bench_physics", "--paired-only", "--paired-pads").strip()


PAD_VARIANTS = ("no_pads", "pads_live", "pads_sleeping")


def pad_table(report: dict[str, Any]) -> list[dict[str, Any]]:
    """From ``bench_touch --benchmark_format=json``: per backend and workload (the reach with
    nothing near the pads, the grasp closing on the cylinder), steps per second with no pads,
    live pads and sleeping pads; and one touch readout's time with the hand closed on the
    cylinder, alone and as a share of a live-pad grasp step."""
    rows: dict[tuple[str, str], dict[str, Any]] = {}
    readout: dict[str, float] = {}
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
    for b in report.get("benchmarks", []):
        if b.get("run_type", "iteration") != "iteration":
            continue
        parts = b["name"].split("/")
        if parts[0] in ("Reach", "Grasp") and b.get("label") in PAD_VARIANTS:
            row = rows.setdefault(
                (parts[1], parts[0].lower()), {"backend": parts[1], "workload": parts[0].lower()}
            )
            row[b["label"]] = float(b["items_per_second"])
        elif parts[0] == "TouchReadout":
            readout[parts[1]] = float(b["real_time"]) * scale[b.get("time_unit", "ns")]
    out = []
    for (backend, workload), row in sorted(rows.items()):
        t = readout.get(backend)
        row["readout_us"] = 1e6 * t if t is not None else None
        live = row.get("pads_live")
        row["readout_share_pct"] = (
            100 * t * live if t is not None and live and workload == "grasp" else None
        )
        out.append(row)
    return out


def pad_steps(build_dir: Path) -> list[dict[str, Any]]:
    """bench_touch of a CMake build tree, as pad_table rows."""
    return pad_table(json.loads(run_benchmark(build_dir, "bench_touch", "--benchmark_format=json")))


def markdown(result: dict[str, Any]) -> str:
    lines = [
        f"# graspling bench, {result['date']}",
        "",
        f"`{result['command']}`",
        "",
        f"graspling {result['version']}; a short experiment per backend on one thread "
        f"(the defaults with: {', '.join(result['overrides'])}).",
        "",
        "Per trial (ms of wall clock) by phase, and the engine's share:",
        "",
        "| backend | kind | trials | wall ms | build | reach | close | test | engine % | steps | steps/s | real-time factor |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for b in result["backends"]:
        for k in b["kinds"]:
            lines.append(
                f"| {b['backend']} | {k['kind']} | {k['trials']} | {k['wall_ms']:.0f} | {k['build_ms']:.0f} | "
                f"{k['reach_ms']:.0f} | {k['close_ms']:.0f} | {k['test_ms']:.0f} | {k['engine_pct']:.1f} | "
                f"{k['steps']:.0f} | {k['steps_per_s']:.0f} | {k['real_time_factor']:.2f} |"
            )
    if any(k.get("profile_samples") for b in result["backends"] for k in b["kinds"]):
        lines += [
            "",
            "Whose code each kind of trial runs, from a sampling profile of the same run (`--profile`: "
            "perf at 250 Hz, which slows the run, so the wall times above include its cost): the engine's "
            "step, engine code called outside it (building the world, carrying sleeping pads), and "
            "graspling's own code, the overhead over the engine:",
            "",
            "| backend | kind | samples | engine step % | engine outside the step % | graspling % |",
            "|---|---|---|---|---|---|",
        ]
        for b in result["backends"]:
            for k in b["kinds"]:
                if k.get("profile_samples"):
                    lines.append(
                        f"| {b['backend']} | {k['kind']} | {k['profile_samples']} | "
                        f"{k['engine_step_pct']:.1f} | {k['engine_outside_step_pct']:.1f} | "
                        f"{k['graspling_pct']:.1f} |"
                    )
    lines += [
        "",
        "Per stage (s): its trials, learning from them, and the rest (bookkeeping, "
        "evaluation set-up); the run's file writing is `io`:",
        "",
        "| backend | stage | wall | trials | learning | rest | io (run) |",
        "|---|---|---|---|---|---|---|",
    ]
    for b in result["backends"]:
        for s in b["stages"]:
            lines.append(
                f"| {b['backend']} | {s['stage']} | {s['wall_s']:.1f} | {s['trials_s']:.1f} | "
                f"{s['learning_s']:.3f} | {s['rest_s']:.2f} | {b['io_s']:.3f} |"
            )
    if result.get("pads"):
        lines += [
            "",
            "`bench_touch` (steps per wall second of the hand/arm: the reach with nothing near "
            "the pads, the grasp closing on the cylinder; one touch readout with the hand closed):",
            "",
            "| backend | workload | no pads | live pads | sleeping pads | touch readout µs | "
            "readout % of a live-pad step |",
            "|---|---|---|---|---|---|---|",
        ]
        fmt: Callable[[float | None, str], str] = lambda v, f: "—" if v is None else format(v, f)
        for r in result["pads"]:
            lines.append(
                f"| {r['backend']} | {r['workload']} | {fmt(r.get('no_pads'), '.0f')} | "
                f"{fmt(r.get('pads_live'), '.0f')} | {fmt(r.get('pads_sleeping'), '.0f')} | "
                f"{fmt(r['readout_us'], '.1f')} | {fmt(r['readout_share_pct'], '.1f')} |"
            )
    if result.get("physics"):
        lines += [
            "",
            "`bench_physics --paired-only --paired-pads` (the hand/arm without pads and with "
            "live pads, through graspling and directly on the engine):",
            "",
            "```",
            result["physics"],
            "```",
        ]
    return "\n".join(lines) + "\n"


def write_csv(result: dict[str, Any], path: Path) -> None:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=CSV_FIELDS, lineterminator="\n")
    w.writeheader()
    for b in result["backends"]:
        for k in b["kinds"]:
            w.writerow(
                {"backend": b["backend"], **{f: k.get(f) for f in CSV_FIELDS if f != "backend"}}
            )
    atomic_write(path, buf.getvalue())


def _cmd_bench(args: argparse.Namespace) -> int:
    if args.stage1_trials < 1 or args.stage2_trials < 2:
        raise StudyError("--stage1-trials must be >= 1 and --stage2-trials >= 2")
    backends = (
        parse_backends(args.backends) if args.backends else list(g.physics.available_backends())
    )
    overrides = short_run_overrides(args.stage1_trials, args.stage2_trials, args.grid)
    cfg = load_study_config(args.config, overrides + list(args.set))  # refused before anything runs
    build_dir = Path(args.build_dir) if args.build_dir else None
    if args.profile and not perf_split.have_perf():
        raise StudyError(perf_split.NO_PERF)
    if build_dir is not None:
        for name in ("bench_physics", "bench_touch"):
            benchmark_program(build_dir, name)  # names what is missing, before anything runs
    dt = cfg.stage1.trial.world.time_step
    now = datetime.datetime.now()
    result: dict[str, Any] = {
        "date": now.strftime("%Y-%m-%d %H:%M"),
        "version": g.VERSION,
        "command": " ".join(["graspling", "bench", *getattr(args, "argv", [])[1:]]),
        "overrides": overrides + list(args.set),
        "backends": [],
    }
    with tempfile.TemporaryDirectory(prefix="graspling-bench-") as tmp:
        for backend in backends:
            if not args.quiet:
                print(f"bench: {backend}: a short experiment ...", file=sys.stderr, flush=True)
            rows, rep, split = run_short(backend, cfg.to_json(), Path(tmp), args.profile)
            timing = rep.get("timing", {})
            result["backends"].append(
                {
                    "backend": backend,
                    "kinds": with_profile(trial_kinds(rows, dt), split),
                    "stages": stage_split(rows, timing),
                    "io_s": timing.get("io_s", 0.0),
                    "wall_s": timing.get("wall_s"),
                }
            )
    if build_dir is not None:
        if not args.quiet:
            print("bench: bench_touch and bench_physics ...", file=sys.stderr, flush=True)
        result["pads"] = pad_steps(build_dir)
        result["physics"] = paired_physics(build_dir)
    text = markdown(result)
    if args.out:
        out = Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        stem = out / f"bench-{now.strftime('%Y-%m-%d-%H%M')}"
        atomic_write(stem.with_suffix(".md"), text)
        write_csv(result, stem.with_suffix(".csv"))
        if not args.quiet:
            print(f"bench: wrote {stem}.md and .csv", file=sys.stderr)
    print(json.dumps(result, indent=2) if args.json else text, end="" if not args.json else "\n")
    return 0


def add_parser(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    p = sub.add_parser(
        "bench",
        help="where an experiment's time goes: per trial and phase, engine against "
        "graspling, learning and I/O, per backend",
    )
    p.add_argument(
        "--backends", default=None, help="comma-separated backends (default: all of this build)"
    )
    p.add_argument(
        "--config",
        default=None,
        help="an experiment config file to start from (default: the defaults)",
    )
    p.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="PATH=VALUE",
        help="a config override by dotted path, after the bench's own (repeatable)",
    )
    p.add_argument(
        "--stage1-trials", type=int, default=60, help="Stage 1 training trials of the short run"
    )
    p.add_argument(
        "--stage2-trials",
        type=int,
        default=40,
        help="Stage 2 training trials (half of them the reach part)",
    )
    p.add_argument(
        "--grid",
        default="3,1,3",
        help="Stage 2's evaluation grid of the short run (yaw,pitch,elbow)",
    )
    p.add_argument(
        "--build-dir",
        default=None,
        help="a CMake build tree with benchmarks: also run its bench_touch and bench_physics --paired-only --paired-pads",
    )
    p.add_argument(
        "--out",
        default="benchmarks/results",
        help="folder for the dated .md and .csv ('' for none)",
    )
    p.add_argument(
        "--profile",
        action="store_true",
        help="also sample the short runs with Linux perf and split each kind of trial into the engine's "
        "step, engine code outside it and graspling's own code",
    )
    p.add_argument("--json", action="store_true", help="print the result as JSON")
    p.add_argument("--quiet", action="store_true")
    p.set_defaults(func=_cmd_bench)
