"""Drive the hand/arm with your own step loop from Python: the states are NumPy views onto
C++ memory, refreshed in place, and stepping releases the GIL.

    python3 examples/python/step_loop.py [bullet|ode]
"""

import sys

import graspling as g
import numpy as np

backend = sys.argv[1] if len(sys.argv) > 1 else g.physics.default_backend()
world = g.physics.create_world(backend)
arm = g.body.HandArm.build(world)
controller = g.control.ArmController(arm)
controller.set_goal([0.4, 0.6, 1.2, 0.3, 0.5])

joints, bodies = g.physics.JointStates(), g.physics.BodyStates()
torques = np.zeros(world.joint_slot_count)
path = []
for step in range(3000):  # 3 s at 1 ms
    world.read_joint_states(joints)
    controller.update(joints, world.config.time_step, torques)
    world.set_joint_torques(torques)
    status = world.step()
    if not status.ok:
        raise RuntimeError(f"step {step}: {status.code}")
    if step % 100 == 0:
        world.read_body_states(bodies)
        path.append(bodies.position[arm.palm_body.index].copy())

world.read_joint_states(joints)
print("motor state:", np.round(arm.motor_state(joints), 4))
print("palm path (m):")
for p in path[::5]:
    print("  ", np.round(p, 3))
