#!/usr/bin/env python3
"""Where an engine's step goes: a sampling profile of the hand/arm with live pads, by part.

Runs `bench_touch`'s grasp workload (reach, the cylinder presented, 1.5 s of closing on it,
every pad awake: docs/benchmarks.md) under `perf record --call-graph dwarf`, and sorts every
sample taken inside `World::step` into the part of the engine's step its call stack is in:
the constraint solver's iterations, the per-step setup of the joint and spring rows, the
contacts' setup, collision detection, integration, and the backend's own code around the
engine. It prints a markdown table per backend.

    python3 benchmarks/step_profile.py --build-dir build/cmake [--backends bullet,ode]
        [--variant live|sleeping|none] [--frequency 400] [--keep DIR]

Needs Linux `perf` and the installed graspling package. The shares are of the samples, so they do not depend on how busy the
machine is; the wall times `bench_touch` prints do.
"""

from __future__ import annotations

import argparse
import collections
import re
import sys
import tempfile
from pathlib import Path

from graspling import perf_split

VARIANTS = {"none": 0, "live": 1, "sleeping": 2}

# Per backend, (part, regular expression on a frame's function name). A sample goes to the
# first rule that matches any frame of its call stack, so the narrower parts come first.
RULES = {
    "bullet": [
        ("solver iterations (all rows)", r"solveGroupCacheFriendlyIterations"),
        ("row setup: pad springs (6-DOF spring constraints)", r"btGeneric6DofSpring2Constraint"),
        ("row setup: hinges", r"btHingeConstraint"),
        ("row setup: other joint work", r"convertJoint"),
        (
            "row setup: contacts and friction",
            r"convertContact|setupContactConstraint|setupFrictionConstraint|addFrictionConstraint",
        ),
        ("solver: other (bodies, write-back)", r"solveGroup|solveConstraints"),
        ("collision: narrow phase", r"dispatchAllCollisionPairs"),
        (
            "collision: broad phase and bounding boxes",
            r"calculateOverlappingPairs|updateAabbs|btDbvt",
        ),
        (
            "integration and islands",
            r"integrateTransforms|predictUnconstraintMotion|calculateSimulationIslands|"
            r"updateActivationState|saveKinematicState|createPredictiveContacts",
        ),
        ("backend code around the engine", r"graspling::bullet"),
    ],
    "ode": [
        ("collision", r"dSpaceCollide|dCollide|collide|near_callback|nearCallback"),
        ("row setup: joint and spring rows (getInfo)", r"getInfo1|getInfo2"),
        ("solver: Jacobians and inverse masses", r"compute_invM_JT|multiplyAdd_J|multiply_J"),
        ("solver: per-step memory", r"dxReallocateWorldProcessContext|malloc|free"),
        ("backend: spring rows refreshed each step", r"update_springs"),
        (
            "solver iterations and the rest of QuickStep",
            r"dWorldQuickStep|dxQuickStep|dxStepIsland|dxProcessIslands|QuickStep",
        ),
        ("backend code around the engine", r"graspling::ode"),
    ],
}


def samples(script_output: str):
    """Each sample's function names, leaf first (graspling.perf_split parses perf's text)."""
    for frames in perf_split.samples(script_output):
        yield [name for name, _ in frames]


def profile(bench: Path, backend: str, variant: str, frequency: int, keep: Path | None) -> str:
    out_dir = keep or Path(tempfile.mkdtemp(prefix="graspling-step-profile-"))
    out_dir.mkdir(parents=True, exist_ok=True)
    data = out_dir / f"{backend}-{variant}.perf.data"
    bench_filter = f"Grasp/{backend}/{VARIANTS[variant]}/"
    try:
        script, printed = perf_split.record(
            [str(bench), f"--benchmark_filter={bench_filter}"], data, frequency
        )
    except RuntimeError as e:
        raise SystemExit(f"step_profile: {e}") from None
    bench_line = next((line for line in printed.splitlines() if line.startswith("Grasp/")), "")
    counts: collections.Counter[str] = collections.Counter()
    total = in_step = 0
    for names in samples(script):
        total += 1
        if not any("World::step" in n for n in names):
            continue
        in_step += 1
        part = next(
            (p for p, pat in RULES[backend] if any(re.search(pat, n) for n in names)),
            "engine: other",
        )
        counts[part] += 1
    if in_step == 0:
        raise SystemExit(f"step_profile: no samples inside World::step for {backend}")
    lines = [
        f"### {backend}, pads {variant}",
        "",
        f"`{bench_line.split()[0] if bench_line else bench_filter}`: {total} samples, "
        f"{100 * in_step / total:.1f} % of them inside `World::step`.",
        "",
        "| part of the step | share of the step's samples |",
        "|---|---|",
    ]
    for part, n in counts.most_common():
        lines.append(f"| {part} | {100 * n / in_step:.1f} % |")
    if bench_line:
        lines += ["", f"bench_touch: `{' '.join(bench_line.split())}`"]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build-dir", default="build/cmake", type=Path)
    ap.add_argument("--backends", default="bullet,ode")
    ap.add_argument("--variant", default="live", choices=sorted(VARIANTS))
    ap.add_argument("--frequency", default=400, type=int, help="samples per second")
    ap.add_argument("--keep", type=Path, help="keep perf's data files in this folder")
    a = ap.parse_args(argv)
    bench = a.build_dir / "benchmarks" / "bench_touch"
    if not bench.exists():
        print(f"step_profile: {bench} not found: build the benchmarks first", file=sys.stderr)
        return 2
    backends = [b for b in a.backends.split(",") if b]
    unknown = [b for b in backends if b not in RULES]
    if unknown:
        print(
            f"step_profile: no rules for backend(s) {', '.join(unknown)}; "
            f"known: {', '.join(RULES)}",
            file=sys.stderr,
        )
        return 2
    for b in backends:
        print(profile(bench, b, a.variant, a.frequency, a.keep))
    return 0


if __name__ == "__main__":
    sys.exit(main())
