import graspling as g
import numpy as np
import pytest


def test_available_backends_lists_both_engines():
    names = g.physics.available_backends()
    assert "bullet" in names and "ode" in names
    assert g.physics.default_backend() == "bullet"
    assert "double" in g.physics.backend_description("bullet")


def test_worlds_of_both_engines_step_in_parallel_in_the_package(backend):
    # ODE's steps run at once on different threads only where its dRand is the backend's own
    # (docs/backends.md); the package's extension module must be such a place.
    assert g.physics.create_world(backend).capabilities.parallel_worlds


def test_unknown_backend_is_a_python_exception_naming_it():
    with pytest.raises(g.BackendError, match="havok.*available: bullet, ode"):
        g.physics.create_world("havok")


def test_bad_world_config_names_the_field():
    c = g.physics.WorldConfig()
    c.time_step = -1.0
    with pytest.raises(g.ConfigError, match="WorldConfig.time_step"):
        g.physics.create_world("bullet", c)


def test_free_fall_and_states_are_numpy_views(backend):
    w = g.physics.create_world(backend)
    d = g.physics.BodyDesc()
    d.shape = g.physics.Sphere(0.05)
    d.mass = 1.0
    d.pose = g.physics.Pose([0.0, 0.0, 1.0])
    b = w.add_body(d)
    states = g.physics.BodyStates()
    w.read_body_states(states)
    pos = states.position  # a view: refreshed in place by the next read
    assert pos.shape == (1, 3)
    assert w.step_n(100).ok
    w.read_body_states(states)
    t = 100 * w.config.time_step
    assert pos[b.index, 2] == pytest.approx(1.0 - 0.5 * 9.81 * t * t, abs=9.81 * t * 1e-3)
    assert not pos.flags.owndata


def test_stale_body_id_raises(backend):
    w = g.physics.create_world(backend)
    d = g.physics.BodyDesc()
    b = w.add_body(d)
    w.remove_body(b)
    assert not w.is_valid(b)
    with pytest.raises(g.StaleIdError):
        w.set_body_pose(b, g.physics.Pose())


def test_set_body_states_moves_several_bodies_or_none(backend):
    w = g.physics.create_world(backend)
    bodies = []
    for i in range(3):
        d = g.physics.BodyDesc()
        d.shape = g.physics.Sphere(0.02)
        d.pose = g.physics.Pose([0.2 * i, 0.0, 1.0])
        bodies.append(w.add_body(d))
    poses = [g.physics.Pose([0.1 * i, 0.3, 0.5]) for i in range(3)]
    linear = np.array([[0.0, 0.0, 1.0], [0.5, 0.0, 0.0], [0.0, -0.5, 0.0]])
    angular = np.zeros((3, 3))
    w.set_body_states(bodies, poses, linear, angular)
    states = g.physics.BodyStates()
    w.read_body_states(states)
    assert states.position[:, 1] == pytest.approx([0.3, 0.3, 0.3])
    assert states.linear_velocity == pytest.approx(linear)
    bad = linear.copy()
    bad[2, 0] = np.nan
    with pytest.raises(g.ConfigError, match=r"set_body_states\.linear\[2\]"):
        w.set_body_states(bodies, [g.physics.Pose([0.0, 0.0, 2.0])] * 3, bad, angular)
    with pytest.raises(g.ConfigError, match="one pose and two velocities per body"):
        w.set_body_states(bodies, poses[:2], linear, angular)
    w.read_body_states(states)
    assert states.position[:, 2] == pytest.approx([0.5, 0.5, 0.5])  # nothing moved


def test_zero_mass_body_names_the_field(backend):
    w = g.physics.create_world(backend)
    d = g.physics.BodyDesc()
    d.name = "target"
    d.mass = 0.0
    with pytest.raises(g.ConfigError, match=r"BodyDesc\(target\)\.mass"):
        w.add_body(d)


def test_contacts_of_a_resting_box(backend):
    w = g.physics.create_world(backend)
    ground = g.physics.BodyDesc()
    ground.shape = g.physics.Box([1.0, 1.0, 0.1])
    ground.motion = g.physics.MotionType.fixed
    ground.pose = g.physics.Pose([0, 0, -0.1])
    w.add_body(ground)
    box = g.physics.BodyDesc()
    box.shape = g.physics.Box([0.05, 0.05, 0.05])
    box.mass = 1.0
    box.pose = g.physics.Pose([0, 0, 0.05])
    bid = w.add_body(box)
    w.step_n(300)
    contacts = w.read_contacts()
    assert contacts
    up = sum(c.normal_force * c.normal[2] * (1 if c.body_a == bid else -1) for c in contacts)
    assert up == pytest.approx(9.81, rel=0.05)
