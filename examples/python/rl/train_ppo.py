"""Trains a small policy on graspling/ReachTouch-v0 with Stable-Baselines3's PPO: the policy maps
the retina's location of the target to the goal arm state, as Stage 1's reach network does, and
learns from the touch reward alone. One step is one trial.

Needs Stable-Baselines3 (and PyTorch), which graspling does not install:

    pip install stable-baselines3
    python3 examples/python/rl/train_ppo.py [--backend ode] [--steps 3072]

It prints the mean reward and the touch rate of the trials in each PPO rollout.
"""

import argparse

import graspling.envs  # noqa: F401  (registers the environments)
import gymnasium as gym
import numpy as np
from gymnasium.wrappers import FilterObservation, FlattenObservation, RescaleAction
from stable_baselines3 import PPO
from stable_baselines3.common.callbacks import BaseCallback


class RolloutLog(BaseCallback):
    """Prints each rollout's mean reward and touch rate."""

    def __init__(self) -> None:
        super().__init__()
        self.rewards: list[float] = []

    def _on_step(self) -> bool:
        self.rewards.extend(float(r) for r in self.locals["rewards"])
        return True

    def _on_rollout_end(self) -> None:
        r = np.array(self.rewards)
        print(
            f"trials {self.num_timesteps:5d}: mean reward {r.mean():.3f}, "
            f"touched {100 * np.mean(r > 0):.0f} %",
            flush=True,
        )
        self.rewards = []


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--backend", default="bullet")
    parser.add_argument("--steps", type=int, default=3072, help="trials to train on")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()

    env = gym.make("graspling/ReachTouch-v0", action="goal", backend=args.backend)
    # The policy sees where the retina saw the target, and acts in [-1, 1] per joint.
    env = FlattenObservation(FilterObservation(env, ["retina_location"]))
    env = RescaleAction(env, -1.0, 1.0)
    model = PPO(
        "MlpPolicy",
        env,
        n_steps=256,  # trials per rollout
        batch_size=64,
        gamma=0.0,  # one-step episodes: a contextual bandit
        learning_rate=1e-3,
        policy_kwargs={"net_arch": [32, 32]},
        seed=args.seed,
        verbose=0,
    )
    model.learn(total_timesteps=args.steps, callback=RolloutLog())


if __name__ == "__main__":
    main()
