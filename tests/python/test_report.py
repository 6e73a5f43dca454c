"""Tests of graspling.report (figures, report.md, compare) on synthetic report.json dicts.

report.py is loaded from the source tree by path rather than imported from the installed
package: it is pure Python with no engine behind it, so its tests need no rebuild, and they
test this checkout's copy even while the installed package is an older build without it.
"""

import importlib.util
import json
import math
import random
import statistics
import struct
import sys
from pathlib import Path

import pytest

_SOURCE = Path(__file__).resolve().parents[2] / "bindings" / "python" / "graspling" / "report.py"
_spec = importlib.util.spec_from_file_location("graspling_report_under_test", _SOURCE)
report = importlib.util.module_from_spec(_spec)
sys.modules[_spec.name] = report  # dataclasses look their module up here
_spec.loader.exec_module(report)

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def make_report(
    backend="bullet",
    seed=1,
    touch=0.6,
    miss=(12.0, 4.0),
    grasp=0.45,
    grasp0=0.2,
    stage2=True,
    n1=30,
    grid=(7, 1, 7),
):
    """A report.json dict valid per docs/experiment_report.md, with made-up numbers."""
    rng = random.Random(seed)
    points1 = []
    for i in range(n1):
        motor = [rng.uniform(-0.6, 0.9), rng.uniform(0.2, 1.2), rng.uniform(0.3, 2.4)]
        touched = i < round(touch * n1)
        points1.append(
            {
                "target": [0.3, 0.1 * i, 0.2],
                "motor": motor,
                "goal": [c + rng.gauss(0, 0.05) for c in motor],
                "touched": touched,
                "closest_cm": 0.0 if touched else miss[0],
                "end": "touched" if touched else "settled",
            }
        )
    r = {
        "format": "graspling-experiment-report",
        "format_version": 1,
        "graspling_version": "0.1.0",
        "backend": backend,
        "seed": seed,
        "status": "complete" if stage2 else "partial",
        "config": {"seed": seed, "stage1": {"trials": 300}, "stage2": {"trials": 300}},
        "stage1": {
            "trials": 300,
            "rewarded_trials": 41,
            "failed_trials": 3,
            "learning_curve": [
                {"trial": t, "rmse_cm": 40.0 - 0.1 * t, "success_rate": t / 600}
                for t in range(0, 301, 50)
            ],
            "eval": {
                "n": n1,
                "touched": round(touch * n1),
                "touch_success_rate": touch,
                "failed": 1,
                "touched_then_failed": 0,
                "rmse_cm": 9.87,
                "miss_distance_cm": {"mean": miss[0], "sd": miss[1], "n": n1 - round(touch * n1)},
                "points": points1,
            },
            "wall_s": 35.2,
        },
        "paper": {
            "stage1": {"touch_success_rate": 0.76, "miss_distance_cm": {"mean": 3.5, "sd": 1.3}},
            "stage2": {
                "grasp_success_rate": None,
                "note": "the paper reports Stage 2 only as figures 5a, 5b",
            },
        },
        "timing": {
            "wall_s": 300.1 if stage2 else 40.0,
            "sim_steps": 1234567,
            "stage1_wall_s": 35.2,
            "stage2_wall_s": 250.0,
            "threads": 2,
        },
    }
    if not stage2:
        return r

    def grid_points(rate, perturbed):
        pts = []
        ny, npitch, ne = grid
        for i in range(ny * npitch * ne):
            yaw, pitch, elbow = (
                -0.6 + 0.2 * (i % ny),
                0.7 + 0.1 * ((i // ny) % npitch),
                0.6 + 0.25 * (i // (ny * npitch)),
            )
            grasped = i < round(rate * ny * npitch * ne)
            pert = (
                [0.1 * math.sin(yaw), 0.05 * math.cos(elbow), -0.1 * yaw]
                if perturbed
                else [0.0, 0.0, 0.0]
            )
            pts.append(
                {
                    "target": [0.3, 0.0, 0.2],
                    "motor": [yaw, pitch, elbow],
                    "goal": [yaw, pitch, elbow],
                    "perturbation": pert,
                    "grasped": grasped,
                    "opposition": grasped or i % 2 == 0,
                    "touched": True,
                    "end": "grasped" if grasped else "touched",
                }
            )
        return pts

    n2 = grid[0] * grid[1] * grid[2]
    r["stage2"] = {
        "trials": 300,
        "rewarded_trials": 120,
        "opposition_trials": 90,
        "stable_trials": 30,
        "failed_trials": 4,
        "learning_curve": [
            {"trial": 0, "grasp_success_rate": 0.1, "opposition_touch_rate": 0.3},
            {"trial": 300, "grasp_success_rate": grasp, "opposition_touch_rate": 0.7},
        ],
        "eval": {
            "n": n2,
            "grasp_success_rate": grasp,
            "opposition_touch_rate": 0.7,
            "touch_rate": 0.9,
            "points": grid_points(grasp, True),
            "without_perturbation": {
                "n": n2,
                "grasp_success_rate": grasp0,
                "opposition_touch_rate": 0.5,
                "touch_rate": 0.9,
                "points": grid_points(grasp0, False),
            },
        },
        "wall_s": 250.0,
    }
    return r


def png_size(path):
    data = Path(path).read_bytes()
    assert data[:8] == PNG_SIGNATURE, f"{path} is not a PNG"
    width, height = struct.unpack(">II", data[16:24])
    return width, height


def test_write_figures_draws_the_four_paper_figures(tmp_path):
    paths = report.write_figures(make_report(), tmp_path)
    assert [p.name for p in paths] == ["fig4a.png", "fig4b.png", "fig5a.png", "fig5b.png"]
    for p in paths:
        w, h = png_size(p)
        assert 400 <= w <= 3000 and 300 <= h <= 3000, (p.name, w, h)
        assert p.stat().st_size > 10_000  # something drawn, not a blank canvas


def test_stage2_grid_with_several_pitch_levels_gets_a_panel_each(tmp_path):
    one = png_size(report.write_figures(make_report(grid=(3, 1, 3)), tmp_path / "one")[2])
    three = png_size(report.write_figures(make_report(grid=(3, 3, 3)), tmp_path / "three")[2])
    assert three[0] > 2 * one[0]  # fig5a: three panels side by side


def test_partial_report_without_stage2_skips_its_figures_and_says_so(tmp_path):
    r = make_report(stage2=False)
    paths = report.write_figures(r, tmp_path)
    assert [p.name for p in paths] == ["fig4a.png", "fig4b.png"]
    assert not (tmp_path / "fig5a.png").exists()
    assert set(report.skipped_figures(r)) == {"fig5a.png", "fig5b.png"}
    md = report.write_markdown(r, tmp_path, paths).read_text()
    assert "fig5a.png: not drawn — no Stage 2" in md and "](fig5a.png)" not in md
    assert "not complete" in md


def test_empty_report_draws_nothing_and_still_writes_markdown(tmp_path):
    r = {
        "backend": "ode",
        "seed": 3,
        "status": "partial",
        "stage1": {"learning_curve": [], "eval": {"points": []}},
    }
    assert report.write_figures(r, tmp_path) == []
    md = report.write_markdown(r, tmp_path, []).read_text()
    assert "# graspling experiment: ode, seed 3" in md and "fig4a.png: not drawn" in md


def test_markdown_sets_our_numbers_beside_the_papers(tmp_path):
    r = make_report(touch=0.6, miss=(12.34, 4.56), grasp=0.45, grasp0=0.2)
    md = report.write_markdown(r, tmp_path, report.write_figures(r, tmp_path)).read_text()
    assert (tmp_path / "report.md").is_file()
    for s in ("bullet", "seed 1", "0.1.0", "complete"):  # identity
        assert s in md
    assert "| Stage 1 touch success (held-out) | 60.0 % | 76.0 % |" in md
    assert (
        "| Stage 1 misses: closest approach, mean ± SD | 12.34 ± 4.56 cm | 3.50 ± 1.30 cm |" in md
    )
    assert (
        "| Stage 2 grasp success, with perturbation | 45.0 % | not reported (Fig. 5 only) |" in md
    )
    assert "| Stage 2 grasp success, without perturbation | 20.0 % |" in md
    assert "Stage 2 opposition touches, with perturbation | 70.0 %" in md
    assert "paper gives no Stage 2 numbers" in md
    assert "| 250 | 15.00 cm | 41.7 % |" in md  # the learning curve table (trial 250: 40 − 25 cm)
    assert "300.1 s" in md and "1,234,567" in md  # timing
    for name in ("fig4a.png", "fig4b.png", "fig5a.png", "fig5b.png"):
        assert f"]({name})" in md  # relative links
    assert "graspling experiment --backend bullet --seed 1 --config config.json --out" in md


def test_compare_gives_mean_and_sd_per_backend():
    touches = {"bullet": [0.5, 0.6, 0.7], "ode": [0.4, 0.8]}
    reports = [
        make_report(backend=b, seed=i + 1, touch=t, miss=(10.0 + i, 3.0), n1=10)
        for b, ts in touches.items()
        for i, t in enumerate(ts)
    ]
    reports.append(make_report(backend="ode", seed=9, touch=0.9, miss=(15.0, 3.0), stage2=False))
    table = report.compare(reports)
    row = next(line for line in table.splitlines() if line.startswith("| Stage 1 touch success"))
    cells = [c.strip() for c in row.strip("|").split("|")]
    assert (
        cells[1] == f"60.0 ± {100 * statistics.stdev([0.5, 0.6, 0.7]):.1f} %"
    )  # bullet: 60.0 ± 10.0
    assert (
        cells[2] == f"70.0 ± {100 * statistics.stdev([0.4, 0.8, 0.9]):.1f} %"
    )  # ode, partial run included
    assert cells[3] == "76.0 %"
    miss = next(line for line in table.splitlines() if "closest approach, mean" in line)
    sd_ode = statistics.stdev([10.0, 11.0, 15.0])
    assert (
        f"| 11.00 ± 1.00 cm | 12.00 ± {sd_ode:.2f} cm | 3.50 cm |" in miss
    )  # bullet 10, 11, 12; ode 10, 11, 15
    grasp = next(line for line in table.splitlines() if "grasp success, with perturbation" in line)
    assert "45.0 ± 0.0 % (n=2)" in grasp  # the partial ode run has no Stage 2
    header = table.splitlines()[0]
    assert "bullet (n=3; seeds 1, 2, 3)" in header and "ode (n=3; seeds 1, 2, 9)" in header
    assert "ode seed 9" in table  # flagged as partial


def test_compare_of_one_run_shows_its_values():
    table = report.compare([make_report(touch=0.5)])
    assert "| Stage 1 touch success (held-out) | 50.0 % | 76.0 % |" in table


def test_find_reports_accepts_run_folders_and_folders_of_runs(tmp_path):
    for name in ("bullet-seed1", "ode-seed1"):
        (tmp_path / "runs" / name).mkdir(parents=True)
        (tmp_path / "runs" / name / "report.json").write_text(json.dumps(make_report()))
    assert len(report.find_reports([tmp_path / "runs"])) == 2
    assert len(report.find_reports([tmp_path / "runs" / "ode-seed1"])) == 1
    assert report.load(tmp_path / "runs" / "ode-seed1")["backend"] == "bullet"
    with pytest.raises(FileNotFoundError, match="nowhere"):
        report.find_reports([tmp_path / "nowhere"])


def test_markdown_shows_how_far_the_grid_goals_are_from_the_targets_own_states(tmp_path):
    r = make_report(grid=(3, 1, 3))
    offsets = [(0.1, -0.2, 0.3), (0.3, 0.0, 0.1)]  # alternate between two offsets
    for i, p in enumerate(r["stage2"]["eval"]["points"]):
        p["goal"] = [m + o for m, o in zip(p["motor"], offsets[i % 2])]
    err = report.goal_error(r["stage2"]["eval"]["points"])
    n_a, n_b = 5, 4  # 9 points: offsets a at even indices, b at odd
    mean_yaw = (0.1 * n_a + 0.3 * n_b) / 9
    assert err[0][0] == pytest.approx(mean_yaw)
    assert err[0][1] == pytest.approx(statistics.pstdev([0.1] * n_a + [0.3] * n_b))
    assert err[2][0] == pytest.approx((0.3 * n_a + 0.1 * n_b) / 9)
    md = report.write_markdown(r, tmp_path, []).read_text()
    assert "## Reach goals at the grid" in md
    assert f"| mean (rad) | {mean_yaw:+.3f} |" in md
    # A report without Stage 2 has no such section.
    md1 = report.write_markdown(make_report(stage2=False), tmp_path / "s1", []).read_text()
    assert "Reach goals at the grid" not in md1


def test_goal_scale_is_the_slope_of_the_goals_on_the_targets_own_states(tmp_path):
    r = make_report(grid=(3, 3, 3))
    pts = r["stage2"]["eval"]["points"]
    middle = [sum(p["motor"][d] for p in pts) / len(pts) for d in range(3)]
    # goals drawn 30 % of the way to the middle in yaw, none in pitch, past it in elbow, plus a
    # constant offset (which leaves the slope alone)
    factors = (0.7, 1.0, 1.2)
    for p in pts:
        p["goal"] = [c + f * (m - c) + 0.05 for m, c, f in zip(p["motor"], middle, factors)]
    assert report.goal_scale(pts) == pytest.approx(list(factors))
    # a DOF the points do not vary in has no slope; fewer than 3 points, no scale at all
    flat = [{"motor": [0.1 * i, 0.5, 1.0], "goal": [0.05 * i, 0.4, 1.1]} for i in range(4)]
    assert report.goal_scale(flat) == [pytest.approx(0.5), None, None]
    assert report.goal_scale(flat[:2]) is None
    # Stage 1's held-out targets get their own row, from their own points
    for p in r["stage1"]["eval"]["points"]:
        p["goal"] = [0.8 * m for m in p["motor"]]
    md = report.write_markdown(r, tmp_path, []).read_text()
    assert "| scale at the grid (final network) | 0.70 | 1.00 | 1.20 |" in md
    assert "| scale at Stage 1's held-out targets (after Stage 1) | 0.80 | 0.80 | 0.80 |" in md


def test_markdown_says_where_a_two_part_stage2_starts_teaching_the_perturbation(tmp_path):
    r = make_report()
    r["config"]["stage2"]["reach_phase"] = 150
    md = report.write_markdown(r, tmp_path / "two", []).read_text()
    assert "first 150 trials teach only the reach network" in md
    assert "learning shows after trial 150" in md
    # One part (the paper's, reach_phase 0 or absent): no such note.
    r["config"]["stage2"]["reach_phase"] = 0
    assert (
        "teach only the reach network"
        not in report.write_markdown(r, tmp_path / "one", []).read_text()
    )
    del r["config"]["stage2"]["reach_phase"]
    assert (
        "teach only the reach network"
        not in report.write_markdown(r, tmp_path / "old", []).read_text()
    )
