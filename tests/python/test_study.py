"""``graspling study``: config overrides by dotted path, their refusals, the ceiling search on a
tiny grid, and a rerun that continues from the study's cache."""

import json
import os
import signal
import subprocess
import sys
import time

import graspling._graspling as g
import pytest
from graspling import study
from graspling.cli import main


def test_an_override_sets_the_key_its_path_names():
    cfg = study.apply_overrides(
        g.experiment.ExperimentConfig().to_json(),
        [
            "stage2.trials=900",
            "stage1.trial.world.solver_iterations=50",
            'stage2.trial.arm_at_reflex="stop"',
            "stage2.grid=[3,1,2]",
        ],
    )
    assert cfg.stage2.trials == 900
    assert cfg.stage1.trial.world.solver_iterations == 50
    assert cfg.stage2.trial.arm_at_reflex == g.experiment.ArmAtReflex.stop
    assert list(cfg.stage2.grid) == [3, 1, 2]
    # A value that is not JSON is taken as a string: a choice's name needs no quotes.
    cfg = study.apply_overrides(
        g.experiment.ExperimentConfig().to_json(), ["stage2.trial.arm_at_reflex=until_palm"]
    )
    assert cfg.stage2.trial.arm_at_reflex == g.experiment.ArmAtReflex.until_palm


@pytest.mark.parametrize(
    "item, words",
    [
        ("stage2.trails=3", ["stage2.trails", "did you mean", "stage2.trials"]),
        ("stage2.trial.nope=1", ["stage2.trial.nope", "unknown key"]),
        ("stage2.trials=many", ["stage2.trials", "must be a number"]),
        ("stage2.trials=-4", ["stage2.trials", "-4"]),
        ("stage1.trial=3", ["stage1.trial", "section"]),
    ],
)
def test_a_bad_override_is_refused_naming_its_path(item, words):
    with pytest.raises(g.ConfigError) as e:
        study.apply_overrides(g.experiment.ExperimentConfig().to_json(), [item])
    for w in words:
        assert w in str(e.value)


def test_an_override_without_a_value_and_bad_seeds_are_refused():
    with pytest.raises(study.StudyError, match="PATH=VALUE"):
        study.apply_overrides(g.experiment.ExperimentConfig().to_json(), ["stage2.trials"])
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
    args = [
        "study",
        "ceiling",
        "--backends",
        g.physics.available_backends()[0],
        "--set",
        "stage2.grid=[2,1,1]",
        "--points",
        "1,2,1",
        "--span",
        "0,0.3,0",
        "--threads",
        "1",
        "--out",
        str(out),
        "--json",
    ]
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
    args = [
        "study",
        "ceiling",
        "--backends",
        g.physics.available_backends()[0],
        "--set",
        "stage2.grid=[2,1,1]",
        "--points",
        "1,2,1",
        "--span",
        "0,0.3,0",
        "--all",
        "--threads",
        "1",
        "--out",
        str(out),
        "--json",
    ]
    assert main(args) == 0
    r = json.loads(capsys.readouterr().out)[0]
    assert r["trials"] == 4  # 2 points x 2 candidates, none skipped
    saved = json.loads(next(out.glob("ceiling-*.json")).read_text())
    per = {}
    for p in saved["points"]:
        for t in p["trials"]:
            per[tuple(t["perturbation"])] = per.get(tuple(t["perturbation"]), 0) + (
                t["failure"] == "grasped"
            )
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


def _fake_run(folder, backend, goals, grasped):
    """A finished run's folder as the ceiling study reads it: config.json and the grid of report.json."""
    folder.mkdir()
    cfg = json.loads(g.experiment.ExperimentConfig().to_json())
    cfg["stage2"]["grid"] = [2, 1, 1]
    (folder / "config.json").write_text(json.dumps(cfg))
    points = [{"goal": goal, "grasped": False} for goal in goals]
    without = [{"goal": goal, "grasped": was} for goal, was in zip(goals, grasped)]
    (folder / "report.json").write_text(
        json.dumps(
            {
                "backend": backend,
                "seed": 1,
                "stage2": {"eval": {"points": points, "without_perturbation": {"points": without}}},
            }
        )
    )
    return folder


def test_the_ceiling_from_a_run_searches_from_the_goals_its_report_gives(tmp_path, capsys):
    backend = g.physics.available_backends()[0]
    grid = ["--points", "1,1,1", "--span", "0,0,0", "--threads", "1", "--json"]
    assert (
        main(
            [
                "study",
                "ceiling",
                "--backends",
                backend,
                "--set",
                "stage2.grid=[2,1,1]",
                *grid,
                "--out",
                str(tmp_path / "own"),
            ]
        )
        == 0
    )
    capsys.readouterr()
    own = json.loads(next((tmp_path / "own").glob("ceiling-*.json")).read_text())
    goals = [p["motor_state"] for p in own["points"]]
    grasped = [p["outcomes"][0] == "grasped" for p in own["points"]]
    run = _fake_run(tmp_path / "run", backend, goals, grasped)
    out = tmp_path / "fromrun"
    assert (
        main(["study", "ceiling", "--from", "run", "--run", str(run), *grid, "--out", str(out)])
        == 0
    )
    r = json.loads(capsys.readouterr().out)[0]
    assert (r["backend"], r["start"], r["run"]) == (backend, "run", str(run))
    saved = json.loads(next(out.glob(f"ceiling-{backend}-run-seed1.json")).read_text())
    assert [x for p in saved["points"] for x in p["goal"]] == pytest.approx(
        [x for goal in goals for x in goal]
    )
    assert [p["outcomes"] for p in saved["points"]] == [p["outcomes"] for p in own["points"]]
    assert (
        "its unperturbed goal grasped again at 2 of 2 grid points"
        in (out / "summary.md").read_text()
    )
    # Goals off the targets' own states are searched from as given, not from the own states.
    moved = [[goal[0] + 0.05, goal[1] - 0.1, goal[2] + 0.2] for goal in goals]
    run2 = _fake_run(tmp_path / "run2", backend, moved, grasped)
    report = json.loads((run2 / "report.json").read_text())
    del report["stage2"]["eval"][
        "without_perturbation"
    ]  # a report without that evaluation: no check
    (run2 / "report.json").write_text(json.dumps(report))
    assert (
        main(
            [
                "study",
                "ceiling",
                "--from",
                "run",
                "--run",
                str(run2),
                *grid,
                "--out",
                str(tmp_path / "m"),
            ]
        )
        == 0
    )
    capsys.readouterr()
    saved = json.loads(next((tmp_path / "m").glob("ceiling-*.json")).read_text())
    assert [x for p in saved["points"] for x in p["goal"]] == pytest.approx(
        [x for goal in moved for x in goal]
    )
    assert all(p["run_unperturbed_grasped"] is None for p in saved["points"])
    assert (
        "no evaluation without the perturbation to check"
        in (tmp_path / "m" / "summary.md").read_text()
    )


@pytest.mark.parametrize(
    "extra, message",
    [
        ([], "--from run: name the run folder with --run DIR"),
        (["--run", "RUN", "--backends", "ode"], "--backends: with --from run"),
        (["--run", "RUN", "--seeds", "2"], "--seeds: with --from run"),
        (
            ["--run", "RUN", "--set", "stage2.grid=[3,1,1]"],
            "the config's stage2.grid [3, 1, 1] has 3",
        ),
        (["--run", "MISSING"], "not a folder"),
        (["--run", "EMPTY"], "report.json"),
    ],
)
def test_the_ceiling_from_a_run_refuses_what_does_not_fit_it(tmp_path, capsys, extra, message):
    run = _fake_run(
        tmp_path / "run",
        g.physics.available_backends()[0],
        [[0, 0.7, 1.0], [0.1, 0.7, 1.0]],
        [False, False],
    )
    (tmp_path / "empty").mkdir()
    names = {
        "RUN": str(run),
        "MISSING": str(tmp_path / "missing"),
        "EMPTY": str(tmp_path / "empty"),
    }
    extra = [names.get(a, a) for a in extra]
    out = tmp_path / "out"
    assert main(["study", "ceiling", "--from", "run", *extra, "--out", str(out)]) == 2
    assert message in capsys.readouterr().err
    assert not out.exists()


def test_a_run_folder_belongs_to_the_ceiling_from_a_run_only(tmp_path, capsys):
    assert (
        main(
            [
                "study",
                "ceiling",
                "--from",
                "own",
                "--run",
                str(tmp_path),
                "--out",
                str(tmp_path / "o"),
            ]
        )
        == 2
    )
    assert "--run: only with --from run" in capsys.readouterr().err


def test_the_neighbour_choice_takes_the_neighbours_best_and_breaks_ties_to_the_first_tried():
    def point(yaw, outcomes):
        return {
            "motor_state": [yaw, 0.7, 1.0],
            "trials": [{"failure": "grasped" if ok else "dropped"} for ok in outcomes],
        }

    # Candidates in the order tried: A, B. Three points in a row along yaw.
    points = [
        point(0.0, [False, True]),  # neighbours' best is B (from the next): B grasps here, a hit
        point(0.3, [False, True]),  # A and B tie over both neighbours: A, which fails here
        point(0.6, [True, False]),
    ]  # neighbours' best is B: it fails here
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
    study = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "graspling",
            "study",
            "experiment",
            "--backends",
            "bullet",
            "--seeds",
            "1",
            "--processes",
            "1",
            "--out",
            str(out),
        ],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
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
