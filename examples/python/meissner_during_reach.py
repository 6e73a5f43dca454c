"""A pad's Meissner array during a reach: the hand reaches to a target, then closes on it.

python3 examples/python/meissner_during_reach.py [bullet|ode]
"""

import sys

import graspling as g
import numpy as np

stage1 = g.Stage1(g.Stage1Config(), sys.argv[1] if len(sys.argv) > 1 else g.default_backend())
where = stage1.training_target(0)  # a target of the experiment's training set
ep = g.Episode(stage1.setup, where)  # a fresh world: the hand at rest, the target presented
rest, goal = ep.motor_state, np.append(where.motor_state[:4], 0.0)  # the target's arm state
thumb = [p for p in range(len(ep.touch.meissner)) if ep.touch.is_thumb_pad(p)][0]
while ep.time < 3.0:  # reach over 1 s, wait, close over 1 s
    goal[4] = np.clip(ep.time - 1.5, 0.0, 1.0)
    ep.set_goal(rest + min(ep.time, 1.0) * (goal - rest))
    ep.step()
    if ep.steps % round(0.1 / ep.time_step) == 0:  # Meissner: N per surface link, (pads, links)
        print(f"{ep.time:3.1f} s  thumb pad {np.round(ep.touch.meissner[thumb], 2)}")
