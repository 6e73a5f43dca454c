"""End-to-end tests of ``graspling experiment`` and ``graspling compare`` on a tiny experiment."""

import json
import struct
from pathlib import Path

import graspling._graspling as g
import pytest
from graspling.cli import main

FIGURES = ("fig4a.png", "fig4b.png", "fig5a.png", "fig5b.png")
RUNNER_FILES = ("report.json", "trials.csv", "config.json", "checkpoint.bin")

# The keys report.json must have (docs/experiment_report.md).
REPORT_KEYS = (
    "backend",
    "seed",
    "config",
    "status",
    "stage1.trials",
    "stage1.eval.n",
    "stage1.eval.touch_success_rate",
    "stage1.eval.miss_distance_cm.mean",
    "stage1.eval.miss_distance_cm.sd",
    "stage1.learning_curve",
    "stage2.trials",
    "stage2.eval.n",
    "stage2.eval.grasp_success_rate",
    "stage2.eval.opposition_touch_rate",
    "stage2.eval.without_perturbation.grasp_success_rate",
    "timing.wall_s",
    "timing.sim_steps",
    "timing.stage1_learning_s",
    "timing.stage2_learning_s",
    "timing.io_s",
)

# The tiny experiment: a few trials per stage, targets from a small region of motor space
# around the untrained network's goals (so a few noisy reaches touch and learning happens),
# short reaches. Keys as in ExperimentConfig().to_json() (docs/experiment.md).
STAGE1 = {"trials": 4, "eval_targets": 4, "curve_targets": 2, "curve_interval": 2}
STAGE2 = {"trials": 6, "reach_phase": 2, "curve_interval": 4}  # two parts; blocks of 4 and 2 trials
GRID = [2, 1, 2]
SMALL_REGION = {
    "motor_ranges": [[-0.15, 0.15], [0.55, 0.85], [1.15, 1.45], [0.0, 0.0]],
    "mean_distance": 0.11,
    "min_distance": 0.05,
    "arm_clearance": 0.05,
}


def tiny_config() -> dict:
    cfg = json.loads(g.experiment.ExperimentConfig().to_json())
    s1, s2 = cfg["stage1"], cfg["stage2"]
    s1.update(STAGE1)
    s1["trial"]["timeout"] = 1.5
    s1["noise"]["initial"] = 0.25
    s1["sampler"].update(SMALL_REGION)
    s1["arm"]["rest"] = list(g.body.ArmSpec().rest)  # the region lies around this start's reaches
    s2.update(STAGE2)
    s2["grid"] = GRID
    s2["reach_noise"] = 0.25
    s2["min_reward"] = 1e-6  # any touch trains the networks here, so a few trials learn
    s2["reach_min_reward"] = 0
    s2["trial"]["removal_timeout"] = 0.5
    return cfg


def write_config(tmp_path: Path, cfg: dict, name: str = "tiny.json") -> Path:
    path = tmp_path / name
    path.write_text(json.dumps(cfg, indent=2))
    return path


@pytest.fixture
def tiny(tmp_path) -> Path:
    return write_config(tmp_path, tiny_config())


def experiment(backend, config: Path, out: Path, *extra) -> int:
    return main(
        [
            "experiment",
            "--backend",
            backend,
            "--config",
            str(config),
            "--out",
            str(out),
            "--quiet",
            *extra,
        ]
    )


def get(d, path):
    for key in path.split("."):
        assert isinstance(d, dict) and key in d, f"report.json has no {path}"
        d = d[key]
    return d


def snapshot(folder: Path) -> dict:
    return {p.name: (p.stat().st_mtime_ns, p.read_bytes()) for p in sorted(folder.iterdir())}


def without_timing(node):
    """The report without what may differ between two equal runs: wall times."""
    if isinstance(node, dict):
        return {
            k: without_timing(v)
            for k, v in node.items()
            if k != "timing" and not k.endswith("wall_s")
        }
    if isinstance(node, list):
        return [without_timing(v) for v in node]
    return node


def trials_rows(folder: Path) -> list:
    """trials.csv without its wall-clock columns (wall_s, the phases' and the engine's)."""
    lines = (folder / "trials.csv").read_text().splitlines()
    header = lines[0].split(",")
    keep = [i for i, c in enumerate(header) if not c.endswith("_s")]
    return [[row.split(",")[i] for i in keep] for row in lines]


def test_experiment_writes_every_file_and_key(backend, tiny, tmp_path, capsys):
    out = tmp_path / "run"
    assert (
        main(
            [
                "experiment",
                "--backend",
                backend,
                "--config",
                str(tiny),
                "--seed",
                "3",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    text = capsys.readouterr().out
    assert "touch success" in text and str(out) in text  # the summary
    for name in RUNNER_FILES + FIGURES + ("report.md",):
        assert (out / name).is_file(), name
    for name in FIGURES:
        data = (out / name).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and min(struct.unpack(">II", data[16:24])) >= 300
    r = json.loads((out / "report.json").read_text())
    for key in REPORT_KEYS:
        get(r, key)
    assert r["backend"] == backend and r["seed"] == 3 and r["status"] == "complete"
    assert r["stage1"]["trials"] == STAGE1["trials"] and r["stage2"]["trials"] == STAGE2["trials"]
    assert r["stage1"]["eval"]["n"] == STAGE1["eval_targets"] == len(r["stage1"]["eval"]["points"])
    assert (
        r["stage2"]["eval"]["n"]
        == GRID[0] * GRID[1] * GRID[2]
        == len(r["stage2"]["eval"]["points"])
    )
    curve = r["stage1"]["learning_curve"]
    assert curve and all(set(p) >= {"trial", "rmse_cm"} for p in curve)
    assert curve[0]["trial"] == 0 and curve[-1]["trial"] == STAGE1["trials"]
    assert 0 <= r["stage1"]["eval"]["touch_success_rate"] <= 1 and r["timing"]["sim_steps"] > 0
    # Stage 2's learning curve: blocks of training trials covering all of them, each with its rates.
    curve2 = r["stage2"]["learning_curve"]
    assert [(p["trial"], p["trials"]) for p in curve2] == [(4, 4), (6, 2)]
    assert all(0 <= p["grasp_success_rate"] <= p["opposition_touch_rate"] <= 1 for p in curve2)
    assert (
        sum(round(p["opposition_touch_rate"] * p["trials"]) for p in curve2)
        == r["stage2"]["opposition_trials"]
    )
    assert json.loads((out / "config.json").read_text())["seed"] == 3
    # The config's solver iterations (0: the backend's) are reported as the number that ran.
    assert (
        r["config"]["stage1"]["trial"]["world"]["solver_iterations"]
        == {"bullet": 30, "ode": 20}[backend]
    )
    md = (out / "report.md").read_text()
    assert "76.0 %" in md and f"--backend {backend} --seed 3" in md
    # Learning changed the networks: Stage 1 trained the reach network after its touches,
    # Stage 2 both networks after its rewarded trials.
    nets = r["networks"]
    assert r["stage1"]["rewarded_trials"] >= 1 and r["stage2"]["rewarded_trials"] >= 1
    assert nets["reach_after_stage1"] != nets["reach_initial"]
    assert nets["reach_final"] != nets["reach_after_stage1"]
    assert nets["perturbation_final"] != nets["perturbation_initial"]


def test_resumed_run_matches_an_uninterrupted_one(backend, tiny, tmp_path, capsys):
    whole, parts = tmp_path / "whole", tmp_path / "parts"
    assert experiment(backend, tiny, whole) == 0
    # Interrupted twice: within Stage 1's training, then past it.
    assert experiment(backend, tiny, parts, "--stop-after", "2") == 0
    assert json.loads((parts / "report.json").read_text())["status"] == "partial"
    assert (parts / "checkpoint.bin").is_file() and (parts / "report.md").is_file()
    assert (
        experiment(backend, tiny, parts, "--resume", "--stop-after", str(STAGE1["trials"] + 2)) == 0
    )
    assert experiment(backend, tiny, parts, "--resume") == 0
    a, b = (json.loads((d / "report.json").read_text()) for d in (whole, parts))
    assert b["status"] == "complete"
    assert without_timing(b) == without_timing(a)
    assert trials_rows(parts) == trials_rows(whole)
    # compare over both: one backend, two runs, equal numbers so SD 0
    capsys.readouterr()
    assert main(["compare", str(whole), str(parts)]) == 0
    table = capsys.readouterr().out
    assert f"{backend} (n=2" in table and "touch success" in table


def test_batched_stage2_gives_the_same_run_on_any_threads_and_when_resumed(backend, tmp_path):
    cfg = tiny_config()
    cfg["stage2"]["batch"] = 4  # 6 trials: batches of 4 and 2
    cfg["threads"] = 2
    whole = tmp_path / "whole"
    assert experiment(backend, write_config(tmp_path, cfg, "two.json"), whole) == 0
    cfg["threads"] = 1
    one = write_config(tmp_path, cfg, "one.json")
    parts = tmp_path / "parts"
    # Stopped after Stage 2's first trial is due: the first batch runs whole, then it stops.
    assert experiment(backend, one, parts, "--stop-after", str(STAGE1["trials"] + 1)) == 0
    partial = json.loads((parts / "report.json").read_text())
    assert partial["status"] == "partial" and partial["stage2"]["trials"] == 4
    assert experiment(backend, one, parts, "--resume") == 0
    a, b = (json.loads((d / "report.json").read_text()) for d in (whole, parts))
    for r in (a, b):
        r["config"].pop("threads")
    assert without_timing(b) == without_timing(a)
    assert trials_rows(parts) == trials_rows(whole)


def test_phases_one_at_a_time_give_the_whole_run(backend, tmp_path):
    cfg = g.experiment.ExperimentConfig.from_json(json.dumps(tiny_config()))
    whole, parts = tmp_path / "whole", tmp_path / "parts"
    g.experiment.run_experiment(cfg, backend, _options(whole))
    run = g.experiment.Experiment(cfg, backend, _options(parts))
    assert run.phase == g.experiment.RunPhase.stage1_training
    with pytest.raises(g.PhaseError, match="train_stage2: the run stands at stage1_training"):
        run.train_stage2()
    assert run.train_stage1()
    assert (
        run.phase == g.experiment.RunPhase.stage1_eval
        and run.stage1.trials_done == STAGE1["trials"]
    )
    assert run.train_stage1()  # a phase already run: nothing
    assert run.stage1.trials_done == STAGE1["trials"]
    partial = json.loads(run.write_report())  # the run as it stands, and on with it
    assert partial["status"] == "partial"
    run.evaluate_stage1()
    with pytest.raises(g.PhaseError, match="evaluate_grid"):
        run.evaluate_grid(True)
    assert run.train_stage2()
    run.evaluate_grid(True)
    with pytest.raises(g.PhaseError, match=r"find_ceiling: .* evaluate_grid\(unperturbed\) first"):
        run.find_ceiling()
    run.evaluate_grid(False)
    run.find_ceiling()
    assert run.phase == g.experiment.RunPhase.done
    b = json.loads(run.write_report())
    del run  # releases the folder's lock
    a = json.loads((whole / "report.json").read_text())
    assert b["status"] == "complete" and json.loads((parts / "report.json").read_text()) == b
    assert without_timing(b) == without_timing(a)
    assert trials_rows(parts) == trials_rows(whole)
    # A finished folder, resumed: every phase is done, so run() only writes the report again.
    again = g.experiment.Experiment(cfg, backend, _options(parts, resume=True))
    assert again.phase == g.experiment.RunPhase.done
    assert without_timing(json.loads(again.run())) == without_timing(a)


def _options(folder: Path, resume: bool = False):
    o = g.experiment.RunOptions()
    o.out_dir = str(folder)
    o.resume = resume
    return o


def test_rerun_into_the_same_folder_refuses_and_leaves_it_untouched(
    backend, tiny, tmp_path, capsys
):
    out = tmp_path / "run"
    assert experiment(backend, tiny, out) == 0
    before = snapshot(out)
    capsys.readouterr()
    assert experiment(backend, tiny, out) == 2
    err = capsys.readouterr().err
    assert "--resume" in err and "--force" in err
    assert snapshot(out) == before
    assert experiment(backend, tiny, out, "--force") == 0
    assert (out / "report.json").stat().st_mtime_ns > before["report.json"][0]


def test_resume_without_a_checkpoint_is_refused(backend, tiny, tmp_path):
    assert experiment(backend, tiny, tmp_path / "empty", "--resume") == 2


def _fnv1a64(data: bytes) -> int:
    h = 0xCBF29CE484222325
    for b in data:
        h = ((h ^ b) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return h


def test_resume_from_an_older_checkpoint_format_is_refused_by_name(tiny, tmp_path, capsys):
    out = tmp_path / "run"
    backend = g.physics.default_backend()
    assert experiment(backend, tiny, out, "--stop-after", "1") == 0
    cp = out / "checkpoint.bin"
    body = bytearray(cp.read_bytes()[:-8])
    assert body[:8] == b"GRSPEXP1" and struct.unpack("<I", body[8:12])[0] == 4
    body[8:12] = struct.pack("<I", 3)  # the format before trials.csv had state_hash
    cp.write_bytes(bytes(body) + struct.pack("<Q", _fnv1a64(bytes(body))))
    capsys.readouterr()
    before = snapshot(out)
    assert experiment(backend, tiny, out, "--resume") == 2
    err = capsys.readouterr().err
    assert "checkpoint format 3" in err and "--force" in err
    assert snapshot(out) == before  # nothing rewritten


@pytest.mark.parametrize(
    "edit, key",
    [
        (lambda c: c.update(no_such_key=1), "no_such_key"),  # unknown key
        (lambda c: c["stage1"].update(no_such_field=1), "no_such_field"),  # unknown nested key
        (lambda c: c["stage1"].update(trials="many"), "stage1.trials"),  # wrong type
        (lambda c: c["stage1"].update(trials=-3), "stage1.trials"),  # out of range
        (lambda c: c["stage2"].update(perturbation_rule="guess"), "stage2.perturbation_rule"),
        (lambda c: c["stage2"].update(ceiling_points=[1, 0, 3]), "stage2.ceiling_points"),
        (lambda c: c["stage2"].update(batch=0), "stage2.batch"),
    ],
)
def test_bad_config_exits_2_naming_the_key_and_writes_nothing(edit, key, tmp_path, capsys):
    cfg = tiny_config()
    edit(cfg)
    out = tmp_path / "run"
    assert experiment(g.physics.default_backend(), write_config(tmp_path, cfg), out) == 2
    assert key in capsys.readouterr().err
    assert not out.exists()


def test_the_ceiling_phase_searches_the_points_neither_evaluation_grasped(
    backend, tmp_path, capsys
):
    cfg = tiny_config()
    cfg["stage2"].update(ceiling=True, ceiling_points=[1, 1, 3], perturbation_rule="outcomes")
    out = tmp_path / "run"
    assert experiment(backend, write_config(tmp_path, cfg), out) == 0
    r = json.loads((out / "report.json").read_text())
    s2 = r["stage2"]
    c = s2["ceiling"]
    n = GRID[0] * GRID[1] * GRID[2]
    with_, without = s2["eval"]["points"], s2["eval"]["without_perturbation"]["points"]
    either = sum(a["grasped"] or b["grasped"] for a, b in zip(with_, without))
    assert c["n"] == n and c["grasped_either"] == either and c["searched"] == n - either
    assert c["candidates"] == 3 and len(c["points"]) == c["searched"] >= 1  # tiny runs seldom grasp
    assert {p["index"] for p in c["points"]} == {
        i for i in range(n) if not (with_[i]["grasped"] or without[i]["grasped"])
    }
    assert (
        c["graspable"] == either + c["found"] == either + sum(p["graspable"] for p in c["points"])
    )
    assert c["ceiling"] == pytest.approx(c["graspable"] / n)
    # Every searched point ran until its first grasp or all 3 candidates; each trial has a cause.
    assert (
        c["trials"]
        == sum(p["tried"] for p in c["points"])
        == sum(c["causes"].values()) + c["found"]
    )
    assert all(p["tried"] == 3 or p["graspable"] for p in c["points"])
    assert "grasp ceiling" in (out / "report.md").read_text()
    # The outcome rule trains after every trial that ran, grasped or not.
    assert r["networks"]["perturbation_final"] != r["networks"]["perturbation_initial"]


def test_unknown_backend_exits_2(tiny, tmp_path, capsys):
    assert experiment("havok", tiny, tmp_path / "run") == 2
    assert "havok" in capsys.readouterr().err and not (tmp_path / "run").exists()


def test_compare_refuses_a_folder_without_runs(tmp_path, capsys):
    assert main(["compare", str(tmp_path)]) == 2
    assert "report.json" in capsys.readouterr().err


def test_print_config_is_a_valid_config_file(tiny, tmp_path, capsys):
    assert main(["experiment", "--config", str(tiny), "--seed", "9", "--print-config"]) == 0
    text = capsys.readouterr().out
    cfg = g.experiment.ExperimentConfig.from_json(text)
    assert cfg.seed == 9 and cfg.stage1.trials == STAGE1["trials"]
    assert cfg.to_json() == text


SHIPPED_CONFIGS = sorted((Path(__file__).parents[2] / "config" / "experiment").glob("*.json"))


@pytest.mark.parametrize("path", SHIPPED_CONFIGS, ids=lambda p: p.name)
def test_shipped_experiment_configs_load_and_change_what_they_name(path):
    # Every config file the repository ships reads strictly (no unknown key, every value in
    # range) and differs from the defaults: a measured alternative, not a copy.
    config = g.experiment.ExperimentConfig.load(path)
    config.validate()
    assert json.loads(config.to_json()) != json.loads(g.experiment.ExperimentConfig().to_json())


def test_wide_target_config_restores_the_earlier_target_touch_point_and_thumb():
    # The defaults until the 4 cm x 20 cm target: a 6 cm x 12 cm cylinder, touched 4 cm
    # under the palm, the thumb flexing as far as ArmSpec's.
    path = Path(__file__).parents[2] / "config" / "experiment" / "wide-target.json"
    s1 = json.loads(g.experiment.ExperimentConfig.load(path).to_json())["stage1"]
    assert s1["target"]["radius"] == 0.03 and s1["target"]["length"] == 0.12
    assert s1["sampler"]["touch_point"][2] == s1["trial"]["hand_point"][2] == -0.04
    assert s1["arm"]["digits"]["thumb"]["max_flexion"] == 1.2
    assert s1["arm"]["digits"]["index"]["max_flexion"] == 1.4  # the fingers keep theirs


def test_default_target_is_thin_and_long_and_thin_target_config_only_shortens_it():
    defaults = json.loads(g.experiment.ExperimentConfig().to_json())["stage1"]
    assert defaults["target"]["radius"] == 0.02 and defaults["target"]["length"] == 0.2
    assert defaults["sampler"]["touch_point"][2] == defaults["trial"]["hand_point"][2] == -0.03
    assert defaults["arm"]["digits"]["thumb"]["max_flexion"] == 0.6
    path = Path(__file__).parents[2] / "config" / "experiment" / "thin-target.json"
    s1 = json.loads(g.experiment.ExperimentConfig.load(path).to_json())["stage1"]
    assert s1["target"]["length"] == 0.12
    s1["target"]["length"] = defaults["target"]["length"]
    assert s1 == defaults


def test_a_mesh_target_runs_through_a_short_experiment(backend, tmp_path):
    """config/experiment/hex-prism.json's mesh as the tiny experiment's target: both stages run
    on it, the report names it, and its trials present it (the mass is the mesh's)."""
    repo = Path(__file__).parents[2]
    cfg = tiny_config()
    cfg["stage1"]["target"]["kind"] = "mesh"
    cfg["stage1"]["target"]["mesh"].update(
        {"path": str(repo / "data" / "meshes" / "hex_prism.stl"), "scale": 0.001}
    )
    out = tmp_path / "run"
    assert experiment(backend, write_config(tmp_path, cfg), out) == 0
    report = json.loads((out / "report.json").read_text())
    assert report["status"] == "complete"
    target = report["config"]["stage1"]["target"]
    assert target["kind"] == "mesh" and target["mesh"]["path"].endswith("hex_prism.stl")
    assert "hex_prism.stl" in (out / "report.md").read_text()
    assert get(report, "stage1.trials") == STAGE1["trials"]
    assert get(report, "stage2.eval.n") == GRID[0] * GRID[1] * GRID[2]
    rows = trials_rows(out)
    assert len(rows) > 1 + STAGE1["trials"]
