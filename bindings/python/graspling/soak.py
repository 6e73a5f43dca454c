"""``graspling study soak``: many Stage 2 grasp trials with random targets, goals (near the
target, anywhere in range, at the joint stops), perturbations and fast reaches, counting how
each ended, every blow-up the trials detected (with the trial seed that reruns it), every
result the audit refuses (an undetected blow-up: there should be none), and the process's
memory over the run:

    graspling study soak --backends bullet,ode --trials 10000
    graspling study soak --backends ode --trials 2000 --fast 0.5 --set stage2.trial.close_time=0.5
    graspling study soak --backends bullet --rerun 1234567890123   # one trial, by its seed

The trials use the experiment config's trial setup (``--config``, ``--set``) on each backend;
results go to ``--out`` (default ``studies/soak``): ``soak-<backend>-seed<S>.json`` and
``summary.md``. A finished soak is cached there, keyed on its arguments and the build.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Any, Callable

from . import _graspling as g
from . import study as st
from ._util import atomic_write, folder_lock


def _soak_config(job: dict[str, Any]) -> g.experiment.SoakConfig:
    c = g.experiment.SoakConfig()
    c.trials, c.seed, c.threads = job["trials"], job["seed"], job["threads"]
    c.fast_probability, c.stop_probability = job["fast"], job["stops"]
    c.wild_goal_probability, c.memory_interval = job["wild"], job["interval"]
    return c


def _soak_job(job: dict[str, Any]) -> dict[str, Any]:
    """One backend's soak, in its own process."""
    cfg = g.experiment.ExperimentConfig.from_json(job["config"], "study")
    backend = job["backend"]
    stage1 = g.experiment.Stage1(cfg.resolved_stage1(), backend)
    t0 = time.perf_counter()

    def progress(r: g.experiment.SoakResult) -> None:
        mib = r.memory[-1][1]
        print(
            f"  {backend}: {r.trials} trials, {len(r.detected)} blow-ups detected, "
            f"{len(r.undetected)} undetected, {mib:.0f} MiB, {r.wall_time:.0f} s",
            file=sys.stderr,
            flush=True,
        )

    r = g.experiment.run_soak(stage1, cfg.resolved_stage2(), _soak_config(job), progress)
    failure: Callable[[g.experiment.SoakFailure], dict[str, Any]] = lambda f: {
        "trial": f.trial,
        "trial_seed": f.trial_seed,
        "cause": f.cause,
        "fast": f.fast,
        "goal": [float(x) for x in f.goal],
        "perturbation": [float(x) for x in f.perturbation],
    }
    memory = [[n, mib] for n, mib in r.memory]
    after_first = [mib for n, mib in memory if n >= job["interval"]]
    return {
        "kind": "soak",
        "backend": backend,
        "seed": job["seed"],
        "trials": r.trials,
        "outcomes": dict(r.outcomes),
        "failure_causes": dict(r.failure_causes),
        "detected": [failure(f) for f in r.detected],
        "undetected": [failure(f) for f in r.undetected],
        "fast_trials": r.fast_trials,
        "stop_goals": r.stop_goals,
        "wild_goals": r.wild_goals,
        "grasp_tests": r.grasp_tests,
        "sim_steps": r.sim_steps,
        "memory_mib": memory,
        # From the first block's end on (the first block loads the engine and warms the caches).
        "memory_growth_mib": (after_first[-1] - after_first[0]) if len(after_first) > 1 else 0.0,
        "wall_s": time.perf_counter() - t0,
        "build": st.build_key(),
    }


def soak_summary(results: list[dict[str, Any]], command: str) -> str:
    outcomes = sorted({k for r in results for k in r["outcomes"]})
    lines = [
        "# Soak",
        "",
        f"`{command}`",
        "",
        "| backend | seed | trials | "
        + " | ".join(outcomes)
        + " | blow-ups detected | undetected | fast | goals at a stop | anywhere | grasp tests | "
        "memory (MiB, after the first block → end) | wall s |",
        "|---|---|---|" + "---|" * len(outcomes) + "---|---|---|---|---|---|---|---|",
    ]
    for r in results:
        mem = [m for n, m in r["memory_mib"] if n >= min(r["trials"], r["memory_mib"][1][0])] or [
            0.0
        ]
        causes = ", ".join(f"{k} {v}" for k, v in sorted(r["failure_causes"].items())) or "none"
        lines.append(
            f"| {r['backend']} | {r['seed']} | {r['trials']} | "
            + " | ".join(str(r["outcomes"].get(k, 0)) for k in outcomes)
            + f" | {len(r['detected'])} ({causes}) | {len(r['undetected'])} | {r['fast_trials']} | "
            f"{r['stop_goals']} | {r['wild_goals']} | {r['grasp_tests']} | "
            f"{mem[0]:.0f} → {mem[-1]:.0f} | {r['wall_s']:.0f} |"
        )
    for r in results:
        for f in r["detected"][:20] + r["undetected"]:
            kind = "undetected" if f in r["undetected"] else "detected"
            lines.append(
                f"- {r['backend']} trial {f['trial']} (seed {f['trial_seed']}, {kind}): {f['cause']}"
            )
    lines.append("")
    return "\n".join(lines)


def _cmd_soak(args: argparse.Namespace) -> int:
    cfg = st.load_study_config(args.config, args.set)
    backends = st.parse_backends(args.backends)
    seeds = st.parse_seeds(args.seeds)
    ray = st.ray_options(args, 1)
    probe = g.experiment.SoakConfig()
    probe.trials, probe.threads, probe.memory_interval = args.trials, args.threads, args.interval
    probe.fast_probability, probe.stop_probability, probe.wild_goal_probability = (
        args.fast,
        args.stops,
        args.wild,
    )
    try:
        probe.validate()  # before anything runs
    except g.ConfigError as e:
        field = str(e).split(":", 1)[0].rsplit(".", 1)[-1]
        raise st.StudyError(f"--{field}: {e}") from None
    if args.rerun is not None:
        for backend in backends:
            probe.seed = seeds[0]
            d = g.experiment.soak_trial(
                g.experiment.Stage1(cfg.resolved_stage1(), backend),
                cfg.resolved_stage2(),
                probe,
                args.rerun,
            )
            print(
                json.dumps(
                    {
                        "backend": backend,
                        "trial_seed": args.rerun,
                        **{
                            k: (list(map(float, v)) if k in ("goal", "perturbation") else v)
                            for k, v in d.items()
                        },
                    }
                )
            )
        return 0
    out = Path(args.out or "studies/soak")
    with folder_lock(out, "study"):
        build = st.build_key()
        jobs = []
        for backend, seed, text in st.runs(cfg, backends, seeds):
            job = {
                "config": text,
                "backend": backend,
                "seed": seed,
                "trials": args.trials,
                "threads": args.threads,
                "fast": args.fast,
                "stops": args.stops,
                "wild": args.wild,
                "interval": args.interval,
                "file": f"soak-{backend}-seed{seed}.json",
                "overrides": list(args.set),
            }
            job["key"] = st.cache_key(
                text, backend, json.dumps({k: v for k, v in job.items() if k != "config"}), build
            )
            jobs.append(job)
        results = st._run_jobs(jobs, out, _soak_job, 1, ray)  # each soak uses --threads cores
        command = "graspling study soak " + " ".join(
            sys.argv[3:] if sys.argv[1:3] == ["study", "soak"] else []
        )
        summary = soak_summary(results, command.strip())
        atomic_write(out / "summary.md", summary)
    print(json.dumps(results, indent=2) if args.json else summary)
    return 1 if any(r["undetected"] for r in results) else 0


def add_parser(
    kinds: argparse._SubParsersAction[argparse.ArgumentParser],
    common: Callable[[argparse.ArgumentParser, str], None],
) -> None:
    s = kinds.add_parser(
        "soak",
        help="many random grasp trials: blow-ups detected and undetected, memory",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    common(s, "studies/soak")
    d = g.experiment.SoakConfig()
    s.add_argument(
        "--trials", type=int, default=d.trials, help="per backend and seed (default: %(default)s)"
    )
    s.add_argument(
        "--threads", type=int, default=d.threads, help="trials at once (default: %(default)s)"
    )
    s.add_argument(
        "--fast",
        type=float,
        default=d.fast_probability,
        help=f"share of fast reaches ({d.fast_reach_time} s goal ramp; default: %(default)s)",
    )
    s.add_argument(
        "--stops",
        type=float,
        default=d.stop_probability,
        help="per arm DOF, the chance its goal is at a joint stop (default: %(default)s)",
    )
    s.add_argument(
        "--wild",
        type=float,
        default=d.wild_goal_probability,
        help="share of goals drawn anywhere in the joints' ranges (default: %(default)s)",
    )
    s.add_argument(
        "--interval",
        type=int,
        default=d.memory_interval,
        help="trials between memory samples and progress lines (default: %(default)s)",
    )
    s.add_argument(
        "--rerun",
        type=int,
        default=None,
        metavar="TRIAL_SEED",
        help="rerun one trial by the seed a summary gives, print it as JSON, and stop",
    )
    s.set_defaults(func=_cmd_soak)
