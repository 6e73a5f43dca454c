"""Issue 18, the bound API under Hypothesis: random sizes, dtypes, NaNs and infinities, stale
ids and foreign objects thrown at the functions and classes the package binds. Every call must
raise a Python exception or return a result; none may take the process down, and a world
must still step (a StepStatus) and read out after any of them.

Each property runs in a subprocess per backend (this file run as a script), so that a crash
is a failed test naming the property, not a dead test run; the subprocess prints each call
before it makes it, and a failure shows the last ones. The examples are derandomized (the
same on every run, as CI needs) and few enough for some 20-40 s in all.

    python tests/python/test_property_api.py BACKEND PROPERTY [EXAMPLES]   # by hand

EXAMPLES (100 in the tests) runs a property longer by hand, e.g. 10000.
"""

import os
import subprocess
import sys
import tempfile
import time
import warnings

import graspling as g
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

BACKEND = "bullet"  # set by main() in the subprocess
T0 = time.monotonic()

# Examples per property: 100 in the tests, or the script's third argument.
EXAMPLES = int(sys.argv[3]) if __name__ == "__main__" and len(sys.argv) > 3 else 100

SETTINGS = settings(
    max_examples=EXAMPLES,
    derandomize=True,
    deadline=None,
    database=None,
    suppress_health_check=list(HealthCheck),
)

# ---- what is thrown ----------------------------------------------------------------------

ODD_FLOATS = [
    0.0,
    -0.0,
    1.0,
    -1.0,
    1e-300,
    5e-324,
    1e308,
    -1e308,
    1e19,
    float("nan"),
    float("inf"),
    -float("inf"),
]
FLOATS = st.one_of(st.sampled_from(ODD_FLOATS), st.floats(allow_nan=True, allow_infinity=True))
DTYPES = [
    np.float64,
    np.float32,
    np.float16,
    np.int64,
    np.int32,
    np.uint8,
    np.bool_,
    np.complex128,
    object,
]


def as_array(values, dtype):
    """`values` (floats) cast to `dtype` the way NumPy casts (NaN to an int is whatever it
    gives)."""
    with warnings.catch_warnings(), np.errstate(all="ignore"):
        warnings.simplefilter("ignore")
        return np.array(values, dtype=np.float64).astype(dtype)


@st.composite
def arrays(draw, max_len=12):
    """A NumPy array of any of DTYPES, 0-, 1- or 2-D, maybe strided or read-only."""
    values = draw(st.lists(FLOATS, max_size=max_len))
    a = as_array(values, draw(st.sampled_from(DTYPES)))
    form = draw(st.sampled_from(["flat", "2d", "scalar", "strided", "readonly", "fortran"]))
    if form == "2d" and a.size % 2 == 0 and a.size:
        a = a.reshape(2, -1)
    elif form == "scalar":
        a = np.array(a[0] if a.size else 0.0, dtype=a.dtype)
    elif form == "strided":
        a = a[::2]
    elif form == "readonly":
        a.setflags(write=False)
    elif form == "fortran" and a.size % 2 == 0 and a.size:
        a = np.asfortranarray(a.reshape(2, -1))
    return a


FOREIGN = [
    None,
    "x",
    "",
    b"\xff",
    0,
    -1,
    2**70,
    1.5,
    float("nan"),
    [],
    [[1, 2], [3]],
    {},
    {"a": 1},
    object(),
    g,
    len,
    g.physics.JointStates(),
    g.physics.BodyStates(),
    g.physics.Pose(),
    g.physics.BodyId(),
    g.body.ArmSpec(),
]


def junk(max_len=12):
    """Anything a caller might pass: arrays, lists, scalars, strings, foreign objects."""
    return st.one_of(
        arrays(max_len),
        st.lists(FLOATS, max_size=max_len),
        st.tuples(FLOATS, FLOATS, FLOATS),
        FLOATS,
        st.sampled_from(FOREIGN),
    )


def sizes(slots):
    """Array lengths around `slots`: 0, 1, slots - 1, slots, slots + 1, large."""
    return st.sampled_from(sorted({0, 1, max(slots - 1, 0), slots, slots + 1, 3 * slots + 7}))


# ---- making calls --------------------------------------------------------------------------


def call(what, f, *args):
    """Calls f(*args): a result or a Python exception are both fine; SystemError (a bound
    function returned without its result or its exception) is not."""
    print(f"{time.monotonic() - T0:8.3f} {what}", flush=True)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return f(*args)
    except SystemError:
        raise
    except Exception:
        return None


def still_works(w):
    """The world steps (a StepStatus, whatever the state) and reads out after the calls."""
    print(f"{time.monotonic() - T0:8.3f} still works", flush=True)
    s = w.step()
    assert isinstance(s, g.physics.StepStatus)
    bs = w.read_body_states()
    js = w.read_joint_states()
    assert bs.position.shape == (len(bs), 3) and js.angle.shape == (len(js),)
    w.read_contacts()


def short():
    o = g.control.ReachOptions()
    o.timeout = 0.02
    return o


# ---- the properties ------------------------------------------------------------------------


@SETTINGS
@given(st.data())
def prop_arrays_into_arm_and_world(data):
    """Arrays of every size, dtype and shape, and foreign objects, where the API takes a
    vector: torques, goals, motor states, start poses, velocities, forces, poses."""
    w = g.physics.create_world(BACKEND)
    arm = g.body.HandArm.build(w)
    ctl = g.control.ArmController(arm)
    model = g.body.ArmModel(g.body.ArmSpec())
    slots = w.joint_slot_count
    ops = [
        ("set_joint_torques", lambda x: w.set_joint_torques(x)),
        ("teleport", lambda x: arm.teleport(w, x)),
        ("fk_hand_position", lambda x: arm.fk_hand_position(x)),
        ("set_goal", lambda x: ctl.set_goal(x)),
        ("set_goal_clamped", lambda x: ctl.set_goal_clamped(x)),
        ("update_torques", lambda x: ctl.update(w.read_joint_states(), 0.001, x)),
        ("update_readout", lambda x: ctl.update(x, 0.001, np.zeros(slots))),
        ("build_start", lambda x: g.body.HandArm.build(w, g.body.ArmSpec(), x)),
        ("run_reach_goal", lambda x: g.control.run_reach(w, arm, ctl, x, short())),
        ("motor_state", lambda x: arm.motor_state(x)),
        ("hand_position", lambda x: arm.hand_position(x)),
        ("joint_angles", lambda x: model.joint_angles(x)),
        ("check_in_range", lambda x: model.check_in_range(x)),
        ("model_hand_position", lambda x: model.hand_position(x)),
        ("set_body_velocity", lambda x: w.set_body_velocity(arm.palm_body, x, x)),
        ("apply_force", lambda x: w.apply_force(arm.palm_body, x, [0.0, 0.0, 0.0])),
        ("pose", lambda x: w.set_body_pose(arm.palm_body, g.physics.Pose(x, [1.0, 0.0, 0.0, 0.0]))),
        (
            "orientation",
            lambda x: w.set_body_pose(arm.bodies[2], g.physics.Pose([0.0, 0.0, 1.0], x)),
        ),
    ]
    for _ in range(data.draw(st.integers(1, 6))):
        name, op = data.draw(st.sampled_from(ops))
        if data.draw(st.booleans()):
            n = data.draw(sizes(slots if "torques" in name or name == "set_joint_torques" else 5))
            values = data.draw(st.lists(FLOATS, min_size=n, max_size=n))
            x = as_array(values, data.draw(st.sampled_from([np.float64, np.float32, np.int64])))
        else:
            x = data.draw(junk())
        call(name, op, x)
    dt = data.draw(FLOATS)
    call("update_dt", lambda: ctl.update(w.read_joint_states(), dt, np.zeros(slots)))
    still_works(w)


@SETTINGS
@given(st.data())
def prop_stale_ids_and_foreign_worlds(data):
    """An arm, its controller and its parts used with another world, after parts of it were
    removed, with null ids and with ids of another world."""
    wa = g.physics.create_world(BACKEND)
    wb = g.physics.create_world(BACKEND)
    arm = g.body.HandArm.build(wa)
    other = g.body.HandArm.build(wb) if data.draw(st.booleans()) else None
    ctl = g.control.ArmController(arm)
    goal = [0.2, 0.8, 1.4, 0.0, 0.2]
    for body in data.draw(st.lists(st.sampled_from(arm.bodies), max_size=3, unique=True)):
        call("remove_body", wa.remove_body, body)
    for joint in data.draw(st.lists(st.sampled_from(arm.joints), max_size=2, unique=True)):
        call("remove_joint", wa.remove_joint, joint)
    bodies = list(arm.bodies) + [g.physics.BodyId()] + (list(other.bodies[:3]) if other else [])
    joints = (
        list(arm.joints[:3]) + [g.physics.JointId()] + (list(other.joints[:2]) if other else [])
    )
    worlds = st.sampled_from([wa, wb])
    ops = [
        ("run_reach", lambda w, b, j: g.control.run_reach(w, arm, ctl, goal, short())),
        (
            "run_reach_other_ctl",
            lambda w, b, j: g.control.run_reach(w, other or arm, ctl, goal, short()),
        ),
        ("teleport", lambda w, b, j: arm.teleport(w, goal)),
        ("check_world", lambda w, b, j: arm.check_world(w)),
        ("motor_state", lambda w, b, j: arm.motor_state(w.read_joint_states())),
        ("hand_position", lambda w, b, j: arm.hand_position(w.read_body_states())),
        (
            "update",
            lambda w, b, j: ctl.update(w.read_joint_states(), 0.001, np.zeros(w.joint_slot_count)),
        ),
        ("controller", lambda w, b, j: g.control.ArmController(arm)),
        ("pads", lambda w, b, j: g.touch.FingerPads.build(w, arm)),
        ("remove_body", lambda w, b, j: w.remove_body(b)),
        ("remove_joint", lambda w, b, j: w.remove_joint(j)),
        (
            "set_body_pose",
            lambda w, b, j: w.set_body_pose(
                b, g.physics.Pose([0.0, 0.0, 1.0], [1.0, 0.0, 0.0, 0.0])
            ),
        ),
        (
            "set_body_velocity",
            lambda w, b, j: w.set_body_velocity(b, [0.0, 0.0, 1.0], [0.0, 0.0, 0.0]),
        ),
        ("apply_force", lambda w, b, j: w.apply_force(b, [0.0, 0.0, 1.0], [0.0, 0.0, 0.0])),
        ("set_body_motion", lambda w, b, j: w.set_body_motion(b, g.physics.MotionType.kinematic)),
        ("set_pair_collision", lambda w, b, j: w.set_pair_collision(b, bodies[0], False)),
        ("is_valid", lambda w, b, j: (w.is_valid(b), w.is_valid(j))),
        ("body_name", lambda w, b, j: w.body_name(b)),
        ("hinge", lambda w, b, j: w.add_hinge(hinge(b, bodies[1]))),
        ("step_n", lambda w, b, j: w.step_n(3)),
    ]
    for _ in range(data.draw(st.integers(1, 8))):
        name, op = data.draw(st.sampled_from(ops))
        call(
            name,
            op,
            data.draw(worlds),
            data.draw(st.sampled_from(bodies)),
            data.draw(st.sampled_from(joints)),
        )
    still_works(wa)
    still_works(wb)


def hinge(parent, child):
    d = g.physics.HingeDesc()
    d.parent = parent
    d.child = child
    return d


def shapes():
    vec3 = st.tuples(FLOATS, FLOATS, FLOATS)
    return st.one_of(
        st.builds(lambda v: g.physics.Box(list(v)), vec3),
        st.builds(g.physics.Sphere, FLOATS),
        st.builds(g.physics.Capsule, FLOATS, FLOATS),
        st.builds(g.physics.Cylinder, FLOATS, FLOATS),
        st.builds(
            lambda pts: g.physics.ConvexHull([list(p) for p in pts]), st.lists(vec3, max_size=8)
        ),
    )


@SETTINGS
@given(st.data())
def prop_descriptions(data):
    """Bodies, hinges, fixed joints and springs of any numbers (NaN, inf, negative, zero,
    huge), between any bodies (the same one, removed ones, null ids), in worlds of any
    config."""
    vec3 = st.tuples(FLOATS, FLOATS, FLOATS)

    def put(obj, field, value):
        call("set " + field, setattr, obj, field, value)

    cfg = g.physics.WorldConfig()
    if data.draw(st.booleans()):
        put(cfg, "time_step", data.draw(FLOATS))
        put(cfg, "solver_iterations", data.draw(st.integers(-5, 200)))
        put(cfg, "gravity", list(data.draw(vec3)))
        put(cfg, "max_contacts_per_pair", data.draw(st.integers(-2, 16)))
        put(cfg, "max_linear_speed", data.draw(FLOATS))
    w = call("create_world", g.physics.create_world, BACKEND, cfg) or g.physics.create_world(
        BACKEND
    )
    bodies = [g.physics.BodyId()]
    for _ in range(data.draw(st.integers(1, 5))):
        d = g.physics.BodyDesc()
        shape = call("shape", lambda: data.draw(shapes()))
        if shape is not None:
            put(d, "shape", shape)
        for field in ["mass", "friction", "restitution", "linear_damping", "angular_damping"]:
            if data.draw(st.booleans()):
                put(d, field, data.draw(FLOATS))
        put(
            d,
            "motion",
            data.draw(
                st.sampled_from(
                    [
                        g.physics.MotionType.dynamic,
                        g.physics.MotionType.kinematic,
                        g.physics.MotionType.fixed,
                    ]
                )
            ),
        )
        pose = call(
            "pose",
            lambda: g.physics.Pose(
                list(data.draw(vec3)), list(data.draw(st.tuples(FLOATS, FLOATS, FLOATS, FLOATS)))
            ),
        )
        if pose is not None:
            put(d, "pose", pose)
        for field in ["linear_velocity", "angular_velocity", "inertia"]:
            if data.draw(st.booleans()):
                put(d, field, list(data.draw(vec3)))
        b = call("add_body", w.add_body, d)
        if b is not None:
            bodies.append(b)
    if len(bodies) > 2 and data.draw(st.booleans()):
        call("remove_body", w.remove_body, bodies[-1])
    for _ in range(data.draw(st.integers(0, 3))):
        kind = data.draw(st.sampled_from(["hinge", "fixed", "spring"]))
        a, b = data.draw(st.sampled_from(bodies)), data.draw(st.sampled_from(bodies))
        if kind == "hinge":
            h = hinge(a, b)
            put(h, "limited", data.draw(st.booleans()))
            put(h, "lower", data.draw(FLOATS))
            put(h, "upper", data.draw(FLOATS))
            call("add_hinge", w.add_hinge, h)
        elif kind == "fixed":
            f = g.physics.FixedJointDesc()
            put(f, "parent", a)
            put(f, "child", b)
            call("add_fixed_joint", w.add_fixed_joint, f)
        else:
            s = g.physics.SpringDesc()
            put(s, "a", a)
            put(s, "b", b)
            for field in [
                "linear_stiffness",
                "linear_damping",
                "angular_stiffness",
                "angular_damping",
            ]:
                put(s, field, list(data.draw(vec3)))
            call("add_spring", w.add_spring, s)
    call("torques", w.set_joint_torques, np.full(w.joint_slot_count, data.draw(FLOATS)))
    for _ in range(3):
        still_works(w)


@SETTINGS
@given(st.data())
def prop_readout_views(data):
    """NumPy views of readouts while the world grows and shrinks under them (a refill that
    would reallocate under a live view is a BufferError), each view read after every call."""
    w = g.physics.create_world(BACKEND)
    bs, js = g.physics.BodyStates(), g.physics.JointStates()
    views = []
    d = g.physics.BodyDesc()
    d.shape = g.physics.Sphere(0.02)
    d.mass = 0.1
    added = []
    ops = ["add", "remove", "arm", "read_bodies", "read_joints", "view", "drop", "step"]
    for _ in range(data.draw(st.integers(1, 12))):
        op = data.draw(st.sampled_from(ops))
        if op == "add":
            d.pose = g.physics.Pose([0.0, 0.0, 0.5 + 0.1 * len(added)])
            b = call("add_body", w.add_body, d)
            if b is not None:
                added.append(b)
        elif op == "remove" and added:
            call("remove_body", w.remove_body, added.pop(data.draw(st.integers(0, len(added) - 1))))
        elif op == "arm":
            call("build", g.body.HandArm.build, w)
        elif op == "read_bodies":
            call("read_body_states", w.read_body_states, bs)
        elif op == "read_joints":
            call("read_joint_states", w.read_joint_states, js)
        elif op == "view":
            name = data.draw(
                st.sampled_from(
                    [
                        "position",
                        "orientation",
                        "linear_velocity",
                        "angular_velocity",
                        "angle",
                        "velocity",
                    ]
                )
            )
            v = call("view " + name, getattr, js if name in ("angle", "velocity") else bs, name)
            if v is not None:
                views.append(v)
        elif op == "drop" and views:
            views.pop(0)
        elif op == "step":
            call("step", w.step)
        for v in views:  # every live view reads memory that is still its readout's
            with np.errstate(all="ignore"):
                float(np.nan_to_num(v).sum())
    still_works(w)


@SETTINGS
@given(st.data())
def prop_learning_and_config(data):
    """Buffers, networks, population codes and schedules of any config, fed anything; network
    and buffer files and config text of random bytes."""
    rng = g.learn.Rng(data.draw(st.integers(0, 2**64 - 1)))
    bc = g.learn.TrainingBufferConfig()
    if data.draw(st.booleans()):
        call("buffer_config", setattr, bc, "capacity", data.draw(st.integers(-3, 300)))
        call("buffer_config", setattr, bc, "input_size", data.draw(st.integers(-3, 8)))
    buf = call("buffer", g.learn.TrainingBuffer, bc) or g.learn.TrainingBuffer()
    for _ in range(data.draw(st.integers(0, 4))):
        call("log", buf.log, data.draw(junk(6)), data.draw(junk(6)), data.draw(FLOATS))
    call("getitem", lambda: buf[data.draw(st.integers(-(2**63), 2**63 - 1))])
    rc = g.learn.ReachNetworkConfig()
    if data.draw(st.booleans()):
        call(
            "hidden",
            setattr,
            rc,
            "hidden_layers",
            data.draw(st.lists(st.integers(-2, 32), max_size=3)),
        )
        call("input_min", setattr, rc, "input_min", data.draw(junk(4)))
    reach = call("reach", g.learn.ReachNetwork, rc, rng)
    if reach is not None:
        call("goal", reach.goal, data.draw(junk(4)))
        call("noisy_goal", reach.noisy_goal, data.draw(junk(4)), data.draw(FLOATS), rng)
        call("train", reach.train, buf, g.learn.TrainConfig(), rng)
    pert = call(
        "perturbation", g.learn.PerturbationNetwork, g.learn.PerturbationNetworkConfig(), rng
    )
    if pert is not None:
        call("sample", pert.sample, data.draw(junk(4)), data.draw(FLOATS), rng)
        call("best", pert.best, data.draw(junk(4)))
    pc = g.learn.PopulationCodeConfig()
    if data.draw(st.booleans()):
        call("size", setattr, pc, "size", data.draw(st.integers(-2, 40)))
        call("min", setattr, pc, "min", data.draw(FLOATS))
        call("max", setattr, pc, "max", data.draw(FLOATS))
        call("width", setattr, pc, "tuning_width", data.draw(FLOATS))
    code = call("population_code", g.learn.PopulationCode, pc)
    if code is not None:
        call("encode", code.encode, data.draw(junk()))
        call("winner", code.winner, data.draw(junk(40)))
        call("decode", code.decode, data.draw(junk(40)))
        call("preferred", code.preferred, data.draw(st.integers(-(2**31), 2**31)))
    ac = g.learn.AnnealingConfig()
    call("initial", setattr, ac, "initial", data.draw(FLOATS))
    call("time_constant", setattr, ac, "time_constant", data.draw(FLOATS))
    sched = call("schedule", g.learn.AnnealingSchedule, ac)
    if sched is not None:
        call("value", sched.value, data.draw(st.integers(-(2**31), 2**31 - 1)))
    raw = data.draw(st.binary(max_size=200))
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "file.bin")
        with open(path, "wb") as f:
            f.write(raw)
        call("buffer_load", buf.load, path)
        if reach is not None:
            call("reach_load", reach.load, path)
        if pert is not None:
            call("perturbation_load", pert.load, path)
        call("buffer_load_folder", buf.load, d)
    text = data.draw(
        st.one_of(
            st.text(max_size=80),
            st.sampled_from(
                ['{"seed": -1}', '{"seed": 1e400}', "[" * 70, '{"stage1": {"trials": "x"}}', "{}"]
            ),
        )
    )
    call("from_json", g.experiment.ExperimentConfig.from_json, text)


@SETTINGS
@given(st.data())
def prop_scene_and_vision(data):
    """Targets of any size, mesh files of random bytes, the sampler and the retina fed
    anything."""
    call(
        "cylinder", g.scene.Target.cylinder, data.draw(FLOATS), data.draw(FLOATS), data.draw(FLOATS)
    )
    raw = data.draw(
        st.one_of(
            st.binary(max_size=300),
            st.sampled_from(
                [b"v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"]
            ),
        )
    )
    ext = data.draw(st.sampled_from(["obj", "stl", "ply", "gltf", "off", "xyz"]))
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "mesh." + ext)
        with open(path, "wb") as f:
            f.write(raw)
        t = call("from_mesh", g.scene.Target.from_mesh, path, data.draw(FLOATS), data.draw(FLOATS))
        if t is not None:
            call("body_desc", t.body_desc, g.physics.Pose())
        call("from_mesh_folder", g.scene.Target.from_mesh, d)
    sampler = SAMPLER
    call("touch_point", sampler.touch_point, data.draw(junk(6)))
    call("in_set", sampler.in_set, data.draw(junk(4)), g.scene.TargetSet.training)
    call(
        "grid",
        sampler.grid,
        list(data.draw(st.tuples(st.integers(-2, 6), st.integers(-2, 6), st.integers(-2, 6)))),
    )
    call(
        "draw_many",
        sampler.draw_many,
        g.scene.TargetStream.training(data.draw(st.integers(0, 2**64 - 1))),
        data.draw(st.integers(-3, 5)),
    )
    retina = RETINA
    call("project", retina.project, data.draw(junk(4)))
    call("to_camera", retina.to_camera, data.draw(junk(4)))
    call("normalise", retina.normalise, data.draw(junk(4)))


SAMPLER = None
RETINA = None
PROPERTIES = {
    p.__name__: p
    for p in [
        prop_arrays_into_arm_and_world,
        prop_stale_ids_and_foreign_worlds,
        prop_descriptions,
        prop_readout_views,
        prop_learning_and_config,
        prop_scene_and_vision,
    ]
}


def main(backend, name):
    global BACKEND, SAMPLER, RETINA
    BACKEND = backend
    warnings.simplefilter("ignore")  # NumPy's casts of NaN and overflows, the pads' warnings
    SAMPLER = g.scene.TargetSampler()
    RETINA = g.vision.Retina(g.vision.RetinaSpec())
    PROPERTIES[name]()
    print("property held", flush=True)


@pytest.mark.parametrize("name", sorted(PROPERTIES))
def test_the_bound_api_raises_or_returns_and_never_crashes(backend, name):
    r = subprocess.run(
        [sys.executable, os.path.abspath(__file__), backend, name],
        capture_output=True,
        text=True,
        timeout=900,
        env={**os.environ, "PYTHONFAULTHANDLER": "1"},
    )
    assert r.returncode == 0 and "property held" in r.stdout, (
        f"exit {r.returncode} (negative: killed by a signal); the last calls:\n"
        f"{r.stdout[-2000:]}\n{r.stderr[-4000:]}"
    )


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
