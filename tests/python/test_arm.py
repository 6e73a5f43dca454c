import graspling as g
import numpy as np
import pytest


def test_forward_kinematics_of_the_straight_arm():
    spec = g.body.ArmSpec()
    m = g.body.ArmModel(spec)
    reach = spec.upper_arm.length + spec.forearm.length + spec.palm_half_extents[0]
    np.testing.assert_allclose(m.hand_position([0, 0, 0, 0, 0]), [reach, 0, 0], atol=1e-12)


def test_bad_arm_spec_names_the_field():
    spec = g.body.ArmSpec()
    seg = spec.upper_arm
    seg.length = -0.2
    spec.upper_arm = seg
    with pytest.raises(g.ConfigError, match="ArmSpec.upper_arm.length"):
        g.body.ArmModel(spec)


def test_reach_converges_and_matches_fk(backend):
    r = g.reach([0.3, 0.5, 1.2, 0.2, 0.6], backend=backend)
    assert r["settled"]
    assert r["max_joint_error_rad"] < 0.01
    assert r["fk_gap_mm"] < 2.0


def test_goal_out_of_range_is_refused(backend):
    with pytest.raises(g.ConfigError, match="elbow"):
        g.reach([0, 0, -1.0, 0, 0], backend=backend)


def test_controller_and_step_loop_from_python(backend):
    w = g.physics.create_world(backend)
    arm = g.body.HandArm.build(w)
    ctl = g.control.ArmController(arm)
    ctl.set_goal([0.2, 0.8, 1.4, 0.0, 0.2])
    js = g.physics.JointStates()
    torques = np.zeros(w.joint_slot_count)
    for _ in range(2000):
        w.read_joint_states(js)
        ctl.update(js, w.config.time_step, torques)
        w.set_joint_torques(torques)
        assert w.step().ok
    w.read_joint_states(js)
    q = arm.motor_state(js)
    np.testing.assert_allclose(q, [0.2, 0.8, 1.4, 0.0, 0.2], atol=0.02)
