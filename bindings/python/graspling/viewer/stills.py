"""Stills of a finished run for its report.md: a Stage 2 grasp that held and one that dropped,
each replayed from trials.csv and drawn at its last frame (the fixed camera beside the
retina's view)."""

from __future__ import annotations

from pathlib import Path

from .render import Camera, compose, default_camera
from .runs import LoggedTrial, RunError, RunFolder

# (file, the outcomes to look for in order, what the caption calls it)
STILLS = (
    ("trial_held.png", ("grasped",), "a grasp that held"),
    ("trial_dropped.png", ("dropped", "no_opposition"), "a grasp that did not hold"),
)


def _pick(run: RunFolder, outcomes: tuple[str, ...]) -> LoggedTrial | None:
    for end in outcomes:
        for phase in ("eval", "train", "eval_noperturb"):
            found = run.find(2, phase, end)
            if found:
                return found[0]
    return None


def write_stills(run_dir: str | Path) -> list[tuple[str, str]]:
    """Draws the stills into `run_dir` (the experiment's own folder); returns (file, caption)
    for each drawn. A run without such trials, or not replayable, gets none."""
    out = Path(run_dir)
    try:
        run = RunFolder(out)
    except RunError:
        return []
    drawn = []
    for name, outcomes, what in STILLS:
        trial = _pick(run, outcomes)
        if trial is None:
            continue
        rep = run.replay(trial, every_steps=100)
        parts = rep.parts
        setup = run.stage1().setup
        image = compose(
            rep.frames[-1],
            parts,
            default_camera(rep.frames, parts),
            Camera.of_retina(setup.retina, 320),
            f"stage 2 {trial.phase} trial {trial.index}: {rep.outcome}, t = {rep.frames[-1].time:.2f} s",
        )
        image.save(out / name)
        caption = (
            f"{what.capitalize()}: Stage 2 {trial.phase} trial {trial.index} (trials.csv row "
            f"{trial.row}, {rep.outcome}) at its end; redraw or animate it with `graspling render "
            f"--run <this folder> --trial {trial.row} --out trial.gif`."
        )
        drawn.append((name, caption))
    return drawn
