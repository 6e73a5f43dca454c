"""The scene and the retina from Python: targets, meshes, the presenter, the sampler, the retina
image as a NumPy array, and the ``graspling retina`` command."""

import json
import math
import pathlib
import zlib

import graspling as g
import numpy as np
import pytest
from graspling.cli import main

MESHES = pathlib.Path(__file__).resolve().parents[2] / "data" / "meshes"


def test_default_target_is_the_cylinder():
    t = g.scene.Target()
    assert t.mass == pytest.approx(0.1)
    assert t.volume == pytest.approx(math.pi * 0.03**2 * 0.12)
    v, tri = t.surface
    assert v.shape[1] == 3 and tri.shape[1] == 3
    assert np.abs(v[:, 0]).max() == pytest.approx(0.06)
    # Bounds for the pads' wake test: a sphere through the rims, a capsule along the axis.
    assert t.bounding_radius == pytest.approx(math.hypot(0.03, 0.06))
    assert (t.capsule_half_length, t.capsule_radius) == pytest.approx((0.06, 0.03))


@pytest.mark.parametrize(
    "name,scale",
    [("box.obj", 1.0), ("hex_prism.stl", 0.001), ("icosphere.ply", 1.0), ("wedge.gltf", 1.0)],
)
def test_shipped_meshes_load(name, scale):
    v, tri = g.scene.load_mesh(str(MESHES / name), scale)
    assert len(tri) >= 8 and np.abs(v).max() < 0.05  # metres
    t = g.scene.Target.from_mesh(str(MESHES / name), scale, 500.0)
    assert t.mass == pytest.approx(500.0 * t.volume)


def test_broken_mesh_raises_mesh_error():
    with pytest.raises(g.MeshError, match=r"open_box\.obj.*not closed"):
        g.scene.Target.from_mesh(str(MESHES / "open_box.obj"))
    with pytest.raises(g.ConfigError, match="no such file"):  # MeshError is a ConfigError
        g.scene.load_mesh(str(MESHES / "missing.obj"))
    with pytest.raises(ValueError):
        g.scene.load_mesh(str(MESHES / "missing.obj"))


def test_presenter_holds_then_releases(backend):
    w = g.physics.create_world(backend)
    t = g.scene.Target()
    p = g.scene.Presenter()
    hold = np.array([0.4, 0.0, -0.2])
    body = p.present(w, t, g.physics.Pose(hold, np.array([1.0, 0, 0, 0])))
    s = g.physics.BodyStates()
    for _ in range(500):
        w.read_body_states(s)
        p.apply(w, s)
        w.step()
    w.read_body_states(s)
    assert np.linalg.norm(s.position[body.index] - hold) < 1e-3
    p.release()
    assert not p.held
    for _ in range(200):
        w.read_body_states(s)
        p.apply(w, s)
        w.step()
    w.read_body_states(s)
    assert hold[2] - s.position[body.index][2] == pytest.approx(0.5 * 9.81 * 0.2**2, rel=0.02)


def test_sampler_streams_and_grid():
    s = g.scene.TargetSampler()
    train = s.positions(g.scene.TargetStream.training(3), 500)
    test = s.positions(g.scene.TargetStream.test(3), 500)
    assert train.shape == (500, 3)
    d = np.linalg.norm(train - np.asarray(s.hand_start), axis=1)
    assert abs(d.mean() - 0.40) < 0.04
    gap = np.linalg.norm(train[:, None, :] - test[None, :, :], axis=2).min()
    assert gap >= 2 * s.config.split_margin
    again = s.positions(g.scene.TargetStream.training(3), 500)
    assert np.array_equal(train, again)
    grid = s.grid()
    assert len(grid) == 49
    arm = g.body.ArmModel()
    r = g.scene.solve_touch_ik(arm, s.config.touch_point, grid[10].position)
    assert r.error < 0.01


def test_retina_image_is_a_numpy_array_and_centroid_is_the_projection():
    r = g.vision.Retina()
    t = g.scene.Target()
    f = r.look(t, g.physics.Pose(np.array([0.25, 0.0, -0.05]), np.array([1.0, 0, 0, 0])))
    img = f.image
    assert isinstance(img, np.ndarray) and img.dtype == np.uint8
    assert img.shape == (r.spec.height, r.spec.width)
    assert (img > 0).sum() == f.pixel_count > 0
    assert f.seen and f.location is not None
    assert np.allclose(f.centroid_pixels, [r.spec.width / 2, r.spec.height / 2], atol=1e-9)
    assert f.location[2] == pytest.approx(0.80)
    far = r.look(t, g.physics.Pose(np.array([3.0, 0.0, -0.3]), np.array([1.0, 0, 0, 0])))
    assert (
        not far.seen and far.location is None and far.visibility == g.vision.Visibility.outside_fov
    )


def test_retina_spec_is_validated():
    spec = g.vision.RetinaSpec()
    spec.horizontal_fov = -1.0
    with pytest.raises(g.ConfigError, match="RetinaSpec.horizontal_fov"):
        g.vision.Retina(spec)


def test_retina_command_writes_a_png(backend, tmp_path, capsys):
    png = tmp_path / "retina.png"
    assert (
        main(
            [
                "retina",
                "--backend",
                backend,
                "--target",
                "0.35",
                "0.1",
                "-0.2",
                "--png",
                str(png),
                "--json",
            ]
        )
        == 0
    )
    out = json.loads(capsys.readouterr().out)
    assert out["seen"] and out["backend"] == backend
    assert out["depth_m"] == pytest.approx(0.95, abs=1e-3)
    data = png.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    w, h = int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")
    assert (w, h) == (4 * out["image_size_px"][0], 4 * out["image_size_px"][1])
    # Decode the single IDAT: the centroid cross is red.
    start = data.index(b"IDAT") + 4
    length = int.from_bytes(data[start - 8 : start - 4], "big")
    raw = zlib.decompress(data[start : start + length])
    rows = np.frombuffer(raw, np.uint8).reshape(h, 1 + 3 * w)[:, 1:].reshape(h, w, 3)
    u, v = (int(c * 4) for c in out["centroid_px"])
    assert tuple(rows[v, u]) == (255, 0, 0)


def test_retina_command_reports_unseen(capsys):
    assert main(["retina", "--target", "3.0", "0.0", "-0.3"]) == 0
    assert "NOT seen" in capsys.readouterr().out
