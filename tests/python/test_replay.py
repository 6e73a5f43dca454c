"""``graspling study replay``: a run's Stage 2 perturbation items replayed offline through the
learner, once per weight seed; which rows it learns from, that it is deterministic, that the
learning-rate factor enters as Stage 2 applies it, its refusals, and a real run's files."""

import csv
import json
from pathlib import Path

import graspling._graspling as g
import pytest
from graspling import replay
from graspling.cli import main
from test_experiment import experiment, tiny_config, write_config

HEADER = (
    "stage,phase,index,target_x,target_y,target_z,motor_yaw,motor_pitch,motor_elbow,goal_yaw,goal_pitch,"
    "goal_elbow,pert_yaw,pert_pitch,pert_elbow,end,touched,opposition,grasped,best_reward,closest_cm,steps,"
    "wall_s,build_s,reach_s,close_s,test_s,engine_s"
).split(",")


def fake_run(folder: Path, reach_phase: int = 2, n: int = 12, **stage2) -> Path:
    """A run folder with Stage 2 training rows (every third one grasped, one failed, one a
    touch only), a 2-point grid evaluation and a config."""
    folder.mkdir(parents=True)
    cfg = json.loads(g.experiment.ExperimentConfig().to_json())
    cfg["stage2"].update({"reach_phase": reach_phase, "trials": n, **stage2})
    (folder / "config.json").write_text(json.dumps(cfg))
    rows = []
    for i in range(n):
        grasped = i % 3 == 0
        end = "failed" if i == 9 else ("grasped" if grasped else "no_opposition")
        row = dict.fromkeys(HEADER, "0")
        row.update(
            {
                "stage": "2",
                "phase": "train",
                "index": str(i),
                "end": end,
                "grasped": "1" if grasped else "0",
                "best_reward": "0.5" if i == 4 else "0",
                "goal_yaw": f"{0.1 * (i % 4) - 0.15:.17g}",
                "goal_pitch": f"{0.5 + 0.05 * i:.17g}",
                "goal_elbow": f"{1.2 + 0.03 * i:.17g}",
                "pert_yaw": "0.1",
                "pert_pitch": f"{-0.4 + 0.1 * (i % 5):.17g}",
                "pert_elbow": "0.5",
            }
        )
        rows.append(row)
    rows.insert(
        0,
        {
            **dict.fromkeys(HEADER, "0"),
            "stage": "1",
            "phase": "train",
            "index": "0",
            "grasped": "1",
        },
    )
    with open(folder / "trials.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=HEADER)
        w.writeheader()
        w.writerows(rows)
    points = [
        {"goal": [0.0, 0.7, 1.3], "perturbation": [0.1, -0.2, 0.5], "grasped": True},
        {"goal": [0.2, 0.9, 1.5], "perturbation": [0.0, 0.0, 0.0], "grasped": False},
    ]
    (folder / "report.json").write_text(json.dumps({"stage2": {"eval": {"points": points}}}))
    return folder


def run_replay(run: Path, out: Path, *extra: str) -> dict:
    assert main(["study", "replay", "--run", str(run), "--out", str(out), *extra]) == 0
    return json.loads((out / "replay.json").read_text())


def test_a_replay_learns_from_the_rows_stage_2_learns_from_and_is_deterministic(tmp_path):
    run = fake_run(tmp_path / "run")
    a = run_replay(run, tmp_path / "a", "--seeds", "1-3")
    # Grasped rows from reach_phase (2) on, the failed row 9 left out: 3 and 6 (0 is in the reach part).
    assert a["items"] == 2 and a["trials"] == 12
    assert sorted(a["choices"]) == ["1", "2", "3"]
    assert all(len(c) == 2 for c in a["choices"].values())
    b = run_replay(run, tmp_path / "b", "--seeds", "1-3")
    assert a["choices"] == b["choices"]  # the same seeds, the same choices
    assert a["choices"]["1"] != a["choices"]["2"]  # other starting weights, other choices
    # A lower min_reward adds the touch (row 4, reward 0.5).
    c = run_replay(run, tmp_path / "c", "--seeds", "1-2", "--set", "stage2.min_reward=0.4")
    assert c["items"] == 3
    assert (
        "Replay of a run's Stage 2 perturbation items"
        in (tmp_path / "a" / "summary.md").read_text()
    )


def test_the_learning_rate_factor_scales_the_rate_as_stage_2_does(tmp_path):
    run = fake_run(tmp_path / "run")
    plain = run_replay(run, tmp_path / "p", "--seeds", "1-2")
    halved = run_replay(
        run,
        tmp_path / "h",
        "--seeds",
        "1-2",
        "--set",
        "stage2.train.learning_rate=0.2",
        "--set",
        "stage2.learning_rate_factor.initial=0.5",
    )
    assert halved["choices"] == plain["choices"]  # 0.2 x 0.5 is 0.1 to the bit
    decayed = run_replay(
        run,
        tmp_path / "d",
        "--seeds",
        "1-2",
        "--set",
        "stage2.learning_rate_factor.shape=exponential",
        "--set",
        "stage2.learning_rate_factor.final_value=0.01",
        "--set",
        "stage2.learning_rate_factor.time_constant=1",
    )
    assert decayed["choices"] != plain["choices"]


def test_what_a_replay_cannot_use_is_refused_by_name(tmp_path, capsys):
    run = fake_run(tmp_path / "run")
    cases = [
        (["--run", str(tmp_path / "nowhere")], "not a folder"),
        (["--run", str(run), "--seeds", "1"], "at least two weight seeds"),
        (["--run", str(run), "--apart", "0.1,0.3"], "--apart"),
        (["--run", str(run), "--set", "stage2.perturbation_rule=outcomes"], "rewarded_choices"),
        (["--run", str(run), "--set", "stage2.min_reward=100"], "nothing to replay"),
        (["--run", str(run), "--set", "stage2.nonsense=1"], "stage2.nonsense"),
    ]
    for args, message in cases:
        assert main(["study", "replay", *args, "--out", str(tmp_path / "out")]) == 2, args
        assert message in capsys.readouterr().err, args
    empty = tmp_path / "empty"
    empty.mkdir()
    (empty / "config.json").write_text(g.experiment.ExperimentConfig().to_json())
    (empty / "trials.csv").write_text(",".join(HEADER) + "\n")
    assert main(["study", "replay", "--run", str(empty), "--out", str(tmp_path / "out")]) == 2
    assert "no Stage 2 training trials" in capsys.readouterr().err
    assert not (tmp_path / "out").exists()  # nothing written for a refused replay


def test_a_real_runs_files_replay(tmp_path):
    backend = g.physics.available_backends()[0]
    config = write_config(tmp_path, tiny_config())
    assert experiment(backend, config, tmp_path / "run") == 0
    r = run_replay(tmp_path / "run", tmp_path / "replay", "--seeds", "1-2")
    report = json.loads((tmp_path / "run" / "report.json").read_text())
    assert all(len(c) == report["stage2"]["eval"]["n"] for c in r["choices"].values())
    assert r["trials"] == report["stage2"]["trials"]
    # As many items as Stage 2's perturbation part logged (the tiny config learns from any touch).
    learnt = sum(
        1
        for row in csv.DictReader(open(tmp_path / "run" / "trials.csv"))
        if row["stage"] == "2"
        and row["phase"] == "train"
        and int(row["index"]) >= report["config"]["stage2"]["reach_phase"]
        and row["end"] not in ("failed", "unseen")
        and (
            row["grasped"] == "1"
            or float(row["best_reward"]) >= report["config"]["stage2"]["min_reward"]
        )
    )
    assert r["items"] == learnt


def test_the_comparison_counts_what_it_says():
    own = [[0.0, 0.0, 0.0], [0.1, 0.5, -0.5], [0.0, -0.9, 0.9]]
    grasped = [True, True, False]
    choices = {
        1: [[0.0, 0.0, 0.0], [0.1, 0.5, -0.5], [0.0, -0.9, 0.9]],  # the run's own
        2: [[0.05, 0.2, 0.0], [0.1, -0.5, -0.5], [0.0, -0.9, 0.9]],  # point 1 one rad off in pitch
    }
    c = replay.compare(choices, own, grasped, [0.1, 0.3, 0.3])
    assert c["between_replays_rad"] == pytest.approx([0.05 / 3, 1.2 / 3, 0.0])
    assert c["split_points"] == pytest.approx(
        1 / 3
    )  # point 0 is within 0.1 / 0.3 / 0.3, point 1 not
    assert c["to_run_rad"] == pytest.approx([0.025 / 3, 0.6 / 3, 0.0])
    assert c["run_grasped_points"] == 2
    assert c["keeps_run_grasps"] == pytest.approx(
        (1.0 + 0.5) / 2
    )  # seed 1 keeps both, seed 2 one of two
