import json

import graspling as g
import pytest
from graspling.cli import main


def test_reach_measure_combines_speed_and_accuracy(backend):
    cfg = g.control.PidTuningConfig()
    cfg.goals = 2
    m = g.control.reach_measure(backend, g.body.ArmSpec(), g.control.ArmControllerConfig(), cfg)
    assert m.goals == 2 and m.failed == 0
    assert m.value == pytest.approx(m.mean_settle_time + cfg.error_weight * m.mean_max_joint_error)


def test_tune_pid_command_writes_gains(backend, tmp_path, capsys):
    out = tmp_path / "gains.json"
    assert (
        main(
            [
                "tune-pid",
                "--backend",
                backend,
                "--evaluations",
                "12",
                "--goals",
                "2",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    text = capsys.readouterr().out
    assert "measure before" in text and "measure after" in text
    data = json.loads(out.read_text())
    assert data["backend"] == backend
    assert data["measure_after"]["value_s"] <= data["measure_before"]["value_s"]
    assert set(data["gains"]) == set(g.body.DOF_NAMES)


def test_tune_pid_rejects_a_tiny_budget(capsys):
    assert main(["tune-pid", "--evaluations", "3"]) == 2
    assert "--evaluations" in capsys.readouterr().err
