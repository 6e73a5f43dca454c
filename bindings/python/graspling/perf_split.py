"""Whose code a trial's time is in, from a sampling profile (``graspling bench --profile``).

A trial's wall time splits three ways, and only the last is graspling's overhead over the
engine (docs/benchmarks.md, "Whose time"):

- **engine step**: inside ``World::step`` (the engine's step and the backend's per-step work);
- **engine outside the step**: engine code that graspling calls between steps or while building
  a world (Bullet's ``setCenterOfMassTransform`` when a sleeping pad is carried, its shape and
  body construction, ODE's ``dBodySetPosition``...), which a program driving the engine
  directly would run as well;
- **graspling**: graspling's own code in the trial (the controller, the pads' update, the touch
  readout, the hand–target gap, the backends' conversions).

`split_trials` reads ``perf script`` output (``-F comm,ip,sym,dso`` with call graphs) and sorts
every sample taken inside a trial by the trial's kind and these three parts. Samples outside
trials (learning, bookkeeping, writing files, Python) are counted apart.
"""

from __future__ import annotations

import collections
import re
import shutil
import subprocess
from collections.abc import Iterator
from pathlib import Path
from typing import Any

# (kind, the frame that says a sample is in such a trial): the innermost match decides.
KINDS = [
    ("stage 1 training", re.compile(r"experiment::Stage1::attempt\b")),
    ("stage 1 evaluation", re.compile(r"experiment::Stage1::evaluate\b")),
    ("stage 2 training", re.compile(r"experiment::Stage2::attempt\b")),
    ("grid", re.compile(r"experiment::Stage2::evaluate\b")),
]
PARTS = ("engine step", "engine outside the step", "graspling")
TRIAL = re.compile(r"experiment::run_(grasp_)?trial\b")
STEP = re.compile(r"physics::World::step\b")
ENGINE_DSO = re.compile(r"libBullet|libLinearMath|libode")
# Engine code inlined into graspling's libraries (Bullet's header math, ODE's API names).
ENGINE_SYMBOL = re.compile(r"^(bt[A-Z]|d[A-Z][a-z]|operator[*+-]\(btVector3)")
GRASPLING_DSO = re.compile(r"graspling|example_")
FRAME = re.compile(r"\s*[0-9a-f]+ (.*?)(\+0x[0-9a-f]+)? \((.*)\)$")


def samples(script_output: str) -> Iterator[list[tuple[str, str]]]:
    """Each sample of ``perf script`` text as its frames, leaf first: (function, library file)."""
    block: list[str] = []
    for line in [*script_output.splitlines(), ""]:
        if line.strip():
            block.append(line)
            continue
        if block:
            yield [
                (m.group(1), m.group(3).rsplit("/", 1)[-1])
                for line in block[1:]
                if (m := FRAME.match(line))
            ]
            block = []


def part_of(frames: list[tuple[str, str]]) -> str:
    """Which of PARTS a sample inside a trial belongs to. The first frame from the leaf that is
    in an engine library (or is engine code inlined) or in graspling's decides; C library and
    libm frames count for their caller."""
    if any(STEP.search(f) for f, _ in frames):
        return "engine step"
    for function, dso in frames:
        if ENGINE_DSO.search(dso) or ENGINE_SYMBOL.search(function):
            return "engine outside the step"
        if GRASPLING_DSO.search(dso) or (dso == "inlined" and "graspling::" in function):
            return "graspling"
    return "graspling"  # reached only through graspling's trial frames


def split_trials(script_output: str) -> dict[str, Any]:
    """Per trial kind, its samples and each part's share (%); and the samples outside trials."""
    counts: dict[str, collections.Counter[str]] = {kind: collections.Counter() for kind, _ in KINDS}
    total = outside = 0
    for frames in samples(script_output):
        total += 1
        if not any(TRIAL.search(f) for f, _ in frames):
            outside += 1
            continue
        kind = next((k for f, _ in frames for k, pat in KINDS if pat.search(f)), None)
        if kind is None:
            outside += 1
            continue
        counts[kind][part_of(frames)] += 1
    kinds: list[dict[str, Any]] = []
    for kind, _ in KINDS:
        n = sum(counts[kind].values())
        if n:
            kinds.append(
                {"kind": kind, "samples": n, **{p: 100 * counts[kind][p] / n for p in PARTS}}
            )
    return {"samples": total, "outside_trials": outside, "kinds": kinds}


NO_PERF = "--profile needs Linux perf on PATH (Debian: apt-get install linux-perf)"


def have_perf() -> bool:
    return shutil.which("perf") is not None


def record(cmd: list[str], data: Path, frequency: int = 250) -> tuple[str, str]:
    """Runs ``cmd`` under ``perf record --call-graph dwarf``; returns ``perf script``'s text
    (its samples, for ``samples``) and what ``cmd`` printed. RuntimeError naming the problem
    when perf is missing or fails."""
    if not have_perf():
        raise RuntimeError(NO_PERF)
    rec = subprocess.run(
        [
            "perf",
            "record",
            "-q",
            "-F",
            str(frequency),
            "--call-graph",
            "dwarf,16384",
            "-o",
            str(data),
            "--",
            *cmd,
        ],
        capture_output=True,
        text=True,
    )
    if rec.returncode != 0:
        raise RuntimeError(
            f"perf record {' '.join(cmd)} exited {rec.returncode}: {rec.stderr.strip()[-2000:]}"
        )
    script = subprocess.run(
        ["perf", "script", "-F", "comm,ip,sym,dso", "-i", str(data)], capture_output=True, text=True
    )
    if script.returncode != 0:
        raise RuntimeError(
            f"perf script exited {script.returncode}: {script.stderr.strip()[-2000:]}"
        )
    return script.stdout, rec.stdout


def profile_command(cmd: list[str], data: Path, frequency: int = 250) -> str:
    """``record``'s samples alone: ``perf script``'s text for ``cmd``."""
    return record(cmd, data, frequency)[0]
