"""Random actions in graspling/ReachGrasp-v0, joint goals every 20 ms: a few episodes' returns.

python3 examples/python/gym_random_policy.py [bullet|ode]
"""

import sys

import graspling.envs  # noqa: F401  (registers the environments)
import gymnasium as gym

backend = sys.argv[1] if len(sys.argv) > 1 else "bullet"
env = gym.make("graspling/ReachGrasp-v0", action="joints", backend=backend, episode_time=1.0)
env.action_space.seed(0)
for episode in range(3):
    obs, info = env.reset(seed=episode)
    total, done = 0.0, False
    while not done:
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        total, done = total + reward, terminated or truncated
    touch = obs["part_touch"].round(2)
    print(f"episode {episode}: return {total:.3f} over {info['time']:.1f} s; touch (N) {touch}")
