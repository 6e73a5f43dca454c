"""The scene of an experiment's trial built piece by piece (world, hand/arm, pads, touch, target,
presenter, PID), then a reach to a target's own motor state and the hand closing; every 0.1 s,
the largest contact force (N) of each pad's 9 links.

    python3 examples/python/build_a_scene.py [bullet|ode]
"""

import sys

import graspling as g
import numpy as np

backend = sys.argv[1] if len(sys.argv) > 1 else g.physics.default_backend()
c = g.experiment.Stage1Config()  # the experiment's hand, pads, target and presenter
world = g.physics.create_world(backend)
arm = g.body.HandArm.build(world, c.arm)
pads = g.touch.FingerPads.build(world, arm, c.trial.pads)
touch = g.touch.TouchSystem(arm, pads, c.trial.touch)
grid = g.scene.TargetSampler(g.body.ArmModel(c.arm), c.sampler).grid()
sample = grid[24]  # the middle point of the experiment's grid
target, presenter = g.scene.Target(c.target), g.scene.Presenter(c.trial.presenter)
body = presenter.present(world, target, sample.pose)
pads.watch(body, target.bounding_radius, target.capsule_half_length, target.capsule_radius)
controller = g.control.ArmController(arm, g.control.tuned_gains(backend))
joints, bodies = g.physics.JointStates(), g.physics.BodyStates()
torques = np.zeros(world.joint_slot_count)
rest, goal = np.asarray(c.arm.rest), np.asarray(sample.motor_state)
print("t (s)" + "".join(f"{n:>12}" for n in pads.names) + "   (largest Meissner force, N)")
for step in range(1, 2001):
    u = min(step / 1000, 1.0)  # the goal ramps from rest over 1 s (minimum jerk) ...
    q = rest + (10 * u**3 - 15 * u**4 + 6 * u**5) * (goal - rest)
    q[4] = min(max(step - 1000, 0) / 500, 1.0)  # ... then the hand closes over 0.5 s
    controller.set_goal(q)
    world.read_joint_states(joints)
    controller.update(joints, world.config.time_step, torques)
    world.set_joint_torques(torques)
    world.read_body_states(bodies)
    presenter.apply(world, bodies)  # the caregiver holds the target
    touch.step(world, pads)  # pads, one engine step, one batched readout
    if step % 100 == 0:
        print(f"{step / 1000:5.1f}" + "".join(f"{m.max():12.3f}" for m in touch.meissner))
