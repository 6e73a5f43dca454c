"""``graspling study soak``: a tiny soak per backend writes its counts and summary, reruns a
trial by its seed, and refuses bad arguments before anything runs."""

import json

import graspling._graspling as g
import pytest
from graspling.cli import main


def test_a_tiny_soak_counts_every_trial_and_writes_its_summary(tmp_path, capsys, backend):
    out = tmp_path / "soak"
    rc = main(
        [
            "study",
            "soak",
            "--backends",
            backend,
            "--trials",
            "3",
            "--interval",
            "2",
            "--fast",
            "0.5",
            "--out",
            str(out),
        ]
    )
    assert rc == 0
    r = json.loads((out / f"soak-{backend}-seed1.json").read_text())
    assert r["trials"] == 3
    assert sum(r["outcomes"].values()) == 3
    assert sum(r["failure_causes"].values()) == len(r["detected"])
    assert r["undetected"] == []
    assert [n for n, _ in r["memory_mib"]] == [0, 2, 3]
    summary = (out / "summary.md").read_text()
    assert f"| {backend} | 1 | 3 |" in summary
    capsys.readouterr()
    # Cached: a second run does not rerun it.
    assert (
        main(
            [
                "study",
                "soak",
                "--backends",
                backend,
                "--trials",
                "3",
                "--interval",
                "2",
                "--fast",
                "0.5",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    assert "cached" in capsys.readouterr().err


def test_a_soak_trial_reruns_by_its_seed(capsys):
    backend = g.physics.available_backends()[0]
    assert main(["study", "soak", "--backends", backend, "--rerun", "12345", "--stops", "1"]) == 0
    a = json.loads(capsys.readouterr().out)
    assert main(["study", "soak", "--backends", backend, "--rerun", "12345", "--stops", "1"]) == 0
    b = json.loads(capsys.readouterr().out)
    assert a == b
    assert a["stop_goal"] is True
    assert a["trial_seed"] == 12345


@pytest.mark.parametrize(
    "args, word",
    [
        (["--trials", "0"], "--trials"),
        (["--stops", "1.5"], "--stop_probability"),
        (["--fast", "-0.1"], "--fast_probability"),
        (["--interval", "0"], "--memory_interval"),
        (["--set", "stage2.trial.close_tim=1"], "stage2.trial.close_tim"),
    ],
)
def test_bad_soak_arguments_are_refused_before_anything_runs(tmp_path, capsys, args, word):
    out = tmp_path / "soak"
    assert main(["study", "soak", "--out", str(out)] + args) == 2
    assert word in capsys.readouterr().err
    assert not out.exists()


def test_the_state_check_is_a_config_key_and_a_python_field():
    import graspling

    assert graspling.experiment.TrialConfig().state_check.max_chain_gap == pytest.approx(0.03)
    cfg = g.experiment.ExperimentConfig.from_json(
        '{"stage1": {"trial": {"state_check": {"max_depth": 0.01}}}}'
    )
    assert cfg.stage1.trial.state_check.max_depth == pytest.approx(0.01)
    with pytest.raises(g.ConfigError, match="stage1.trial.state_check.max_depth"):
        g.experiment.ExperimentConfig.from_json(
            '{"stage1": {"trial": {"state_check": {"max_depth": 0}}}}'
        )
