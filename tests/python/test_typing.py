"""The package's types: the extension's stubs are those of the built module, and mypy in
strict mode passes on the package's own code and on a user's script using the API."""

import subprocess
import sys
import textwrap
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]

# A user's script, strict-typed, over the layers: what an editor and mypy must understand.
USER_SCRIPT = """
from __future__ import annotations

import numpy as np
import numpy.typing as npt

import graspling as g
from graspling.envs import ReachGraspEnv


def meissner_peak(backend: str) -> float:
    stage1 = g.Stage1(g.Stage1Config(), backend)
    ep: g.Episode = g.Episode(stage1.setup, stage1.training_target(0))
    goal: npt.NDArray[np.float64] = np.asarray(ep.motor_state, dtype=np.float64)
    goal[1] += 0.2
    ep.set_goal(goal)
    status: g.physics.StepStatus = ep.step(10)
    assert status.ok
    forces = np.asarray(ep.touch.meissner)
    return float(forces.max())


def grasp_rate(stage1: g.Stage1) -> float:
    stage2 = g.Stage2(stage1, g.Stage2Config())
    results: list[g.experiment.GraspTrialResult] = stage2.run_batch(2)
    evaluation = stage2.evaluate(stage2.grid()[:2], perturbed=False)
    return evaluation.grasp_success_rate + len(results)


def env_return(backend: str) -> float:
    env = ReachGraspEnv(task="touch", action="goal", backend=backend)
    obs, info = env.reset(seed=1)
    loc: npt.NDArray[np.float64] = obs["retina_location"]
    _, reward, terminated, truncated, _ = env.step(np.zeros(3) + loc[:1])
    return reward if terminated or truncated else 0.0


try:
    g.create_world("no-such-engine")
except g.BackendError as e:
    print(str(e))
"""


def run_mypy(args, cwd):
    return subprocess.run(
        [sys.executable, "-m", "mypy", *args], capture_output=True, text=True, cwd=cwd
    )


def test_the_stubs_are_those_of_the_built_module():
    r = subprocess.run(
        [sys.executable, str(REPO / "scripts" / "gen_stubs.py"), "--check"],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stdout + r.stderr


def test_mypy_strict_on_the_package():
    # From the source tree: the package's .py files with the stubs beside them.
    r = run_mypy(
        ["--config-file", str(REPO / "pyproject.toml"), "-p", "graspling"],
        REPO / "bindings" / "python",
    )
    assert r.returncode == 0, r.stdout + r.stderr


def test_mypy_strict_on_a_users_script(tmp_path):
    script = tmp_path / "user_script.py"
    script.write_text(textwrap.dedent(USER_SCRIPT))
    # As a user would run it: against the installed package (its py.typed and stubs).
    r = run_mypy(["--strict", "--no-incremental", str(script)], tmp_path)
    assert r.returncode == 0, r.stdout + r.stderr


def test_mypy_catches_a_wrong_type(tmp_path):
    """The stubs carry real types: a mistake is an error, not Any."""
    script = tmp_path / "wrong.py"
    script.write_text(
        "import graspling as g\ncfg = g.Stage1Config()\ncfg.trials = 'many'\ng.Episode(cfg, 3)\n"
    )
    r = run_mypy(["--strict", "--no-incremental", str(script)], tmp_path)
    assert r.returncode == 1
    assert 'Incompatible types in assignment (expression has type "str"' in r.stdout
    assert 'Argument 1 to "Episode" has incompatible type "Stage1Config"' in r.stdout
