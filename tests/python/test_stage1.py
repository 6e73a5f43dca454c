import json
import math

import graspling as g
import numpy as np
import pytest
from graspling.cli import main


def _small_config():
    c = g.experiment.Stage1Config()
    c.trials = 3
    c.eval_targets = 2
    c.curve_interval = 0
    c.trial.timeout = 0.5
    return c


def test_stage1_runs_trials_and_evaluates(backend):
    stage = g.experiment.Stage1(_small_config(), backend)
    assert stage.trials_done == 0
    r = stage.run_trial()
    assert stage.trials_done == 1
    assert r.seen and r.closest_point_distance > 0
    assert r.closest_distance >= 0 and (r.closest_distance == 0 or not r.touched)  # the gap
    assert r.end in (
        g.experiment.TrialEnd.settled,
        g.experiment.TrialEnd.timeout,
        g.experiment.TrialEnd.touched,
        g.experiment.TrialEnd.failed,
    )
    assert len(stage.buffer) == (1 if r.touched else 0)
    assert len(r.final_joints) == 3 and len(r.best_target_position) == 3
    assert len(r.best_retina_location) == 3
    e = stage.evaluate(stage.held_out_targets(2), 2)
    assert e.targets == 2 and len(e.results) == 2
    assert 0.0 <= e.success_rate <= 1.0
    assert e.rmse_cm == pytest.approx(
        (sum((100 * t.closest_distance) ** 2 for t in e.results) / 2) ** 0.5
    )


def test_solver_iterations_are_the_backends_unless_set():
    assert g.experiment.TrialConfig().world.solver_iterations == 0  # left to the backend
    assert g.experiment.default_solver_iterations("bullet") == 30
    assert g.experiment.default_solver_iterations("ode") == 20
    c = g.experiment.Stage1Config()
    c.trial.world.solver_iterations = -1
    with pytest.raises(g.ConfigError, match="Stage1Config.trial.world.solver_iterations"):
        g.experiment.Stage1(c, g.physics.default_backend())


def test_goal_extension_carries_the_pid_goal_on_from_rest():
    c = _small_config()
    c.trial.goal_extension = 0.2
    r = g.experiment.Stage1(c, g.physics.default_backend()).run_trial()
    step = np.asarray(r.reach_goal) - np.asarray(r.goal)
    assert 0.0 < np.linalg.norm(step) <= 0.2 + 1e-9  # clamped to the joint ranges at most
    c.trial.goal_extension = 1.5
    with pytest.raises(g.ConfigError, match="Stage1Config.trial.goal_extension"):
        g.experiment.Stage1(c, g.physics.default_backend())


def test_a_curriculum_presents_near_targets_first():
    c = g.experiment.Stage1Config()
    assert c.curriculum_trials > 0  # on by default
    s = g.experiment.Stage1(c, g.physics.default_backend())
    rest = np.asarray(c.arm.rest)[:3]
    radii = [s.curriculum_radius(i) for i in range(0, c.curriculum_trials, 10)]
    assert radii[0] == pytest.approx(c.curriculum_start)
    assert all(a < b for a, b in zip(radii, radii[1:]))
    assert math.isinf(s.curriculum_radius(c.curriculum_trials))
    for i in range(0, 60, 3):
        q = np.asarray(s.training_target(i).motor_state)[:3]
        assert np.linalg.norm(q - rest) <= s.curriculum_radius(i) + 1e-12
    c.curriculum_start = 0.0
    with pytest.raises(g.ConfigError, match="Stage1Config.curriculum_start"):
        g.experiment.Stage1(c, g.physics.default_backend())


def test_stage1_config_errors_name_the_field():
    c = g.experiment.Stage1Config()
    c.eval_targets = 0
    with pytest.raises(g.ConfigError, match="Stage1Config.eval_targets"):
        c.validate()
    c = g.experiment.Stage1Config()
    c.trial.timeout = -1
    with pytest.raises(g.ConfigError, match="Stage1Config.trial.timeout"):
        g.experiment.Stage1(c, g.physics.default_backend())


def test_stage1_command_prints_the_numbers(backend, capsys):
    argv = [
        "stage1",
        "--backend",
        backend,
        "--trials",
        "3",
        "--eval-targets",
        "2",
        "--curve-interval",
        "2",
        "--curve-targets",
        "1",
        "--timeout",
        "0.5",
    ]
    assert main(argv + ["--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["backend"] == backend and d["trials"] == 3 and d["held_out_targets"] == 2
    assert 0.0 <= d["touch_success_rate"] <= 1.0
    assert [p["trials"] for p in d["learning_curve"]] == [0, 2, 3]
    assert d["miss_mean_cm"] >= 0 and d["wall_s"] > 0
    assert main(argv + ["--quiet"]) == 0
    text = capsys.readouterr().out
    assert "touch success" in text and "learning curve" in text


def test_stage1_command_rejects_a_bad_count(capsys):
    assert main(["stage1", "--eval-targets", "0"]) == 2
    assert "eval_targets" in capsys.readouterr().err
