"""``graspling bench`` on a tiny experiment: the split adds up, the files are written, bad
input is refused before anything runs."""

import csv
import json

import graspling._graspling as g
import pytest
from graspling.cli import main
from test_experiment import tiny  # noqa: F401  (the fixture)

SMALL = [
    "--stage1-trials",
    "3",
    "--stage2-trials",
    "4",
    "--grid",
    "1,1,2",
    "--set",
    "stage1.eval_targets=2",
    "--set",
    "stage1.curve_targets=2",
]


def test_bench_splits_a_short_run_by_trial_kind_and_phase(backend, tiny, tmp_path, capsys):  # noqa: F811
    out = tmp_path / "results"
    assert (
        main(
            [
                "bench",
                "--backends",
                backend,
                "--config",
                str(tiny),
                *SMALL,
                "--out",
                str(out),
                "--json",
                "--quiet",
            ]
        )
        == 0
    )
    result = json.loads(capsys.readouterr().out)
    assert result["command"].startswith("graspling bench --backends " + backend)
    (b,) = result["backends"]
    assert b["backend"] == backend
    kinds = {k["kind"]: k for k in b["kinds"]}
    assert set(kinds) == {"stage 1 training", "stage 1 evaluation", "stage 2 training", "grid"}
    assert kinds["stage 1 training"]["trials"] == 3
    assert kinds["stage 2 training"]["trials"] == 4
    assert kinds["grid"]["trials"] == 4  # two points, with and without the perturbation
    for k in b["kinds"]:
        phases = k["build_ms"] + k["reach_ms"] + k["close_ms"] + k["test_ms"]
        assert 0 < phases <= k["wall_ms"] * (1 + 1e-9)
        assert 0 < k["engine_pct"] <= 100
        assert k["steps"] > 0 and k["steps_per_s"] > 0 and k["real_time_factor"] > 0
    # Stage 1 reaches have no closing or grasp test.
    assert kinds["stage 1 training"]["close_ms"] == 0 and kinds["stage 1 training"]["test_ms"] == 0
    for s in b["stages"]:
        assert 0 < s["trials_s"] <= s["wall_s"]
        assert s["learning_s"] >= 0
    assert b["io_s"] > 0
    (md,) = out.glob("bench-*.md")
    (table,) = out.glob("bench-*.csv")
    assert "| " + backend + " | stage 2 training | 4 |" in md.read_text()
    rows = list(csv.DictReader(table.open()))
    assert [r["kind"] for r in rows] == [k["kind"] for k in b["kinds"]]


def test_bench_refuses_bad_input_before_running(tmp_path, capsys):
    out = tmp_path / "results"
    assert main(["bench", "--set", "stage2.trails=3", "--out", str(out)]) == 2
    assert "stage2.trails" in capsys.readouterr().err
    assert main(["bench", "--stage2-trials", "1", "--out", str(out)]) == 2
    assert "--stage2-trials" in capsys.readouterr().err
    assert main(["bench", "--backends", "nosuch", "--out", str(out)]) == 2
    capsys.readouterr()
    assert main(["bench", "--build-dir", str(tmp_path), "--out", str(out)]) == 2
    assert "bench_physics" in capsys.readouterr().err
    assert not out.exists()


def test_bench_profile_without_perf_is_refused_before_running(tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("PATH", str(tmp_path))  # no perf on it
    out = tmp_path / "results"
    assert main(["bench", "--profile", "--out", str(out)]) == 2
    assert "needs Linux perf" in capsys.readouterr().err
    assert not out.exists()


def test_the_timing_splits_are_in_report_json():
    # The keys the bench reads (docs/experiment_report.md), bound on the trial result too.
    assert {"build", "reach", "close", "test"} <= set(dir(g.experiment.TrialCost))
    assert {"wall", "engine", "steps"} <= set(dir(g.experiment.PhaseCost))
    assert hasattr(g.physics.World, "engine_time")


def test_the_pad_table_reads_bench_touch_json():
    from graspling.bench import markdown, pad_table

    report = {
        "benchmarks": [
            {
                "name": "Reach/bullet/0/iterations:3/real_time",
                "label": "no_pads",
                "items_per_second": 9000.0,
                "run_type": "iteration",
            },
            {
                "name": "Reach/bullet/1/iterations:3/real_time",
                "label": "pads_live",
                "items_per_second": 600.0,
                "run_type": "iteration",
            },
            {
                "name": "Reach/bullet/2/iterations:3/real_time",
                "label": "pads_sleeping",
                "items_per_second": 6000.0,
                "run_type": "iteration",
            },
            {
                "name": "Grasp/bullet/1/iterations:2/real_time",
                "label": "pads_live",
                "items_per_second": 500.0,
                "run_type": "iteration",
            },
            {
                "name": "Grasp/bullet/1/iterations:2/real_time_mean",
                "label": "pads_live",
                "items_per_second": 1.0,
                "run_type": "aggregate",
            },
            {
                "name": "TouchReadout/bullet",
                "real_time": 40.0,
                "time_unit": "us",
                "run_type": "iteration",
            },
        ]
    }
    rows = pad_table(report)
    assert [(r["backend"], r["workload"]) for r in rows] == [
        ("bullet", "grasp"),
        ("bullet", "reach"),
    ]
    grasp, reach = rows
    assert reach["no_pads"] == 9000 and reach["pads_live"] == 600 and reach["pads_sleeping"] == 6000
    assert grasp["pads_live"] == 500 and "no_pads" not in grasp  # the aggregate row is not a run
    assert grasp["readout_us"] == pytest.approx(40.0)
    assert grasp["readout_share_pct"] == pytest.approx(100 * 40e-6 * 500)  # 2 % of a 2 ms step
    assert reach["readout_share_pct"] is None
    text = markdown(
        {"date": "d", "command": "c", "version": "v", "overrides": [], "backends": [], "pads": rows}
    )
    assert "| bullet | reach | 9000 | 600 | 6000 | 40.0 | — |" in text


# perf script text (-F comm,ip,sym,dso with call graphs), leaf first, one sample per block.
_PERF_TEXT = """\
python3
\t7f01 btSequentialImpulseConstraintSolver::solveSingleIteration+0x10 (/usr/lib/libBulletDynamics.so.3.24)
\t7f02 graspling::bullet::BulletWorld::do_step (/x/libgraspling_bullet.so)
\t7f03 graspling::physics::World::step (/x/libgraspling_core.so)
\t7f04 graspling::experiment::run_trial (/x/libgraspling_core.so)
\t7f05 graspling::experiment::Stage1::attempt (/x/libgraspling_core.so)

python3
\t7f01 btCollisionWorld::updateSingleAabb (/usr/lib/libBulletCollision.so.3.24)
\t7f02 graspling::bullet::BulletWorld::do_set_body_pose (/x/libgraspling_bullet.so)
\t7f04 graspling::experiment::run_trial (/x/libgraspling_core.so)
\t7f05 graspling::experiment::Stage1::attempt (/x/libgraspling_core.so)

python3
\t7f01 __sin_fma (/usr/lib/x86_64-linux-gnu/libm.so.6)
\t7f02 Eigen::QuaternionBase<Eigen::Quaternion<double, 0> >::_transformVector (inlined)
\t7f03 graspling::body::FingerPads::carry (/x/libgraspling_core.so)
\t7f04 graspling::experiment::run_trial (/x/libgraspling_core.so)
\t7f05 graspling::experiment::Stage1::attempt (/x/libgraspling_core.so)

python3
\t7f01 btMatrix3x3::getRotation (inlined)
\t7f02 graspling::bullet::BulletWorld::do_read_body_states (/x/libgraspling_bullet.so)
\t7f04 graspling::experiment::run_grasp_trial (/x/libgraspling_core.so)
\t7f05 graspling::experiment::Stage2::evaluate (/x/libgraspling_core.so)

python3
\t7f01 graspling::learn::Mlp::train (/x/libgraspling_core.so)
\t7f05 graspling::experiment::Stage1::attempt (/x/libgraspling_core.so)

python3
\t7f01 _PyEval_EvalFrameDefault (/usr/lib/libpython3.11.so)
"""


def test_perf_split_sorts_trial_samples_by_kind_and_whose_code():
    from graspling.perf_split import split_trials

    s = split_trials(_PERF_TEXT)
    assert s["samples"] == 6 and s["outside_trials"] == 2  # the learning and the Python samples
    kinds = {k["kind"]: k for k in s["kinds"]}
    assert set(kinds) == {"stage 1 training", "grid"}
    s1 = kinds["stage 1 training"]
    # One sample in the step, one in Bullet called outside it, one in graspling's carry (a libm
    # leaf under inlined Eigen counts for its graspling caller).
    assert s1["samples"] == 3
    assert s1["engine step"] == pytest.approx(100 / 3)
    assert s1["engine outside the step"] == pytest.approx(100 / 3)
    assert s1["graspling"] == pytest.approx(100 / 3)
    # Bullet's header math inlined into the backend is the engine's.
    assert kinds["grid"]["engine outside the step"] == 100


def test_the_bench_profile_table_and_csv_carry_the_split(tmp_path):
    from graspling.bench import markdown, with_profile, write_csv

    kinds = [
        {
            "kind": "stage 1 training",
            "trials": 2,
            "wall_ms": 100.0,
            "build_ms": 1.0,
            "reach_ms": 99.0,
            "close_ms": 0.0,
            "test_ms": 0.0,
            "engine_pct": 90.0,
            "steps": 1000,
            "steps_per_s": 10000.0,
            "real_time_factor": 10.0,
        }
    ]
    split = {
        "kinds": [
            {
                "kind": "stage 1 training",
                "samples": 400,
                "engine step": 88.0,
                "engine outside the step": 7.5,
                "graspling": 4.5,
            }
        ]
    }
    result = {
        "date": "d",
        "command": "c",
        "version": "v",
        "overrides": [],
        "backends": [
            {"backend": "ode", "kinds": with_profile(kinds, split), "stages": [], "io_s": 0.0}
        ],
    }
    assert "| ode | stage 1 training | 400 | 88.0 | 7.5 | 4.5 |" in markdown(result)
    write_csv(result, tmp_path / "b.csv")
    rows = list(csv.DictReader(open(tmp_path / "b.csv")))
    assert rows[0]["graspling_pct"] == "4.5" and rows[0]["profile_samples"] == "400"
    # Without a profile the columns are empty and the table is left out.
    plain = with_profile([dict(kinds[0])], None)
    assert plain[0]["graspling_pct"] is None
    result["backends"][0]["kinds"] = plain
    assert "engine outside the step %" not in markdown(result)
