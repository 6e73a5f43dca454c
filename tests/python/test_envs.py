"""The Gymnasium environments on every backend: Gymnasium's own checker, random-policy
episodes, reproducible resets, the one-step trial equal to the experiment's, and bad actions."""

import warnings

import graspling
import graspling.envs  # noqa: F401  (registers the environments)
import gymnasium as gym
import numpy as np
import pytest
from graspling.envs import ReachGraspEnv
from gymnasium.utils.env_checker import check_env


def make(env_id, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the checker's advice on unbounded Box spaces
        return gym.make(env_id, **kw)


@pytest.mark.parametrize(
    "env_id,action",
    [
        ("graspling/ReachGrasp-v0", "goal"),
        ("graspling/ReachGrasp-v0", "joints"),
        ("graspling/ReachTouch-v0", "goal"),
    ],
)
def test_check_env(backend, env_id, action):
    env = make(env_id, backend=backend, action=action)
    with warnings.catch_warnings():
        # Gymnasium advises a [-1, 1] action space and bounded observations; the spaces are in
        # the platform's units by design (docs/gym.md: RescaleAction normalises them).
        warnings.simplefilter("ignore", UserWarning)
        check_env(env.unwrapped, skip_render_check=True)


def test_random_policy_episodes(backend):
    env = make("graspling/ReachGrasp-v0", backend=backend, action="joints", episode_time=0.4)
    env.action_space.seed(7)
    for episode in range(3):
        obs, info = env.reset(seed=episode)
        assert env.observation_space.contains(obs)
        steps, total = 0, 0.0
        while True:
            obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
            assert env.observation_space.contains(obs)
            assert np.isfinite(reward) and reward >= 0
            steps += 1
            total += reward
            if terminated or truncated:
                break
        assert truncated and not terminated, "a random policy's episode ends by time, not failure"
        assert steps == 20  # 0.4 s at 0.02 s per control step
        assert info["time"] == pytest.approx(0.4)


def test_reset_is_reproducible(backend):
    env = make("graspling/ReachTouch-v0", backend=backend)
    a = np.array([0.0, 0.6, 1.6])
    obs1, info1 = env.reset(seed=11)
    _, r1, *_ = env.step(a)
    obs2, info2 = env.reset(seed=11)
    _, r2, *_ = env.step(a)
    for k in obs1:
        np.testing.assert_array_equal(obs1[k], obs2[k])
    np.testing.assert_array_equal(info1["target_position"], info2["target_position"])
    assert r1 == r2
    obs3, info3 = env.reset(seed=12)
    assert not np.array_equal(info1["target_position"], info3["target_position"])


def test_one_step_is_the_experiments_trial(backend):
    """The goal action's episode is Stage 1's trial: reaching to the target's own arm state
    touches it, with the trial's reward, on the goal it was given."""
    env = ReachGraspEnv(task="touch", action="goal", backend=backend)
    obs, info = env.reset(seed=5)
    assert info["seen"]
    where = env._where
    own = np.asarray(where.motor_state)[:3]
    obs, reward, terminated, truncated, info = env.step(own)
    assert terminated and not truncated
    r = env.last_result
    assert isinstance(r, graspling.experiment.TrialResult)
    np.testing.assert_allclose(np.asarray(r.goal).ravel(), own)
    assert reward == r.best_reward
    assert info["outcome"] == r.end.name
    assert r.touched and reward > 0
    with pytest.raises(RuntimeError, match="reset"):
        env.step(own)


def test_perturbation_action_bends_a_reach_network(backend):
    stage1 = graspling.Stage1(graspling.Stage1Config(), backend)
    env = ReachGraspEnv(action="perturbation", backend=backend, reach_network=stage1.network)
    env.reset(seed=2)
    p = np.array([0.0, -0.3, 0.1])
    _, reward, terminated, _, info = env.step(p)
    assert terminated
    r = env.last_result
    assert isinstance(r, graspling.experiment.GraspTrialResult)
    np.testing.assert_allclose(np.asarray(r.perturbation).ravel(), p)
    assert reward == r.reward
    assert info["outcome"] == r.outcome


def test_bad_actions_and_options():
    env = ReachGraspEnv(task="touch", action="goal")
    env.reset(seed=1)
    with pytest.raises(ValueError, match="shape"):
        env.step(np.zeros(5))
    with pytest.raises(ValueError, match="finite"):
        env.step(np.array([0.0, np.nan, 1.0]))
    # Out of range: clipped into the action space (the trial's goal is the clipped one).
    big = env.action_space.high + 5.0
    env.step(big)
    np.testing.assert_allclose(np.asarray(env.last_result.goal).ravel(), env.action_space.high)
    with pytest.raises(ValueError, match="task"):
        ReachGraspEnv(task="lift")
    with pytest.raises(ValueError, match="action"):
        ReachGraspEnv(action="torques")
    with pytest.raises(ValueError, match="reach_network"):
        ReachGraspEnv(action="perturbation")
    with pytest.raises(ValueError, match="task='grasp'"):
        ReachGraspEnv(task="touch", action="perturbation")
    with pytest.raises(ValueError, match="control_period"):
        ReachGraspEnv(action="joints", control_period=0.0)
    with pytest.raises(graspling.BackendError):
        ReachGraspEnv(backend="no-such-engine")
