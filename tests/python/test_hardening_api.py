"""Issue 18, the bound API: ordinary calls with a wrong-sized or foreign argument raise a
Python exception instead of taking the process down; a huge torque is a StepStatus; a world
used from two threads refuses rather than crashes; a NumPy view never reads freed memory.

Every call that used to crash runs in a subprocess: a crash there is a failed test here, not
a dead test run."""

import gc
import os
import subprocess
import sys
import textwrap

import graspling as g
import numpy as np
import pytest

PRELUDE = """
import sys, threading
import numpy as np
import graspling as g

BACKEND = sys.argv[1]
GOAL = [0.2, 0.8, 1.4, 0.0, 0.2]

def expect(name, call):
    try:
        call()
    except getattr(g, name, None) or getattr(__builtins__, name) as e:
        print(f"raised {type(e).__name__}: {e}")
        return
    except Exception as e:
        print(f"wrong exception {type(e).__name__}: {e}")
        sys.exit(3)
    print("no exception")
    sys.exit(4)

def short():
    o = g.control.ReachOptions()
    o.timeout = 0.05
    return o

w = g.physics.create_world(BACKEND)
arm = g.body.HandArm.build(w)
ctl = g.control.ArmController(arm)
"""


def run_isolated(code, backend):
    """Runs `code` after PRELUDE in a fresh interpreter; fails unless it exits 0."""
    r = subprocess.run(
        [sys.executable, "-c", PRELUDE + textwrap.dedent(code), backend],
        capture_output=True,
        text=True,
        timeout=600,
        env={**os.environ, "PYTHONFAULTHANDLER": "1"},
    )
    assert r.returncode == 0, (
        f"exit {r.returncode} (negative: killed by a signal)\n{r.stdout}\n{r.stderr[-3000:]}"
    )
    return r.stdout


# (expected exception, the call, what the message must contain)
BAD_CALLS = {
    "reach_in_an_empty_world": (
        "StaleIdError",
        "g.control.run_reach(g.physics.create_world(BACKEND), arm, ctl, GOAL, short())",
        "another world",
    ),
    "reach_in_a_world_with_its_own_arm": (
        "StaleIdError",
        "wb = g.physics.create_world(BACKEND); g.body.HandArm.build(wb); g.control.run_reach(wb, arm, ctl, GOAL, short())",
        "another world",
    ),
    "controller_of_another_arm": (
        "ConfigError",
        "g.control.run_reach(w, arm, g.control.ArmController(g.body.HandArm.build(g.physics.create_world(BACKEND))), GOAL, short())",
        "another arm",
    ),
    "reach_after_bodies_removed": (
        "StaleIdError",
        "[w.remove_body(b) for b in arm.bodies[1:]]; g.control.run_reach(w, arm, ctl, GOAL, short())",
        "was removed",
    ),
    "reach_after_a_joint_removed": (
        "StaleIdError",
        "w.remove_joint(arm.joints[1]); g.control.run_reach(w, arm, ctl, GOAL, short())",
        "was removed",
    ),
    "teleport_in_another_world": (
        "StaleIdError",
        "arm.teleport(g.physics.create_world(BACKEND), GOAL)",
        "another world",
    ),
    "motor_state_of_an_empty_readout": (
        "ConfigError",
        "arm.motor_state(g.physics.JointStates())",
        "joint readout",
    ),
    "hand_position_of_an_empty_readout": (
        "ConfigError",
        "arm.hand_position(g.physics.BodyStates())",
        "body readout",
    ),
    "build_with_4_start_values": (
        "ConfigError",
        "g.body.HandArm.build(w, g.body.ArmSpec(), [0, 1, 1.6, 0])",
        "got 4",
    ),
    "build_with_6_start_values": (
        "ConfigError",
        "g.body.HandArm.build(w, g.body.ArmSpec(), np.zeros(6))",
        "got 6",
    ),
    "build_with_a_wrong_type": ("TypeError", "g.body.HandArm.build(w, 'x')", "incompatible"),
    "pads_with_a_wrong_type": ("TypeError", "g.touch.FingerPads.build(w, 'x')", "incompatible"),
    "update_with_an_empty_readout": (
        "ConfigError",
        "ctl.update(g.physics.JointStates(), 0.001, np.zeros(w.joint_slot_count))",
        "joint readout",
    ),
    "update_into_a_short_array": (
        "ConfigError",
        "ctl.update(w.read_joint_states(), 0.001, np.zeros(2))",
        "too few",
    ),
    "update_into_float32": (
        "ConfigError",
        "ctl.update(w.read_joint_states(), 0.001, np.zeros(w.joint_slot_count, np.float32))",
        "float64",
    ),
    "update_with_nan_dt": (
        "ConfigError",
        "ctl.update(w.read_joint_states(), float('nan'), np.zeros(w.joint_slot_count))",
        "dt",
    ),
    "update_with_zero_dt": (
        "ConfigError",
        "ctl.update(w.read_joint_states(), 0.0, np.zeros(w.joint_slot_count))",
        "dt",
    ),
    "nan_torque": (
        "ConfigError",
        "t = np.zeros(w.joint_slot_count); t[0] = np.nan; w.set_joint_torques(t)",
        "finite",
    ),
    "inf_torque": (
        "ConfigError",
        "t = np.zeros(w.joint_slot_count); t[3] = -np.inf; w.set_joint_torques(t)",
        "finite",
    ),
    # Found by test_property_api.py: these read past the array (SIGSEGV).
    "winner_of_a_short_activity": (
        "ConfigError",
        "g.learn.PopulationCode().winner(np.zeros(3))",
        "the bank has 21 units",
    ),
    "decode_of_an_empty_activity": (
        "ConfigError",
        "g.learn.PopulationCode().decode([])",
        "has 0 values",
    ),
    "preferred_unit_out_of_range": (
        "ConfigError",
        "g.learn.PopulationCode().preferred(21)",
        "must be in [0, 21)",
    ),
}


@pytest.mark.parametrize("case", sorted(BAD_CALLS))
def test_a_bad_call_raises_and_never_crashes(backend, case):
    exc, call, message = BAD_CALLS[case]
    out = run_isolated(f"expect({exc!r}, lambda: exec({call!r}))", backend)
    assert f"raised {exc}" in out and message in out, out


def test_a_huge_torque_is_a_step_status_on_every_backend(backend):
    # ODE aborted the process here ("!bSafeNormalize4Fault"); a step reports, never dies.
    out = run_isolated(
        """
        t = np.zeros(w.joint_slot_count)
        t[arm.joints[0].index] = 1e308
        w.set_joint_torques(t)
        codes = {w.step().code for _ in range(5)}
        print("codes", codes)
        assert codes == {"non-finite state (NaN or infinity)"}, codes
        """,
        backend,
    )
    assert "codes" in out


THREADED = {
    # Two threads stepping one world.
    "two_steppers": """
        def job():
            for _ in range(1000):
                w.step()
        jobs = [job, job]
    """,
    # Two reaches at once.
    "two_reaches": """
        def job():
            for _ in range(2):
                g.control.run_reach(w, arm, ctl, GOAL)
        jobs = [job, job]
    """,
    # Stepping while another thread adds and removes bodies.
    "step_while_building": """
        def stepper():
            for _ in range(2000):
                w.step_n(2)
        def builder():
            d = g.physics.BodyDesc(); d.shape = g.physics.Sphere(0.01); d.mass = 0.01; d.pose = g.physics.Pose([1.0, 1.0, 1.0])
            for _ in range(300):
                try:
                    b = w.add_body(d)
                except g.ConcurrentUseError:
                    refused.append(1)
                    continue
                while True:
                    try:
                        w.remove_body(b)
                        break
                    except g.ConcurrentUseError:
                        refused.append(1)
        jobs = [stepper, builder]
    """,
}


@pytest.mark.parametrize("case", sorted(THREADED))
def test_one_world_from_two_threads_refuses_instead_of_crashing(backend, case):
    # Which calls overlap depends on the scheduler, so only this is asserted: no crash, and
    # every call either ran or raised ConcurrentUseError naming the rule.
    out = run_isolated(
        textwrap.dedent(THREADED[case])
        + textwrap.dedent(
            """
            refused, other = [], []
            def run(job):
                while True:
                    try:
                        job()
                        return
                    except g.ConcurrentUseError as e:
                        assert "one thread at a time" in str(e), e
                        refused.append(1)
                        return
                    except Exception as e:
                        other.append(repr(e))
                        return
            threads = [threading.Thread(target=run, args=(j,)) for j in jobs]
            [t.start() for t in threads]
            [t.join() for t in threads]
            assert not other, other
            print("refused", len(refused), "steps", w.step_count)
            """
        ),
        backend,
    )
    assert "refused" in out


def test_a_readout_view_is_never_left_on_freed_memory(backend):
    w = g.physics.create_world(backend)
    d = g.physics.BodyDesc()
    d.shape = g.physics.Sphere(0.05)
    d.mass = 1.0
    w.add_body(d)
    states = g.physics.BodyStates()
    w.read_body_states(states)
    pos = states.position
    for i in range(50):
        d.pose = g.physics.Pose([0.0, 0.0, 1.0 + i])
        w.add_body(d)
    # Refilling with more bodies reallocates: refused while the view lives (this read used to
    # succeed and leave `pos` on freed memory, reading 1e+214 where 0 was).
    with pytest.raises(BufferError, match="live NumPy views"):
        w.read_body_states(states)
    assert np.all(np.isfinite(pos)) and pos.shape == (1, 3)
    del pos
    gc.collect()
    w.read_body_states(states)  # no view left: the read grows it
    assert len(states) == 51 and states.position[50, 2] == pytest.approx(50.0)
    # Same size: refreshed in place under a live view.
    vel = states.linear_velocity
    w.step()
    w.read_body_states(states)
    assert vel[0, 2] < 0.0
    # The joint readout likewise.
    arm = g.body.HandArm.build(w)
    js = g.physics.JointStates()
    w.read_joint_states(js)
    angle = js.angle
    g.body.HandArm.build(w)  # a second arm: more joint slots
    with pytest.raises(BufferError):
        w.read_joint_states(js)
    del angle
    w.read_joint_states(js)
    assert len(js) == w.joint_slot_count == 2 * len(arm.joints)


def test_a_view_keeps_its_readout_alive(backend):
    w = g.physics.create_world(backend)
    g.body.HandArm.build(w)
    js = w.read_joint_states()
    angle = js.angle
    expected = angle.copy()
    del js
    gc.collect()
    np.testing.assert_array_equal(angle, expected)
