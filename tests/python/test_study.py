"""``graspling study``: config overrides by dotted path, their refusals, the ceiling search on a
tiny grid, and a rerun that continues from the study's cache."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

import graspling._graspling as g
from graspling import study
from graspling.cli import main


def test_an_override_sets_the_key_its_path_names():
    cfg = study.apply_overrides(g.ExperimentConfig().to_json(),
                                ["stage2.trials=900", "stage1.trial.world.solver_iterations=50",
                                 'stage2.trial.arm_at_reflex="stop"', "stage2.grid=[3,1,2]"])
    assert cfg.stage2.trials == 900
    assert cfg.stage1.trial.world.solver_iterations == 50
    assert cfg.stage2.trial.arm_at_reflex == g.ArmAtReflex.stop
    assert list(cfg.stage2.grid) == [3, 1, 2]
    # A value that is not JSON is taken as a string: a choice's name needs no quotes.
    cfg = study.apply_overrides(g.ExperimentConfig().to_json(), ["stage2.trial.arm_at_reflex=until_palm"])
    assert cfg.stage2.trial.arm_at_reflex == g.ArmAtReflex.until_palm


@pytest.mark.parametrize("item, words", [
    ("stage2.trails=3", ["stage2.trails", "did you mean", "stage2.trials"]),
    ("stage2.trial.nope=1", ["stage2.trial.nope", "unknown key"]),
    ("stage2.trials=many", ["stage2.trials", "must be a number"]),
    ("stage2.trials=-4", ["stage2.trials", "-4"]),
    ("stage1.trial=3", ["stage1.trial", "section"]),
])
def test_a_bad_override_is_refused_naming_its_path(item, words):
    with pytest.raises(g.ConfigError) as e:
        study.apply_overrides(g.ExperimentConfig().to_json(), [item])
    for w in words:
        assert w in str(e.value)


def test_an_override_without_a_value_and_bad_seeds_are_refused():
    with pytest.raises(study.StudyError, match="PATH=VALUE"):
        study.apply_overrides(g.ExperimentConfig().to_json(), ["stage2.trials"])
    assert study.parse_seeds("1-3,7") == [1, 2, 3, 7]
    for bad in ("5-1", "x", ""):
        with pytest.raises(study.StudyError):
            study.parse_seeds(bad)


def test_the_command_refuses_a_bad_override_before_anything_runs(tmp_path, capsys):
    out = tmp_path / "s"
    rc = main(["study", "ceiling", "--set", "stage2.gird=[1,1,1]", "--out", str(out)])
    assert rc == 2
    assert "stage2.gird" in capsys.readouterr().err
    assert not out.exists()
    rc = main(["study", "ceiling", "--center", "0,3,0", "--out", str(out)])
    assert rc == 2
    assert "--center" in capsys.readouterr().err
    assert not out.exists()


def test_the_ceiling_study_searches_a_tiny_grid_and_reruns_from_its_cache(tmp_path, capsys):
    out = tmp_path / "ceiling"
    args = ["study", "ceiling", "--backends", g.available_backends()[0], "--set", "stage2.grid=[2,1,1]",
            "--points", "1,2,1", "--span", "0,0.3,0", "--threads", "1", "--out", str(out), "--json"]
    assert main(args) == 0
    first = json.loads(capsys.readouterr().out)
    assert len(first) == 1
    r = first[0]
    assert r["locations"] == 2
    assert 0 <= r["graspable"] <= 2 and r["ceiling"] == pytest.approx(r["graspable"] / 2)
    assert sum(r["causes"].values()) == r["trials"]
    saved = json.loads(next(out.glob("ceiling-*.json")).read_text())
    assert saved["center"] == [0, 0, 0]
    assert [len(p["trials"]) for p in saved["points"]] == [p["tried"] for p in saved["points"]]
    summary = (out / "summary.md").read_text()
    assert summary.startswith("# Grasp ceiling")
    assert "Each perturbation on its own" not in summary  # the search stopped at first grasps
    assert (out / "ceiling.csv").read_text().count("\n") == 3  # header + 2 points
    # Rerun: nothing is searched again, the same numbers come back from the cache.
    assert main(args) == 0
    captured = capsys.readouterr()
    assert "cached" in captured.err
    assert json.loads(captured.out)[0]["causes"] == r["causes"]


def test_a_full_ceiling_map_tabulates_each_perturbation_on_its_own(tmp_path, capsys):
    out = tmp_path / "map"
    args = ["study", "ceiling", "--backends", g.available_backends()[0], "--set", "stage2.grid=[2,1,1]",
            "--points", "1,2,1", "--span", "0,0.3,0", "--all", "--threads", "1", "--out", str(out), "--json"]
    assert main(args) == 0
    r = json.loads(capsys.readouterr().out)[0]
    assert r["trials"] == 4  # 2 points x 2 candidates, none skipped
    saved = json.loads(next(out.glob("ceiling-*.json")).read_text())
    per = {}
    for p in saved["points"]:
        for t in p["trials"]:
            per[tuple(t["perturbation"])] = per.get(tuple(t["perturbation"]), 0) + (t["failure"] == "grasped")
    summary = (out / "summary.md").read_text()
    assert "## Each perturbation on its own" in summary
    rows = [line for line in summary.splitlines() if line.count("|") == 6 and "of 2" in line]
    assert len(rows) == 2
    counts = sorted((int(row.split("|")[4].split()[0]) for row in rows), reverse=True)
    assert counts == sorted(per.values(), reverse=True)
    # The neighbour choice: each of the two points takes the other's best perturbation.
    assert "How smooth the map is" in summary
    hits = study.neighbour_choice(saved["points"])
    assert 0 <= hits <= 2 and f"{hits} of 2" in summary.split("How smooth")[1]


def test_the_neighbour_choice_takes_the_neighbours_best_and_breaks_ties_to_the_first_tried():
    def point(yaw, outcomes):
        return {"motor_state": [yaw, 0.7, 1.0],
                "trials": [{"failure": "grasped" if ok else "dropped"} for ok in outcomes]}
    # Candidates in the order tried: A, B. Three points in a row along yaw.
    points = [point(0.0, [False, True]),   # neighbours' best is B (from the next): B grasps here, a hit
              point(0.3, [False, True]),   # A and B tie over both neighbours: A, which fails here
              point(0.6, [True, False])]   # neighbours' best is B: it fails here
    assert study.neighbour_choice(points) == 1
    points[1]["trials"][0]["failure"] = "grasped"  # now A grasps at the middle point
    assert study.neighbour_choice(points) == 2


def _children(pid: int) -> list[int]:
    kids = []
    for d in os.listdir("/proc"):
        if d.isdigit():
            try:
                stat = open(f"/proc/{d}/stat").read()
            except OSError:
                continue
            if int(stat.rsplit(")", 1)[1].split()[1]) == pid:
                kids.append(int(d))
    return kids


def _alive(pid: int) -> bool:
    try:
        state = open(f"/proc/{pid}/stat").read().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="PR_SET_PDEATHSIG is Linux's")
def test_a_killed_study_stops_the_runs_it_started(tmp_path):
    out = tmp_path / "study"
    study = subprocess.Popen([sys.executable, "-m", "graspling", "study", "experiment", "--backends", "bullet",
                              "--seeds", "1", "--processes", "1", "--out", str(out)],
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        # The study's pool worker, then the run it started.
        run, deadline = None, time.time() + 120
        while run is None and time.time() < deadline:
            for worker in _children(study.pid):
                for kid in _children(worker):
                    if b"experiment" in open(f"/proc/{kid}/cmdline", "rb").read():
                        run = kid
            time.sleep(0.2)
        assert run is not None, "the study started no run"
        for worker in _children(study.pid):
            os.kill(worker, signal.SIGKILL)
        study.kill()
        deadline = time.time() + 60
        while _alive(run) and time.time() < deadline:
            time.sleep(0.2)
        assert not _alive(run), "the run went on after its study was killed"
    finally:
        study.kill()
        study.wait()
