"""The viewer: a logged trial replayed to the same outcome and state hash on each backend, a
trial drawn headless to PNG and GIF, the browser viewer steered through headless Chromium,
and the bad input it refuses (docs/viewer.md)."""

from __future__ import annotations

import json
import shutil
import socket
import time
from pathlib import Path

import graspling as gr
import numpy as np
import pytest
from graspling.cli import main
from graspling.viewer import RunError, RunFolder
from PIL import Image
from test_experiment import experiment, snapshot, tiny_config, write_config

g = gr._graspling
_RUNS: dict[str, Path] = {}


@pytest.fixture(scope="module")
def run_root(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("viewer-runs")


@pytest.fixture
def run(backend: str, run_root: Path) -> Path:
    """The tiny experiment on `backend`, run once for the module."""
    if backend not in _RUNS:
        out = run_root / backend
        assert (
            experiment(backend, write_config(run_root, tiny_config(), f"{backend}.json"), out) == 0
        )
        _RUNS[backend] = out
    return _RUNS[backend]


def test_every_logged_trial_replays_to_its_outcome_and_state_hash(run: Path) -> None:
    folder = RunFolder(run)
    assert len(folder.trials) > 20
    kinds = {(t.stage, t.phase) for t in folder.trials}
    assert {(1, "train"), (1, "eval"), (2, "train"), (2, "eval"), (2, "eval_noperturb")} <= kinds
    before = snapshot(run)
    for trial in folder.trials:
        rep = folder.replay(trial, every_steps=200)
        assert (rep.outcome, rep.state_hash, rep.steps) == (
            trial.end,
            trial.state_hash,
            trial.steps,
        ), trial.label
        assert trial.end == "unseen" or trial.state_hash != 0
        assert rep.frames[0].step == 0 and rep.frames[-1].step == rep.steps
    assert snapshot(run) == before  # nothing written into the run folder


def test_a_replay_shows_the_perturbation_and_its_removal(run: Path) -> None:
    folder = RunFolder(run)
    trial = next(
        t
        for t in folder.find(2, "train")
        if t.end not in ("unseen", "failed") and np.any(t.perturbation)
    )
    rep = folder.replay(trial, every_steps=50)
    assert rep.matches
    assert np.allclose(np.asarray(rep.result.perturbation), trial.perturbation)
    assert 0 < rep.removal_time <= rep.frames[-1].time
    # Each frame's body rows are the replay's parts.
    assert rep.frames[-1].positions.shape[0] > max(p.slot for p in rep.parts)


def _image_checks(path: Path) -> np.ndarray:
    img = np.asarray(Image.open(path).convert("RGB"))
    assert img.shape[0] > 200 and img.shape[1] > 400
    colours = len(np.unique(img.reshape(-1, 3), axis=0))
    assert colours > 50, f"{path}: {colours} colours: blank or flat"
    # The arm's skin tone covers a good part of the fixed camera's view.
    skin = np.all(np.abs(img.astype(int) - [220, 178, 148]) < 60, axis=2) & (
        img[..., 0] > img[..., 2] + 30
    )
    assert skin.mean() > 0.005, f"{path}: almost no arm in view ({skin.mean():.4f})"
    return img


def test_render_draws_a_logged_trial_to_png_and_gif(
    run: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    folder = RunFolder(run)
    row = next(t.row for t in folder.trials if t.stage == 2 and t.end not in ("unseen", "failed"))
    png = tmp_path / "trial.png"
    assert main(["render", "--run", str(run), "--trial", str(row), "--out", str(png)]) == 0
    assert "the same as logged" in capsys.readouterr().out
    _image_checks(png)
    gif = tmp_path / "trial.gif"
    assert (
        main(
            ["render", "--run", str(run), "--trial", str(row), "--out", str(gif), "--every", "200"]
        )
        == 0
    )
    with Image.open(gif) as im:
        assert im.n_frames > 3


def test_render_draws_a_fresh_trial(backend: str, tmp_path: Path) -> None:
    out = tmp_path / "fresh.png"
    assert (
        main(
            [
                "render",
                "--backend",
                backend,
                "--target",
                "0.35",
                "0.05",
                "-0.05",
                "--stage",
                "1",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    _image_checks(out)
    video = tmp_path / "fresh.mp4"
    args = ["render", "--backend", backend, "--target", "0.35", "0.05", "-0.05", "--every", "100"]
    assert main([*args, "--out", str(video)]) == 0
    head = video.read_bytes()[:12]
    assert head[4:8] == b"ftyp", "not an MP4 file"
    assert main([*args, "--out", str(tmp_path / "fresh.avi")]) == 2


def test_render_and_view_refuse_bad_runs(
    run: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    before = snapshot(run)
    folder = RunFolder(run)
    n = len(folder.trials)
    assert (
        main(["render", "--run", str(run), "--trial", str(n), "--out", str(tmp_path / "x.png")])
        == 2
    )
    assert f"logged {n} trials (numbers 0-{n - 1})" in capsys.readouterr().err
    assert main(["render", "--run", str(run), "--trial", "0", "--out", str(run / "x.png")]) == 2
    assert "never writes there" in capsys.readouterr().err
    assert (
        main(
            [
                "render",
                "--run",
                str(tmp_path / "none"),
                "--trial",
                "0",
                "--out",
                str(tmp_path / "x.png"),
            ]
        )
        == 2
    )
    assert "not a folder" in capsys.readouterr().err
    assert snapshot(run) == before
    # A run of another version: refused by name, for render and for view.
    other = tmp_path / "other"
    shutil.copytree(run, other)
    report = json.loads((other / "report.json").read_text())
    report["graspling_version"] = "0.0.1"
    (other / "report.json").write_text(json.dumps(report))
    with pytest.raises(RunError, match="written by graspling 0.0.1"):
        RunFolder(other)
    assert main(["view", "--run", str(other), "--port", str(_free_port())]) == 2
    assert "written by graspling 0.0.1" in capsys.readouterr().err
    # trials.csv from before the per-trial state hashes.
    old = tmp_path / "old"
    shutil.copytree(run, old)
    text = (old / "trials.csv").read_text().replace("state_hash", "hash_of_state", 1)
    (old / "trials.csv").write_text(text)
    with pytest.raises(RunError, match="no state_hash column"):
        RunFolder(old)


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port: int = s.getsockname()[1]
        return port


def test_view_refuses_a_port_in_use(capsys: pytest.CaptureFixture[str]) -> None:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        s.listen()
        port = s.getsockname()[1]
        assert main(["view", "--port", str(port)]) == 2
    err = capsys.readouterr().err
    assert f"--port {port}" in err and "pick another" in err


def test_the_browser_moves_the_elbow(backend: str, tmp_path: Path) -> None:
    playwright = pytest.importorskip("playwright.sync_api")
    from graspling.viewer.app import Viewer

    viewer = Viewer(backend, port=_free_port())
    try:
        elbow0 = float(viewer.episode.goal[2])
        angle0 = float(viewer.episode.motor_state[2])
        with playwright.sync_playwright() as p:
            browser = p.chromium.launch(
                executable_path=shutil.which("chromium") or None,
                headless=True,
                args=["--no-sandbox", "--enable-unsafe-swiftshader", "--use-angle=swiftshader"],
            )
            page = browser.new_page(viewport={"width": 1400, "height": 1000})
            page.goto(f"http://127.0.0.1:{viewer.port}")
            sliders = page.locator("[role=slider]")
            sliders.first.wait_for(timeout=30000)
            page.get_by_text("Connected").wait_for(timeout=30000)
            elbow = sliders.nth(2)  # yaw, pitch, elbow, twist, closure: the manual controller's

            def goal_moved(seconds: float) -> bool:
                deadline = time.monotonic() + seconds
                while time.monotonic() < deadline:
                    if abs(float(viewer.episode.goal[2]) - elbow0) >= 0.05:
                        return True
                    time.sleep(0.1)
                return False

            # Drag the elbow's thumb away from where it is (a drag the page was still laying
            # out for is tried again); at last, the slider's own keys (Home: its minimum).
            for _ in range(3):
                box = elbow.bounding_box()
                track = elbow.locator("xpath=..").bounding_box()
                assert box is not None and track is not None
                y = box["y"] + box["height"] / 2
                side = 0.2 if box["x"] > track["x"] + track["width"] / 2 else 0.8
                page.mouse.move(box["x"] + box["width"] / 2, y)
                page.mouse.down()
                page.mouse.move(track["x"] + side * track["width"], y, steps=8)
                page.mouse.up()
                if goal_moved(5):
                    break
            else:
                elbow.focus()
                page.keyboard.press("Home")
                goal_moved(10)
            goal = float(viewer.episode.goal[2])
            assert abs(goal - elbow0) >= 0.05, "the elbow's goal did not follow the slider"
            page.get_by_text("paused").click()  # run the simulation
            deadline = time.monotonic() + 30
            while time.monotonic() < deadline:
                if abs(float(viewer.episode.motor_state[2]) - angle0) > 0.05:
                    break
                time.sleep(0.2)
            assert abs(float(viewer.episode.motor_state[2]) - angle0) > 0.05, (
                "the elbow did not move"
            )
            assert np.sign(float(viewer.episode.motor_state[2]) - angle0) == np.sign(goal - elbow0)
            # The buttons: pause again, step 10 ms, reset.
            page.get_by_text("paused").click()
            deadline = time.monotonic() + 10
            while not viewer.paused and time.monotonic() < deadline:
                time.sleep(0.05)
            assert viewer.paused
            with viewer.lock:  # a batch of steps under way ends first
                steps = int(viewer.episode.steps)
            page.get_by_role("button", name="step 10 ms").click()
            deadline = time.monotonic() + 10
            while viewer.episode.steps == steps and time.monotonic() < deadline:
                time.sleep(0.05)
            with viewer.lock:  # the button's ten steps run under the lock
                assert viewer.episode.steps == steps + 10
            page.get_by_role("button", name="reset").click()
            deadline = time.monotonic() + 10
            while viewer.episode.steps != 0 and time.monotonic() < deadline:
                time.sleep(0.05)
            assert viewer.episode.steps == 0
            shot = tmp_path / "viewer.png"
            page.screenshot(path=str(shot))
            browser.close()
        img = np.asarray(Image.open(shot).convert("RGB")).astype(float)
        assert img.std() > 5 and len(np.unique(img.reshape(-1, 3), axis=0)) > 100, (
            "a blank screenshot"
        )
    finally:
        viewer.close()


def test_the_viewer_controls(backend: str, run: Path) -> None:
    """Every control of the GUI, through the methods its widgets call."""
    from graspling.viewer.app import Viewer

    folder = RunFolder(run)
    before = snapshot(run)
    viewer = Viewer(backend, run=folder, port=_free_port())
    try:
        assert viewer.paused and not viewer.episode.over
        # A typed target: presented where the hand reaches it; one out of reach refused.
        spot = np.asarray(viewer.sampler.grid()[0].position)
        viewer.present_at(spot)
        assert np.linalg.norm(np.asarray(viewer.episode.where.position) - spot) < 0.01
        assert viewer.episode.steps == 0
        viewer.present_at([3.0, 3.0, 3.0])
        assert "cannot reach" in viewer.status_md.content
        # A new target from the sampler.
        first = np.asarray(viewer.where.position)
        viewer.reset(viewer.sampler.draw(viewer.stream))
        assert not np.allclose(np.asarray(viewer.where.position), first)
        # Pause, step.
        viewer.step(10)
        assert viewer.episode.steps == 10 and viewer.frame.step == 10
        # Trials with the run's networks.
        viewer.run_trial(1)
        assert viewer.status_md.content.startswith("Stage 1 trial:") and viewer.episode.over
        viewer.run_trial(2)
        assert viewer.status_md.content.startswith("Stage 2 trial:") and viewer.episode.over
        # The sliders show the goal the trial left, not the one they were last dragged to.
        goal = np.asarray(viewer.episode.goal)
        assert all(abs(s.value - goal[k]) <= 0.005 for k, s in enumerate(viewer.sliders))
        # The stable-grasp test and the release, each on a fresh episode.
        viewer.reset()
        viewer.test_grasp()
        assert viewer.status_md.content.startswith("stable-grasp test:") and viewer.episode.over
        viewer.reset()
        viewer.release()
        assert viewer.status_md.content.startswith("released:") and viewer.episode.over
        viewer.test_grasp()
        assert "over" in viewer.status_md.content
        # The touch channels.
        for channel in ("meissner", "pacinian", "slip"):
            viewer._set_channel(channel)
            assert viewer.channel == channel
        # A replay and its timeline.
        row = next(
            t.row for t in folder.trials if t.stage == 2 and t.end not in ("unseen", "failed")
        )
        rep = viewer.replay_trial(row)
        assert rep.matches and "the same as logged" in viewer.status_md.content
        assert viewer.timeline.max == len(rep.frames) - 1
        viewer.timeline.value = 0
        viewer._scrub()
        assert viewer.frame is rep.frames[0]
        with pytest.raises(RunError, match="logged"):
            viewer.replay_trial(len(folder.trials))
        # The backend, switched without restarting.
        other = next((b for b in g.physics.available_backends() if b != backend), backend)
        viewer.switch_backend(other)
        assert viewer.backend == other and viewer.setup.backend == other
        viewer.step(5)
        assert viewer.episode.steps == 5
    finally:
        viewer.close()
    assert snapshot(run) == before


def test_trials_need_a_run(backend: str) -> None:
    from graspling.viewer.app import Viewer

    viewer = Viewer(backend, port=_free_port())
    try:
        viewer.run_trial(2)
        assert "--run" in viewer.status_md.content and not viewer.episode.over
    finally:
        viewer.close()
