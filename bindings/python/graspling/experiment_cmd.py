"""``graspling experiment`` and ``graspling compare``: the paper's whole experiment (§5–§6).

``experiment`` runs Stage 1 (reach-to-touch) and Stage 2 (reach-to-grasp) with the C++ runner
(``_graspling.run_experiment``), which writes report.json, trials.csv, config.json and
checkpoint.bin into the output folder; then this command draws the paper's figures (Fig. 4a,
4b, 5a, 5b) and writes report.md from report.json (``graspling.report``), and prints the
headline numbers. The config is loaded and validated (with every check the stages' components
make) before the output folder is touched, so a bad file costs nothing and writes nothing. A
run holds an exclusive lock on its folder (``.graspling.lock``) while it runs: a second run
into the same folder is refused at once. An interrupted run continues with ``--resume``.

``compare`` prints a markdown table of the headline numbers over several run folders, mean ±
SD per backend (e.g. ``graspling compare runs/*``). docs/experiment_report.md describes every
file and key.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path
from typing import Any, Callable

from . import _graspling as g
from . import report as rep
from ._util import LockedError, folder_lock, nonempty

# The errors a user can cause (a bad config, an output folder holding another run, a missing
# checkpoint, an unknown backend): reported in one line, exit code 2. OutputError is looked up
# by name so this module also loads against a build that predates it.
USER_ERRORS = tuple(
    getattr(g, n)
    for n in ("ConfigError", "OutputError", "BackendError", "UnsupportedError")
    if hasattr(g, n)
)


MAX_SEED = 2**64 - 1  # ExperimentConfig.seed: a whole number in [0, 2^64 - 1]


def _error(message: str) -> int:
    print(f"graspling: error: {message}", file=sys.stderr)
    return 2


def load_config(args: argparse.Namespace, backend: str) -> g.experiment.ExperimentConfig:
    """The experiment config: ``--config`` (validated strictly), else with ``--resume`` the run's
    own ``config.json`` in ``--out``, else the defaults; then ``--seed``."""
    if args.config:
        cfg = g.experiment.ExperimentConfig.load(str(args.config))
    else:
        seed = args.seed if args.seed is not None else 1
        out = Path(args.out) if args.out else Path("runs") / f"{backend}-seed{seed}"
        own = out / "config.json"
        cfg = (
            g.experiment.ExperimentConfig.load(str(own))
            if args.resume and own.exists()
            else g.experiment.ExperimentConfig()
        )
    if args.seed is not None:
        if not 0 <= args.seed <= MAX_SEED:
            raise g.ConfigError(f"--seed {args.seed}: must be a whole number in [0, 2^64 - 1]")
        cfg.seed = args.seed
    return cfg


class Progress:
    """The runner's progress events as one tqdm bar per phase ("stage1", "stage1-eval", ...).

    Without a terminal (or without tqdm) it prints one line as each phase ends instead;
    ``quiet`` shows nothing."""

    def __init__(self, quiet: bool):
        self.quiet = quiet
        self.phase: str | None = None
        self.bar: Any = None  # a tqdm bar (tqdm has no types)
        self.tqdm: Callable[..., Any] | None = None
        if not quiet and sys.stderr.isatty():
            try:
                from tqdm import tqdm

                self.tqdm = tqdm
            except ImportError:
                pass

    def __call__(self, event: g.experiment.Progress) -> None:
        if self.quiet:
            return
        if event.phase != self.phase:
            self.close()
            self.phase = event.phase
            if self.tqdm is not None:
                self.bar = self.tqdm(
                    total=event.total,
                    desc=f"{event.phase:12s}",
                    unit="trial",
                    initial=event.done,
                    file=sys.stderr,
                    leave=True,
                    dynamic_ncols=True,
                )
        if self.bar is not None:
            self.bar.n = event.done
            self.bar.refresh()
        elif event.done == event.total:
            print(f"  {event.phase}: {event.done}/{event.total} trials", file=sys.stderr)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
            self.bar = None


def write_outputs(report: dict[str, Any], out_dir: Path) -> tuple[list[Path], Path]:
    """Figures (when matplotlib is there) and report.md for ``report`` into ``out_dir``."""
    try:
        figures = rep.write_figures(report, out_dir)
    except ImportError:
        print(
            "graspling: matplotlib does not import (a dependency of graspling: reinstall it); "
            "no figures",
            file=sys.stderr,
        )
        figures = []
    stills: list[tuple[str, str]] = []
    if report.get("status") == "complete":
        from .viewer.stills import write_stills

        stills = write_stills(out_dir)
    return figures, rep.write_markdown(report, out_dir, figures, stills)


def print_summary(
    report: dict[str, Any], out_dir: Path, figures: list[Path], markdown: Path
) -> None:
    """The headline numbers beside the paper's, and where the files are."""
    print(f"experiment: {rep.identity(report)}")
    width = max((len(label) for label, _, _ in rep.headline(report)), default=0)
    for label, ours, paper in rep.headline(report):
        print(
            f"  {label:{width}s}  {ours:>18s}"
            + (f"   (paper: {paper})" if paper[:1].isdigit() else "")
        )
    for name, why in rep.skipped_figures(report).items():
        print(f"  {name} not drawn: {why}")
    print(
        f"  report: {markdown}"
        + (f" (figures {', '.join(p.name for p in figures)})" if figures else "")
    )
    print(f"  data: {out_dir}/report.json, trials.csv, config.json, checkpoint.bin")
    if report.get("status") != "complete":
        print(f"  the run is not complete: continue it with --resume --out {out_dir}")


def _replaced_outputs(out_dir: Path) -> list[Path]:
    """What this command wrote beside a run's data (figures, report.md): --force removes them
    with the run, so no figure of the replaced run is left beside the new one."""
    from .viewer.stills import STILLS

    return [out_dir / n for n in (*rep.FIGURES, *(s[0] for s in STILLS), "report.md")]


def run(args: argparse.Namespace) -> int:
    backend = args.backend if args.backend is not None else g.physics.default_backend()
    if backend not in g.physics.available_backends():
        return _error(
            f"unknown backend '{backend}' (this build has: {', '.join(g.physics.available_backends())})"
        )
    if args.resume and args.force:
        return _error(
            "--resume and --force exclude each other (continue the run, or start it afresh)"
        )
    try:
        cfg = load_config(args, backend)  # before any trial and before anything is written
        cfg.validate()  # the components' own checks too, with --seed applied
    except USER_ERRORS as e:
        return _error(str(e))
    except OSError as e:
        return _error(f"{args.config}: {e.strerror or e}")
    except UnicodeError:  # a path that is not text in the file system's encoding
        return _error(f"--config {os.fsencode(args.config)!r}: not a usable file name")
    if args.print_config:
        print(cfg.to_json(), end="")
        return 0
    out_dir = Path(args.out) if args.out else Path("runs") / f"{backend}-seed{cfg.seed}"
    try:
        out_text = str(out_dir)
        out_text.encode("utf-8")
    except UnicodeError:
        return _error(f"--out {os.fsencode(out_dir)!r}: not a usable folder name (not UTF-8)")
    if args.resume and not (out_dir / "checkpoint.bin").exists():
        return _error(f"nothing to resume in {out_dir}: no checkpoint.bin")

    opts = g.experiment.RunOptions()
    opts.out_dir = out_text
    opts.resume = args.resume
    opts.force = args.force
    opts.stop_after = args.stop_after
    opts.folder_locked = True  # folder_lock below, held until the figures are written too
    progress = Progress(args.quiet)
    try:
        with folder_lock(out_dir, "run"):  # held until the figures and report.md are written
            if args.force:
                for p in _replaced_outputs(out_dir):
                    p.unlink(missing_ok=True)
            try:
                text = g.experiment.run_experiment(cfg, backend, opts, progress)
            finally:
                progress.close()
            report = json.loads(text)
            figures, markdown = write_outputs(report, out_dir)
    except LockedError as e:
        return _error(str(e))
    except USER_ERRORS as e:
        message = str(e)
        if isinstance(e, getattr(g, "OutputError", ())) and not (args.resume or args.force):
            message += " (--resume continues that run, --force replaces it)"
        return _error(message)
    except OSError as e:
        return _error(f"{out_dir}: {e.strerror or e}")
    except KeyboardInterrupt:
        print(f"\ngraspling: interrupted; continue with --resume --out {out_dir}", file=sys.stderr)
        return 130
    print_summary(report, out_dir, figures, markdown)
    return 0


def run_compare(args: argparse.Namespace) -> int:
    try:
        reports = [rep.load(p) for p in rep.find_reports(args.dirs)]
    except (OSError, ValueError, RecursionError) as e:  # ValueError: not JSON, or not UTF-8
        return _error(str(e))
    print(rep.compare(reports), end="")
    return 0


def add_parser(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    p = sub.add_parser(
        "experiment",
        help="the paper's experiment: Stage 1 and Stage 2, figures and report.md",
        description="Run Stage 1 (reach-to-touch) and Stage 2 (reach-to-grasp), then draw the "
        "paper's Fig. 4a, 4b, 5a, 5b and write report.md into the output folder. The config is "
        "validated before any trial; an interrupted run continues with --resume.",
    )
    p.add_argument(
        "--backend",
        type=nonempty("a backend"),
        default=None,
        help="physics backend (default: %s)" % g.physics.default_backend(),
    )
    p.add_argument(
        "--config",
        type=nonempty("a config file", Path),
        default=None,
        help="experiment config (JSON; e.g. a run's config.json); default: the paper's experiment",
    )
    p.add_argument(
        "--seed",
        type=int,
        default=None,
        help="the run's seed, overriding the config's: a whole number in [0, 2^64 - 1]",
    )
    p.add_argument(
        "--out",
        type=nonempty("a folder"),
        default=None,
        help="output folder (default: runs/<backend>-seed<N>)",
    )
    p.add_argument(
        "--resume",
        action="store_true",
        help="continue the interrupted run in --out from its checkpoint",
    )
    p.add_argument("--force", action="store_true", help="replace the results already in --out")
    p.add_argument("--quiet", action="store_true", help="no progress bars")
    p.add_argument(
        "--print-config",
        action="store_true",
        help="print the whole config (defaults, --config and --seed applied) as a config file, and exit",
    )
    # Tests only: stop after this many trials in total, as if interrupted (-1: run to the end).
    p.add_argument("--stop-after", type=int, default=-1, help=argparse.SUPPRESS)
    p.set_defaults(func=run)


def add_compare_parser(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    p = sub.add_parser(
        "compare", help="a markdown table of several runs' numbers, mean ± SD per backend"
    )
    p.add_argument(
        "dirs",
        nargs="+",
        metavar="DIR",
        help="run folders (with report.json), report.json files, or folders of run folders",
    )
    p.set_defaults(func=run_compare)
