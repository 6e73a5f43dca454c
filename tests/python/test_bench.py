"""``graspling bench`` on a tiny experiment: the split adds up, the files are written, bad
input is refused before anything runs."""

import csv
import json

import pytest

import graspling._graspling as g
from graspling.cli import main

from test_experiment import tiny  # noqa: F401  (the fixture)

SMALL = ["--stage1-trials", "3", "--stage2-trials", "4", "--grid", "1,1,2",
         "--set", "stage1.eval_targets=2", "--set", "stage1.curve_targets=2"]


def test_bench_splits_a_short_run_by_trial_kind_and_phase(backend, tiny, tmp_path, capsys):  # noqa: F811
    out = tmp_path / "results"
    assert main(["bench", "--backends", backend, "--config", str(tiny), *SMALL, "--out", str(out), "--json",
                 "--quiet"]) == 0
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


def test_the_timing_splits_are_in_report_json():
    # The keys the bench reads (docs/experiment_report.md), bound on the trial result too.
    assert {"build", "reach", "close", "test"} <= set(dir(g.TrialCost))
    assert {"wall", "engine", "steps"} <= set(dir(g.PhaseCost))
    assert hasattr(g.World, "engine_time")


def test_the_pad_table_reads_bench_touch_json():
    from graspling.bench import markdown, pad_table
    report = {"benchmarks": [
        {"name": "Reach/bullet/0/iterations:3/real_time", "label": "no_pads", "items_per_second": 9000.0,
         "run_type": "iteration"},
        {"name": "Reach/bullet/1/iterations:3/real_time", "label": "pads_live", "items_per_second": 600.0,
         "run_type": "iteration"},
        {"name": "Reach/bullet/2/iterations:3/real_time", "label": "pads_sleeping", "items_per_second": 6000.0,
         "run_type": "iteration"},
        {"name": "Grasp/bullet/1/iterations:2/real_time", "label": "pads_live", "items_per_second": 500.0,
         "run_type": "iteration"},
        {"name": "Grasp/bullet/1/iterations:2/real_time_mean", "label": "pads_live", "items_per_second": 1.0,
         "run_type": "aggregate"},
        {"name": "TouchReadout/bullet", "real_time": 40.0, "time_unit": "us", "run_type": "iteration"},
    ]}
    rows = pad_table(report)
    assert [(r["backend"], r["workload"]) for r in rows] == [("bullet", "grasp"), ("bullet", "reach")]
    grasp, reach = rows
    assert reach["no_pads"] == 9000 and reach["pads_live"] == 600 and reach["pads_sleeping"] == 6000
    assert grasp["pads_live"] == 500 and "no_pads" not in grasp  # the aggregate row is not a run
    assert grasp["readout_us"] == pytest.approx(40.0)
    assert grasp["readout_share_pct"] == pytest.approx(100 * 40e-6 * 500)  # 2 % of a 2 ms step
    assert reach["readout_share_pct"] is None
    text = markdown({"date": "d", "command": "c", "version": "v", "overrides": [], "backends": [], "pads": rows})
    assert "| bullet | reach | 9000 | 600 | 6000 | 40.0 | — |" in text
