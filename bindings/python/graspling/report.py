"""Figures, report.md and cross-run tables from an experiment's ``report.json``.

The C++ runner (``graspling::experiment``, ``graspling._graspling.run_experiment``) writes the
numbers; this module turns them into what a reader looks at: the paper's Fig. 4a, 4b, 5a and
5b as PNGs, a ``report.md`` setting our numbers beside the paper's, and a markdown table over
several runs (``graspling compare``). The schema is in docs/experiment_report.md.

Everything here is a pure function of the report dict, so it needs no physics engine and is
tested on synthetic reports; it does not import ``_graspling``. matplotlib is imported only
when figures are drawn (it is the package's optional ``plots`` dependency), and always through
the Agg canvas, so nothing needs a display and no global pyplot state is touched.

Units follow the report: distances in cm where a key says ``_cm``, motor coordinates
(shoulder yaw, shoulder pitch, elbow) and perturbations in rad, rates in [0, 1] (shown as %).
"""

from __future__ import annotations

import json
import math
import statistics
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Callable, TypeVar

if TYPE_CHECKING:  # for the types only: matplotlib is imported where figures are drawn
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

T = TypeVar("T")

FIGURES = ("fig4a.png", "fig4b.png", "fig5a.png", "fig5b.png")

# The paper's numbers (§5; §6 reports Stage 2 only as figures), used when a report lacks
# its own "paper" section.
PAPER = {
    "stage1": {"touch_success_rate": 0.76, "miss_distance_cm": {"mean": 3.5, "sd": 1.3}},
    "stage2": {
        "grasp_success_rate": None,
        "note": "the paper reports Stage 2 only as figures 5a, 5b",
    },
}

MOTOR_LABELS = ("shoulder yaw (rad)", "shoulder pitch (rad)", "elbow (rad)")
YAW, PITCH, ELBOW = 0, 1, 2

# Most pitch levels a Stage 2 grid may have to get one panel per level in Fig. 5a/5b; a
# denser grid is drawn in a single yaw–elbow panel with pitch as colour.
_MAX_PITCH_PANELS = 4
_MAX_CURVE_ROWS = 12


def get(d: Any, path: str, default: Any = None) -> Any:
    """The value at a dotted ``path`` ("stage1.eval.n") of nested dicts, or ``default``."""
    for key in path.split("."):
        if not isinstance(d, dict) or key not in d or d[key] is None:
            return default
        d = d[key]
    return d


# --- headline numbers ------------------------------------------------------------------------


@dataclass(frozen=True)
class Metric:
    """One headline number: where it is in report.json, and how it is shown."""

    label: str
    path: str
    kind: str  # "rate" (shown as %), "cm", "s", "count"
    paper_path: str | None = None  # where the paper's value is, under report["paper"]

    def value(self, report: dict[str, Any]) -> float | None:
        v = get(report, self.path)
        return float(v) if isinstance(v, (int, float)) and not isinstance(v, bool) else None

    def paper(self, report: dict[str, Any]) -> float | None:
        if self.paper_path is None:
            return None
        v = get(report.get("paper") or PAPER, self.paper_path)
        return float(v) if isinstance(v, (int, float)) else None


METRICS = (
    Metric(
        "Stage 1 touch success (held-out)",
        "stage1.eval.touch_success_rate",
        "rate",
        "stage1.touch_success_rate",
    ),
    Metric(
        "Stage 1 misses: closest approach, mean",
        "stage1.eval.miss_distance_cm.mean",
        "cm",
        "stage1.miss_distance_cm.mean",
    ),
    Metric(
        "Stage 1 misses: closest approach, SD",
        "stage1.eval.miss_distance_cm.sd",
        "cm",
        "stage1.miss_distance_cm.sd",
    ),
    Metric("Stage 1 RMSE of closest approach (all)", "stage1.eval.rmse_cm", "cm"),
    Metric(
        "Stage 2 grasp success, with perturbation",
        "stage2.eval.grasp_success_rate",
        "rate",
        "stage2.grasp_success_rate",
    ),
    Metric(
        "Stage 2 grasp success, without perturbation",
        "stage2.eval.without_perturbation.grasp_success_rate",
        "rate",
    ),
    Metric("Stage 2 grasp ceiling (some perturbation grasps)", "stage2.ceiling.ceiling", "rate"),
    Metric(
        "Stage 2 opposition touches, with perturbation", "stage2.eval.opposition_touch_rate", "rate"
    ),
    Metric(
        "Stage 2 opposition touches, without perturbation",
        "stage2.eval.without_perturbation.opposition_touch_rate",
        "rate",
    ),
    Metric("Wall time", "timing.wall_s", "s"),
    Metric("Simulation steps", "timing.sim_steps", "count"),
)


def fmt(value: float | None, kind: str) -> str:
    """One number as shown in tables: rates as %, cm and s with units, "—" when absent."""
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "—"
    if kind == "rate":
        return f"{100 * value:.1f} %"
    if kind == "cm":
        return f"{value:.2f} cm"
    if kind == "s":
        return f"{value:.1f} s"
    return f"{value:,.0f}"


def _fmt_mean_sd(values: Sequence[float], kind: str) -> str:
    """``mean ± SD`` (sample SD, n − 1) of ``values`` in ``kind``'s units; just the value for one."""
    if not values:
        return "—"
    mean = statistics.fmean(values)
    if len(values) == 1:
        return fmt(mean, kind)
    sd = statistics.stdev(values)
    scale, unit, digits = {"rate": (100, " %", 1), "cm": (1, " cm", 2), "s": (1, " s", 1)}.get(
        kind, (1, "", 0)
    )
    return f"{scale * mean:,.{digits}f} ± {scale * sd:,.{digits}f}{unit}"


def _paper_text(metric: Metric, report: dict[str, Any]) -> str:
    v = metric.paper(report)
    if v is None and metric.path.startswith("stage2."):
        return "not reported (Fig. 5 only)"
    return fmt(v, metric.kind)


# Shown as one "mean ± SD" row in a single run's summary (compare() keeps them apart: a mean
# over seeds of an SD is its own number).
_SD_OF = {"stage1.eval.miss_distance_cm.mean": "stage1.eval.miss_distance_cm.sd"}


def headline(report: dict[str, Any]) -> list[tuple[str, str, str]]:
    """(label, this run, paper) for each headline number the report has; shared by report.md
    and the command's summary so both show the same figures the same way."""
    by_path = {m.path: m for m in METRICS}
    folded = set(_SD_OF.values())
    rows = []
    for m in METRICS:
        v = m.value(report)
        if v is None or m.path in folded:
            continue
        ours, paper = fmt(v, m.kind), _paper_text(m, report)
        sd = by_path.get(_SD_OF.get(m.path, ""))
        if sd is not None:
            label = m.label.rsplit(",", 1)[0] + ", mean ± SD"
            ours = _with_sd(v, sd.value(report), m.kind)
            paper_mean = m.paper(report)
            paper = (
                _with_sd(paper_mean, sd.paper(report), m.kind) if paper_mean is not None else "—"
            )
            rows.append((label, ours, paper))
        else:
            rows.append((m.label, ours, paper))
    return rows


def _with_sd(mean: float, sd: float | None, kind: str) -> str:
    text = fmt(mean, kind)
    return text if sd is None else text.replace(" cm", "") + f" ± {fmt(sd, kind)}"


def identity(report: dict[str, Any]) -> str:
    """ "bullet, seed 1, graspling 0.1.0, complete": which run a report is."""
    return (
        f"{report.get('backend', '?')}, seed {report.get('seed', '?')}, "
        f"graspling {report.get('graspling_version', '?')}, {report.get('status', '?')}"
    )


# --- figures -------------------------------------------------------------------------------


def skipped_figures(report: dict[str, Any]) -> dict[str, str]:
    """The figures a report cannot give, each with why (e.g. a partial run without Stage 2)."""
    why: dict[str, str] = {}
    if not get(report, "stage1.eval.points"):
        why["fig4a.png"] = "no Stage 1 held-out evaluation in this report"
    if not get(report, "stage1.learning_curve"):
        why["fig4b.png"] = "no Stage 1 learning-curve points in this report"
    if not get(report, "stage2.eval.points"):
        why["fig5a.png"] = why["fig5b.png"] = "no Stage 2 evaluation in this report"
    return why


def write_figures(report: dict[str, Any], out_dir: str | Path) -> list[Path]:
    """Draw the paper's Fig. 4a, 4b, 5a and 5b from ``report`` into ``out_dir`` as PNGs.

    Returns the paths written, in figure order; a figure whose data the report lacks is left
    out (``skipped_figures`` says which and why)."""
    from matplotlib.figure import Figure  # noqa: F401  (fails early if matplotlib is missing)

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    skipped = skipped_figures(report)
    drawers: dict[str, Callable[[dict[str, Any]], Figure]] = {
        "fig4a.png": _fig4a,
        "fig4b.png": _fig4b,
        "fig5a.png": _fig5a,
        "fig5b.png": _fig5b,
    }
    written = []
    for name in FIGURES:
        if name in skipped:
            continue
        fig = drawers[name](report)
        path = out / name
        fig.savefig(path, dpi=110)
        written.append(path)
    return written


def _new_figure(width: float, height: float) -> Figure:
    from matplotlib.figure import Figure

    return Figure(figsize=(width, height), layout="constrained")


def _motor(points: Iterable[dict[str, Any]], key: str = "motor") -> list[list[float]]:
    """Each point's 3 motor coordinates (falls back to the goal when a point has no motor)."""
    return [list(p.get(key) or p.get("goal") or [math.nan] * 3) for p in points]


def _limits(values: Iterable[float]) -> tuple[float, float]:
    finite = [v for v in values if math.isfinite(v)]
    if not finite:
        return -1.0, 1.0
    lo, hi = min(finite), max(finite)
    pad = 0.08 * (hi - lo) if hi > lo else 0.1
    return lo - pad, hi + pad


def _hit_miss(
    ax: Axes, points: list[dict[str, Any]], flag: str, x: int, y: int, hit: str, miss: str
) -> None:
    """Large dots where ``flag`` is true, small where false, in the (x, y) motor plane."""
    m = _motor(points)
    for value, label, size, colour in ((True, hit, 70, "tab:blue"), (False, miss, 12, "tab:red")):
        sel = [c for c, p in zip(m, points) if bool(p.get(flag)) == value]
        ax.scatter(
            [c[x] for c in sel],
            [c[y] for c in sel],
            s=size,
            c=colour,
            alpha=0.8,
            edgecolors="none",
            label=f"{label} ({len(sel)})",
        )
    ax.set_xlabel(MOTOR_LABELS[x])
    ax.set_ylabel(MOTOR_LABELS[y])
    ax.set_xlim(*_limits([c[x] for c in m]))
    ax.set_ylim(*_limits([c[y] for c in m]))
    ax.grid(alpha=0.3)


def _fig4a(report: dict[str, Any]) -> Figure:
    points = get(report, "stage1.eval.points")
    rate = get(report, "stage1.eval.touch_success_rate")
    fig = _new_figure(11, 4.8)
    axes = fig.subplots(1, 2)
    for ax, (x, y) in zip(axes, ((YAW, ELBOW), (YAW, PITCH))):
        _hit_miss(ax, points, "touched", x, y, "touched", "missed")
        ax.set_title(f"{MOTOR_LABELS[y].split(' (')[0]} against yaw")
    axes[0].legend(loc="best")
    fig.suptitle(
        f"Fig. 4a — Stage 1 coverage of the trained reach network, in motor coordinates\n"
        f"{len(points)} held-out targets at their own motor state; large = touched, small = missed; "
        f"touch success {fmt(rate, 'rate')} ({identity(report)})",
        fontsize=10,
    )
    return fig


def _fig4b(report: dict[str, Any]) -> Figure:
    curve = get(report, "stage1.learning_curve")
    trials = [p["trial"] for p in curve]
    fig = _new_figure(7.5, 4.8)
    ax = fig.subplots()
    ax.plot(
        trials,
        [p.get("rmse_cm", math.nan) for p in curve],
        "o-",
        color="tab:blue",
        label="RMSE of closest approach, held-out targets",
    )
    final = get(report, "stage1.eval.rmse_cm")
    if final is not None:
        ax.axhline(final, color="tab:blue", ls=":", label=f"final evaluation ({final:.1f} cm)")
    ax.set_xlabel("training trials")
    ax.set_ylabel("RMSE (cm)")
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    handles, labels = ax.get_legend_handles_labels()
    if any("success_rate" in p for p in curve):
        ax2 = ax.twinx()
        ax2.plot(
            trials,
            [100 * p.get("success_rate", math.nan) for p in curve],
            "s--",
            color="tab:green",
            label="touch success (held-out)",
        )
        ax2.set_ylabel("touch success (%)")
        ax2.set_ylim(0, 100)
        h2, l2 = ax2.get_legend_handles_labels()
        handles, labels = handles + h2, labels + l2
    ax.legend(handles, labels, loc="upper right", fontsize=8)
    ax.set_title(
        f"Fig. 4b — Stage 1 learning curve: error on unseen targets during training\n"
        f"({identity(report)})",
        fontsize=10,
    )
    return fig


def _pitch_levels(points: list[dict[str, Any]]) -> list[tuple[float | None, list[dict[str, Any]]]]:
    """Stage 2 points grouped by pitch level (one group, pitch None, for a dense grid)."""
    groups: dict[float, list[dict[str, Any]]] = {}
    for p, m in zip(points, _motor(points)):
        groups.setdefault(round(m[PITCH], 4), []).append(p)
    if len(groups) > _MAX_PITCH_PANELS:
        return [(None, points)]
    return sorted(groups.items())


def _pitch_title(pitch: float | None) -> str:
    return "all pitch levels" if pitch is None else f"shoulder pitch {pitch:.2f} rad"


def _fig5a(report: dict[str, Any]) -> Figure:
    points = get(report, "stage2.eval.points")
    levels = _pitch_levels(points)
    pert = [list(p.get("perturbation") or [0.0, 0.0, 0.0]) for p in points]
    lim = max((abs(d[PITCH]) for d in pert), default=0.0) or 1e-3
    fig = _new_figure(max(8.5, 1.5 + 5.5 * len(levels)), 5.6)
    axes = fig.subplots(1, len(levels), squeeze=False)[0]
    all_m = _motor(points)
    for ax, (pitch, pts) in zip(axes, levels):
        m = _motor(pts)
        d = [list(p.get("perturbation") or [0.0, 0.0, 0.0]) for p in pts]
        ax.scatter(
            [c[YAW] for c in m],
            [c[ELBOW] for c in m],
            s=12,
            c="black",
            zorder=3,
            label="grid point (its motor state)",
        )
        q = ax.quiver(
            [c[YAW] for c in m],
            [c[ELBOW] for c in m],
            [v[YAW] for v in d],
            [v[ELBOW] for v in d],
            [v[PITCH] for v in d],
            cmap="coolwarm",
            clim=(-lim, lim),
            angles="xy",
            scale_units="xy",
            scale=1,
            width=0.005,
        )
        ax.set_xlabel(MOTOR_LABELS[YAW])
        ax.set_ylabel(MOTOR_LABELS[ELBOW])
        # Arrows are drawn to scale (rad on both axes), so the limits include their tips.
        ax.set_xlim(
            *_limits([c[YAW] for c in all_m] + [c[YAW] + v[YAW] for c, v in zip(all_m, pert)])
        )
        ax.set_ylim(
            *_limits([c[ELBOW] for c in all_m] + [c[ELBOW] + v[ELBOW] for c, v in zip(all_m, pert)])
        )
        ax.set_title(_pitch_title(pitch))
        ax.grid(alpha=0.3)
    fig.colorbar(q, ax=list(axes), label="pitch perturbation (rad)")
    axes[0].legend(loc="best", fontsize=8)
    fig.suptitle(
        "Fig. 5a — Stage 2 perturbation applied at each grid point, in motor coordinates\n"
        "arrow = (yaw, elbow) perturbation, to scale in rad; colour = pitch perturbation\n"
        f"{len(points)} grid points ({identity(report)})",
        fontsize=10,
    )
    return fig


def _fig5b(report: dict[str, Any]) -> Figure:
    ev = get(report, "stage2.eval")
    runs = [("with perturbation", ev["points"], ev.get("grasp_success_rate"))]
    without = get(ev, "without_perturbation.points")
    if without:
        runs.append(
            ("without perturbation", without, get(ev, "without_perturbation.grasp_success_rate"))
        )
    levels = [_pitch_levels(pts) for _, pts, _ in runs]
    rows = len(levels[0])
    fig = _new_figure(1.0 + 5.0 * len(runs), 0.8 + 4.4 * rows)
    axes = fig.subplots(rows, len(runs), squeeze=False)
    for col, ((name, _, rate), lv) in enumerate(zip(runs, levels)):
        for row, (pitch, pts) in enumerate(lv[:rows]):
            ax = axes[row][col]
            _hit_miss(ax, pts, "grasped", YAW, ELBOW, "grasped", "not grasped")
            ax.set_title(
                f"{name}: grasp success {fmt(rate, 'rate')}\n{_pitch_title(pitch)}", fontsize=9
            )
            ax.legend(loc="best", fontsize=8)
    fig.suptitle(
        "Fig. 5b — Stage 2 grasp coverage of the trained perturbation network, in motor "
        f"coordinates\nlarge = stable grasp, small = no grasp ({identity(report)})",
        fontsize=10,
    )
    return fig


# --- report.md -----------------------------------------------------------------------------

_CAPTIONS = {
    "fig4a.png": "Fig. 4a — coverage of the trained reach network in motor coordinates "
    "(large dots = touches, small = misses).",
    "fig4b.png": "Fig. 4b — RMSE (cm) of the closest approach to unseen targets during Stage 1 training.",
    "fig5a.png": "Fig. 5a — the perturbation applied at each Stage 2 grid point, in motor coordinates.",
    "fig5b.png": "Fig. 5b — grasp coverage of the trained perturbation network in motor coordinates "
    "(large dots = grasps, small = misses), with and without the perturbation.",
}


def _table(header: Sequence[str], rows: Iterable[Sequence[Any]]) -> list[str]:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return lines


def _thin(rows: list[T], most: int = _MAX_CURVE_ROWS) -> list[T]:
    """At most ``most`` evenly spaced rows, the first and last always kept."""
    if len(rows) <= most:
        return rows
    step = (len(rows) - 1) / (most - 1)
    return [rows[round(i * step)] for i in range(most)]


def goal_error(points: list[dict[str, Any]]) -> list[tuple[float, float]] | None:
    """(mean, SD) of goal − the target's own motor state (rad) per arm DOF over grid points that
    have both, or None. The SD is the population SD over the grid, not over seeds."""
    diffs = [
        [g - m for g, m in zip(p["goal"][:3], p["motor"][:3])]
        for p in points
        if len(p.get("goal") or []) >= 3 and len(p.get("motor") or []) >= 3
    ]
    if not diffs:
        return None
    out = []
    for d in range(3):
        col = [x[d] for x in diffs]
        mean = sum(col) / len(col)
        out.append((mean, (sum((x - mean) ** 2 for x in col) / len(col)) ** 0.5))
    return out


def goal_scale(points: list[dict[str, Any]]) -> list[float | None] | None:
    """Per arm DOF, the least-squares slope of the goal on the target's own motor state over
    points that have both (None for a DOF the points do not vary in), or None without 3 such
    points. 1: the goals span the targets' range; below 1 they are drawn towards its middle
    (0.7: a target 0.1 rad from the middle gets a goal 0.07 rad from it)."""
    pairs = [
        (p["goal"][:3], p["motor"][:3])
        for p in points
        if len(p.get("goal") or []) >= 3 and len(p.get("motor") or []) >= 3
    ]
    if len(pairs) < 3:
        return None
    out: list[float | None] = []
    for d in range(3):
        g = [a[d] for a, _ in pairs]
        m = [b[d] for _, b in pairs]
        gm, mm = sum(g) / len(g), sum(m) / len(m)
        var = sum((x - mm) ** 2 for x in m)
        out.append(None if var <= 1e-12 else sum((x - mm) * (y - gm) for x, y in zip(m, g)) / var)
    return out


def goal_error_section(s2: dict[str, Any], s1: dict[str, Any] | None = None) -> list[str]:
    """How far the final reach network aims from each grid target's own motor state, and how
    much the goals are drawn towards the middle of the space (after Stage 1 too)."""
    err = goal_error(get(s2, "eval.points") or [])
    if err is None:
        return []
    L = [
        "",
        "## Reach goals at the grid",
        "",
        "The reach network's goal at each grid point, less the target's own motor state (where "
        "the target lies in the open hand), over the grid: a perturbation learnt for one target "
        "is only right for the next if these are alike. The scale is the slope of the goal on "
        "the target's own state: 1 when the goals span the targets' range, below 1 when they "
        "are drawn towards its middle, so that the targets at the edges of the space are "
        "reached short.",
        "",
    ]
    fmt = lambda v: "—" if v is None else f"{v:.2f}"  # noqa: E731
    rows = [
        ("mean (rad)", *[f"{m:+.3f}" for m, _ in err]),
        ("SD over the grid (rad)", *[f"{sd:.3f}" for _, sd in err]),
    ]
    if (scale := goal_scale(get(s2, "eval.points") or [])) is not None:
        rows.append(("scale at the grid (final network)", *map(fmt, scale)))
    if s1 and (scale1 := goal_scale(get(s1, "eval.points") or [])) is not None:
        rows.append(("scale at Stage 1's held-out targets (after Stage 1)", *map(fmt, scale1)))
    L += _table(("", "shoulder yaw", "shoulder pitch", "elbow"), rows)
    return L


def target_text(report: dict[str, Any]) -> str:
    """The target that ran, from the report's config: "cylinder 4 cm across, 20 cm long,
    0.1 kg" or "mesh hex_prism.stl (scale 1.0, 500.0 kg/m^3)"."""
    t = ((report.get("config") or {}).get("stage1") or {}).get("target") or {}
    if t.get("kind") == "mesh":
        m = t.get("mesh") or {}
        name = Path(str(m.get("path", "?"))).name
        return f"mesh {name} (scale {m.get('scale', '?')}, {m.get('density', '?')} kg/m^3)"
    if "radius" not in t:
        return "?"
    return (
        f"cylinder {100 * 2 * t['radius']:g} cm across, {100 * t.get('length', 0):g} cm long, "
        f"{t.get('mass', '?')} kg"
    )


def write_markdown(
    report: dict[str, Any],
    out_dir: str | Path,
    figures: Iterable[str | Path],
    stills: Sequence[tuple[str, str]] = (),
) -> Path:
    """Write ``out_dir/report.md``: the run, our numbers beside the paper's, the learning
    curves, timing, the figures (relative links) and how to rerun. Returns its path."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    drawn = {Path(f).name for f in figures}
    s1, s2, t = report.get("stage1") or {}, report.get("stage2") or {}, report.get("timing") or {}
    backend, seed = report.get("backend", "?"), report.get("seed", "?")
    L = [f"# graspling experiment: {backend}, seed {seed}", ""]
    L += _table(
        ("", ""),
        [
            ("backend", backend),
            ("seed", seed),
            ("graspling version", report.get("graspling_version", "?")),
            ("status", report.get("status", "?")),
            ("target", target_text(report)),
            ("report format", f"{report.get('format', '?')} v{report.get('format_version', '?')}"),
        ],
    )
    if report.get("status") != "complete":
        L += [
            "",
            "**This run is not complete**: the numbers below are what it had reached when it "
            "stopped; continue it with `graspling experiment ... --resume` and the same `--out`.",
        ]

    L += ["", "## Results against the paper", ""]
    L += _table(("quantity", "this run", "paper"), headline(report))
    n1, miss_n = get(s1, "eval.n"), get(s1, "eval.miss_distance_cm.n")
    if n1 is not None:
        L += [
            "",
            f"Stage 1: {get(s1, 'eval.touched', '?')} of {n1} held-out targets touched; the miss "
            f"distance is the closest approach (the hand–target surface gap) over the "
            f"{miss_n if miss_n is not None else '?'} misses that ran to their end; "
            f"{get(s1, 'eval.failed', 0)} trials failed (a torn pad lattice) and count as not touched.",
        ]
    L += [
        "",
        "The paper gives no Stage 2 numbers: it reports Stage 2 only as Fig. 5a and 5b "
        "(perturbations over a grid, and where grasps were achieved)."
        + (
            f" Stage 2 here: {get(s2, 'eval.n')} grid points, each reached with and without the "
            "learnt perturbation."
            if get(s2, "eval.n") is not None
            else ""
        ),
    ]

    L += ["", "## Training", ""]
    L += _table(
        ("stage", "trials", "rewarded", "opposition", "stable grasps", "failed"),
        [
            (
                name,
                get(s, "trials", "—"),
                get(s, "rewarded_trials", "—"),
                get(s, "opposition_trials", "—"),
                get(s, "stable_trials", "—"),
                get(s, "failed_trials", "—"),
            )
            for name, s in (("Stage 1", s1), ("Stage 2", s2))
            if s
        ],
    )

    curve = s1.get("learning_curve") or []
    if curve:
        L += ["", "## Learning curve", "", "Stage 1, held-out targets (Fig. 4b):", ""]
        L += _table(
            ("trial", "RMSE", "touch success"),
            [
                (p.get("trial"), fmt(p.get("rmse_cm"), "cm"), fmt(p.get("success_rate"), "rate"))
                for p in _thin(curve)
            ],
        )
    curve2 = s2.get("learning_curve") or []
    if curve2:
        L += ["", "Stage 2, training trials in blocks (exploration noise on):", ""]
        phase = get(report.get("config") or {}, "stage2.reach_phase", 0) or 0
        if phase > 0:
            L += [
                f"(Stage 2 in two parts: its first {phase} trials teach only the reach network, "
                "their perturbations drawn nearly at random; the rest teach only the perturbation "
                "network, so its learning shows after trial "
                f"{phase}.)",
                "",
            ]
        L += _table(
            ("trial", "grasp success", "opposition touches"),
            [
                (
                    p.get("trial"),
                    fmt(p.get("grasp_success_rate"), "rate"),
                    fmt(p.get("opposition_touch_rate"), "rate"),
                )
                for p in _thin(curve2)
            ],
        )

    L += goal_error_section(s2, s1)

    L += ["", "## Timing", ""]
    L += _table(
        ("", ""),
        [
            ("wall time", fmt(t.get("wall_s"), "s")),
            ("Stage 1", fmt(t.get("stage1_wall_s"), "s")),
            ("Stage 2", fmt(t.get("stage2_wall_s"), "s")),
            ("simulation steps", fmt(t.get("sim_steps"), "count")),
            ("threads", t.get("threads", "—")),
        ],
    )

    L += ["", "## Figures", ""]
    skipped = skipped_figures(report)
    for name in FIGURES:
        if name in drawn:
            L += [f"![{_CAPTIONS[name]}]({name})", "", f"*{_CAPTIONS[name]}*", ""]
        else:
            L += [f"*{name}: not drawn — {skipped.get(name, 'matplotlib was not available')}.*", ""]
    if stills:
        L += ["## Trials seen", ""]
        for name, caption in stills:
            L += [f"![{caption}]({name})", "", f"*{caption}*", ""]

    L += [
        "## Files and rerun",
        "",
        "`report.json` (every number above), `trials.csv` (one row per trial), `config.json` (the "
        "resolved config), `checkpoint.bin` (resume state); see docs/experiment_report.md.",
        "",
        "Rerun this experiment from this folder (into a new folder; the same one needs `--force`):",
        "",
        "```sh",
        f"graspling experiment --backend {backend} --seed {seed} --config config.json --out rerun",
        "```",
        "",
    ]
    path = out / "report.md"
    path.write_text("\n".join(L), encoding="utf-8")
    return path


# --- several runs --------------------------------------------------------------------------


def load(path: str | Path) -> dict[str, Any]:
    """The report of a run folder (its report.json) or of a report.json file."""
    p = Path(path)
    if p.is_dir():
        p = p / "report.json"
    report: dict[str, Any] = json.loads(p.read_text(encoding="utf-8"))
    return report


def find_reports(paths: Iterable[str | Path]) -> list[Path]:
    """The report.json files of ``paths``: each a run folder, a report.json, or a folder of run
    folders (e.g. ``runs/``). Raises FileNotFoundError naming a path that has none."""
    found = []
    for path in map(Path, paths):
        if path.is_file():
            found.append(path)
        elif (path / "report.json").is_file():
            found.append(path / "report.json")
        else:
            inner = sorted(path.glob("*/report.json")) if path.is_dir() else []
            if not inner:
                raise FileNotFoundError(
                    f"{path}: no report.json (not a run folder, nor a folder of runs)"
                )
            found += inner
    return found


def compare(reports: list[dict[str, Any]]) -> str:
    """A markdown table of the headline numbers over several runs: one column per backend with
    the mean ± sample SD over its runs (seeds), and the paper's values. A run lacking a number
    (e.g. a partial one) is left out of that cell, whose run count is then shown."""
    by_backend: dict[str, list[dict[str, Any]]] = {}
    for r in reports:
        by_backend.setdefault(str(r.get("backend", "?")), []).append(r)
    names = sorted(by_backend)
    header = (
        ["quantity"]
        + [
            f"{b} (n={len(by_backend[b])}; seeds {', '.join(str(r.get('seed', '?')) for r in by_backend[b])})"
            for b in names
        ]
        + ["paper"]
    )
    rows = []
    for m in METRICS:
        cells = []
        for b in names:
            values = [v for v in (m.value(r) for r in by_backend[b]) if v is not None]
            cell = _fmt_mean_sd(values, m.kind)
            if values and len(values) != len(by_backend[b]):
                cell += f" (n={len(values)})"
            cells.append(cell)
        if all(c == "—" for c in cells):
            continue
        rows.append([m.label] + cells + [_paper_text(m, reports[0] if reports else {})])
    lines = _table(header, rows)
    partial = [
        f"{r.get('backend', '?')} seed {r.get('seed', '?')}"
        for r in reports
        if r.get("status") != "complete"
    ]
    lines += ["", "Mean ± sample SD over runs (seeds) per backend."]
    if partial:
        lines += [f"Not complete (partial numbers): {'; '.join(partial)}."]
    return "\n".join(lines) + "\n"
