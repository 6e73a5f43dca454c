import json

import graspling as g
import numpy as np
import pytest
from graspling.cli import main


def test_pad_spec_validation():
    s = g.touch.PadSpec()
    assert (s.rows, s.columns, s.layers, s.surface_links, s.cubes) == (3, 3, 2, 9, 18)
    s.validate()
    s.cube_size = 0.0
    with pytest.raises(g.ConfigError, match="PadSpec.cube_size"):
        s.validate()
    s = g.touch.PadSpec()
    s.anchor.stiffness = np.array([50.0, -1.0, 50.0])
    with pytest.raises(g.ConfigError, match="PadSpec.anchor.stiffness"):
        s.validate()
    assert g.touch.PadSpec().max_explicit_time_step() == pytest.approx(2.0 / np.sqrt(450 / 0.0005))


def test_pads_on_the_hand_and_touch_arrays_are_views(backend):
    world = g.physics.create_world(backend)
    arm = g.body.HandArm.build(world)
    pads = g.touch.FingerPads.build(world, arm)
    assert len(pads) == 3 and pads.names == ["index_pad", "middle_pad", "thumb_pad"]
    touch = g.touch.TouchSystem(arm, pads)
    m = touch.meissner
    assert m.shape == (3, 9) and touch.pacinian.shape == (3, 9) and touch.slip.shape == (3, 9)
    assert touch.part_names[-1] == "palm" and touch.part_touch.shape == (len(touch.part_names),)
    for _ in range(50):
        touch.step(world, pads)
    # The same array object sees the new readings: no copies per step.
    assert m.base is not None and not m.flags.owndata
    p = touch.pacinian
    assert np.all(p < 0.0005)  # at rest: only the pads' own sag
    assert touch.total_touch == pytest.approx(float(touch.part_touch.sum()))
    assert touch.intact


def test_watch_bounds_are_checked():
    world = g.physics.create_world(g.physics.default_backend())
    arm = g.body.HandArm.build(world)
    pads = g.touch.FingerPads.build(world, arm)
    body = g.physics.BodyId()
    pads.watch(body, 0.1, 0.1, 0.02)  # sphere and capsule
    pads.watch(body, 0.1)  # the sphere alone
    with pytest.raises(g.ConfigError, match="WatchBounds.capsule_half_length"):
        pads.watch(body, 0.1, -0.1, 0.02)
    with pytest.raises(g.ConfigError, match="WatchBounds.radius"):
        pads.watch(body, -0.1)


def test_press_light_then_firm(backend):
    s = g.touch.PressScenario(backend)
    light = s.press(0.0003)
    firm = s.press(0.003)
    assert light["ok"] and firm["ok"]
    assert max(light["meissner_n"]) > 0.005 and light["mean_pacinian_m"] < 0.00025
    assert firm["force_n"] > 1.0 and firm["mean_pacinian_m"] > 0.001


def test_bullet_warns_above_the_pad_time_step_bound():
    if "bullet" not in g.physics.available_backends():
        pytest.skip("no bullet")
    cfg = g.physics.WorldConfig()
    cfg.time_step = 0.003
    world = g.physics.create_world("bullet", cfg)
    arm = g.body.HandArm.build(world)
    with pytest.warns(RuntimeWarning, match="stable bound"):
        g.touch.FingerPads.build(world, arm)


def test_reward_grades(backend):
    s = g.touch.GraspScenario(backend)
    assert s.reach() and s.present()
    assert g.touch.tactile_reward(s.touch).grade == g.touch.TouchGrade.none
    assert s.close()
    r = g.touch.tactile_reward(s.touch)
    assert r.grade == g.touch.TouchGrade.opposition and 1 < r.value < 2
    assert g.touch.tactile_reward(s.touch, stable_grasp=True).value == 3.0
    t = s.test()
    assert t.stable, t.reason


def test_touch_demo_command(backend, tmp_path):
    assert main(["touch-demo", "--backend", backend, "--out", str(tmp_path)]) == 0
    data = json.loads((tmp_path / "touch_demo.json").read_text())
    light, firm = data["presses"]["light"], data["presses"]["firm"]
    assert len(light["meissner_n"]) == 9 and len(firm["pacinian_m"]) == 9
    assert firm["force_n"] > light["force_n"] and firm["mean_pacinian_m"] > light["mean_pacinian_m"]
    for name in ("light", "firm"):
        png = tmp_path / f"touch_{name}.png"
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
