"""``graspling study speed-accuracy``: the scenes from Python, a tiny study with its table, CSV,
plot and cache, and its refusals before anything runs."""

import csv
import json

import graspling._graspling as g
import pytest
from graspling.cli import main


def world(dt, iterations=20):
    w = g.physics.WorldConfig()
    w.time_step, w.solver_iterations = dt, iterations
    return w


def test_the_scenes_run_from_python_and_a_saved_trace_compares_as_the_original():
    backend = g.physics.available_backends()[0]
    c = g.experiment.ReachTraceConfig()
    c.duration = 0.2
    fine = g.experiment.reach_trace(backend, world(0.0005), c)
    coarse = g.experiment.reach_trace(backend, world(0.002), c)
    assert fine.status and coarse.status
    assert len(fine.states) == len(coarse.states) == 11
    err = g.experiment.consistency_error(coarse, fine)
    assert err > 0
    # A trace rebuilt from its samples (as the study reloads its JSON) gives the same error.
    copy = g.experiment.SimTrace()
    copy.times, copy.states = list(coarse.times), [list(s) for s in coarse.states]
    assert g.experiment.consistency_error(copy, fine) == err
    s = g.experiment.FreeSwingConfig()
    s.duration = 0.2
    swing = g.experiment.free_swing(backend, world(0.001), s)
    assert len(swing.energy) == len(swing.kinetic) == 11
    assert 0 <= g.experiment.energy_drift(swing) < 0.1
    with pytest.raises(g.ConfigError, match="FreeSwingConfig.duration"):
        s.duration = -1
        g.experiment.free_swing(backend, world(0.001), s)


def test_a_tiny_study_tabulates_each_setting_against_the_reference_and_reruns_from_its_cache(
    tmp_path, capsys
):
    out = tmp_path / "sa"
    backend = g.physics.available_backends()[0]
    args = [
        "study",
        "speed-accuracy",
        "--backends",
        backend,
        "--time-steps",
        "0.002",
        "--iterations",
        "20",
        "--reference",
        "0.001,20",
        "--grid",
        "1,1,1",
        "--points",
        "1,1,1",
        "--span",
        "0,0,0",
        "--center",
        "0,0,0",
        "--processes",
        "2",
        "--out",
        str(out),
        "--json",
    ]
    assert main(args) == 0
    rows = json.loads(capsys.readouterr().out)
    assert [(r["time_step"], r["iterations"], r["reference"]) for r in rows] == [
        (0.001, 20, True),
        (0.002, 20, False),
    ]
    ref, coarse = rows
    # The reference against itself: no error, every outcome the same.
    assert (
        ref["reach_consistency"] == 0
        and ref["swing_consistency"] == 0
        and ref["grasp_consistency"] == 0
    )
    assert ref["grid_agree"] == ref["grid_trials"] == 1 and ref["grasp_outcome_same"]
    assert coarse["reach_consistency"] > 0 and coarse["swing_consistency"] > 0
    assert coarse["grid_trials"] == 1 and 0 <= coarse["grid_agree"] <= 1
    for r in rows:
        assert r["reach_wall_per_sim_s"] > 0 and r["grid_wall_per_sim_s"] > 0
        assert 0 <= r["swing_energy_drift"] < 0.2
    summary = (out / "summary.md").read_text()
    assert summary.startswith("# Speed against accuracy") and "(reference)" in summary
    with open(out / "speed-accuracy.csv") as f:
        assert len(list(csv.DictReader(f))) == 2
    assert (out / "speed-accuracy.png").stat().st_size > 0
    saved = json.loads(next(out.glob("speed-accuracy-*-0.002s-20it.json")).read_text())
    assert saved["scenes"]["swing"]["states"] and saved["grid"]["trials"] == 1
    assert (
        coarse["grid_grasps"]
        == saved["grid"]["outcomes"].count("grasped")
        == saved["grid"]["grasps"]
    )
    assert set(saved["grid"]["outcomes"]) <= set(g.experiment.GRASP_FAILURES)
    # Rerun: nothing runs again, the same rows come back from the cache.
    assert main(args) == 0
    captured = capsys.readouterr()
    assert captured.err.count("cached") == 2
    assert json.loads(captured.out) == rows


@pytest.mark.parametrize(
    "extra, words",
    [
        (["--reference", "0.001"], "--reference"),
        (["--reference", "0.002,20", "--time-steps", "0.001"], "below every --time-steps"),
        (["--time-steps", "0,0.001"], "--time-steps"),
        (["--iterations", "-3"], "solver_iterations"),
        (["--iterations", "x"], "--iterations"),
        (["--grid", "1,1"], "--grid"),
        (["--set", "stage2.trail.close_time=1"], "stage2.trail"),
    ],
)
def test_bad_arguments_are_refused_before_anything_runs(tmp_path, capsys, extra, words):
    out = tmp_path / "sa"
    assert main(["study", "speed-accuracy", "--out", str(out)] + extra) == 2
    assert words in capsys.readouterr().err
    assert not out.exists()
