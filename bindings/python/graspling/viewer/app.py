"""``graspling view``: the simulation in a browser (viser), steered by hand.

viser serves a three.js scene and a GUI over a websocket from Python alone (a pip wheel with
its web client built in; no Node, no display): it runs on a laptop and, through an SSH tunnel
or ``--host``, on a remote machine. The scene shows every body the engine simulates (arm links,
phalanges, each pad cube, the target), the contact points with force lines, and the retina's
camera frustum with its image. The GUI is the paper's manual controller: a slider per motor
dimension setting the goal the PID drives to, with buttons to present a target, release it,
run a Stage 1 or Stage 2 trial with a run's networks, run the stable-grasp test, pause, step
and reset, and the backend switchable. With ``--run DIR`` a replay panel re-simulates any
trial the run logged and steps through its frames on a timeline.
"""

from __future__ import annotations

import socket
import threading
import time
from typing import Any

import numpy as np
import numpy.typing as npt

from .. import _graspling as g
from .geometry import parts_of
from .panels import heatmap, joints_table, parts_table, retina_image
from .record import CHANNELS, Frame, Recorder, capture
from .render import FORCE_SCALE
from .runs import Replay, RunError, RunFolder

MOTOR_LABELS = (
    "shoulder yaw (rad)",
    "shoulder pitch (rad)",
    "elbow (rad)",
    "forearm twist (rad)",
    "finger closure",
)
# Physics steps between the frames shown while a trial or a test runs inside the library.
LIVE_STEPS = 25
# s of simulated time per GUI refresh while running (the sim runs as fast as it can between).
REFRESH_SECONDS = 0.05
# rad (closure: fraction): a slider is moved to the goal when they differ by more than this,
# so a user's drag (which sets the goal itself) is never fought.
SLIDER_SYNC = 0.005


class ViewerError(RuntimeError):
    """The viewer cannot start (a port in use, a bad run folder or config)."""


def check_port(host: str, port: int) -> None:
    """ViewerError unless (host, port) is free to listen on."""
    if not 0 <= port <= 65535:
        raise ViewerError(f"--port {port}: must be in 0..65535")
    with socket.socket(socket.AF_INET6 if ":" in host else socket.AF_INET) as s:
        try:
            s.bind((host, port))
        except OSError as e:
            raise ViewerError(
                f"--port {port}: cannot listen on {host}:{port} ({e.strerror}); another program "
                "(or viewer) is using it: pick another with --port"
            ) from None


class Viewer:
    """The viewer's state: one live Episode, the scene and the GUI bound to it.

    Every call that touches the episode holds `lock`; the simulation runs in its own thread."""

    def __init__(
        self,
        backend: str | None = None,
        config: g.experiment.ExperimentConfig | None = None,
        run: RunFolder | None = None,
        host: str = "127.0.0.1",
        port: int = 8080,
    ) -> None:
        import viser

        self.run = run
        self.config = config or (run.config if run else g.experiment.ExperimentConfig())
        self.backend = backend or (run.backend if run else g.physics.default_backend())
        if self.backend not in g.physics.available_backends():
            raise ViewerError(
                f"--backend {self.backend}: not in this build ({', '.join(g.physics.available_backends())})"
            )
        check_port(host, port)
        self.lock = threading.RLock()
        self.paused = True
        self.channel = "meissner"
        self.replay: Replay | None = None
        self.server = viser.ViserServer(host=host, port=port, verbose=False)
        if self.server.get_port() != port and port != 0:
            self.server.stop()
            raise ViewerError(f"--port {port}: in use (viser moved to {self.server.get_port()})")
        self.host, self.port = host, self.server.get_port()
        self._build_world()
        self._build_gui()
        self.reset()
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._loop, name="graspling-view", daemon=True)
        self._thread.start()

    # --- the simulation ------------------------------------------------------------------
    def _build_world(self) -> None:
        s1 = self.config.resolved_stage1()
        self.stage1 = g.experiment.Stage1(s1, self.backend)
        self.setup = self.stage1.setup
        self.sampler = g.scene.TargetSampler(self.setup.arm, s1.sampler)
        self.stream = g.scene.TargetStream.training(int(self.config.seed) + 7919)
        self.grasp_config = self.config.resolved_stage2().trial
        self.where = self.sampler.grid()[len(self.sampler.grid()) // 2]

    def reset(self, where: g.scene.TargetSample | None = None) -> None:
        """A fresh episode (the arm at rest), presenting `where` (None: the current target)."""
        with self.lock:
            if where is not None:
                self.where = where
            self.episode = g.experiment.Episode(self.setup, self.where, self.grasp_config.presenter)
            self.parts = parts_of(self.episode)
            self._draw_bodies()
            self.status(f"target at {np.round(np.asarray(self.where.position), 3).tolist()} m")
            self.show(capture(self.episode))

    def set_goal(self, goal: npt.ArrayLike) -> None:
        """The PID's goal motor state (shape (5,)), as the sliders set it."""
        with self.lock:
            if self.episode.over:
                self.status("the episode is over: reset to go on")
                return
            self.episode.set_goal(np.asarray(goal, float))

    def step(self, n: int = 1) -> None:
        with self.lock:
            if not self.episode.over:
                self.episode.step(n)
            self.show(capture(self.episode))

    def _loop(self) -> None:
        n = max(1, round(REFRESH_SECONDS / float(self.episode.time_step)))
        while not self._stop.is_set():
            if self.paused or self.episode.over:
                time.sleep(0.05)
                continue
            t0 = time.monotonic()
            with self.lock:  # paused is checked again under the lock: a pause holds at once
                if not self.paused and not self.episode.over:
                    self.step(n)
            time.sleep(max(0.0, REFRESH_SECONDS - (time.monotonic() - t0)))

    def close(self) -> None:
        self._stop.set()
        self._thread.join(timeout=5)
        self.server.stop()

    # --- trials --------------------------------------------------------------------------
    def run_trial(self, stage: int) -> None:
        """One Stage 1 or Stage 2 trial at the current target with the run's networks, drawn as
        it runs."""
        if self.run is None:
            self.status("a trial needs a run's networks: start the viewer with --run DIR")
            return
        with self.lock:
            reach, perturb = self.run.networks(self.backend)
            self.reset()
            e = self.episode
            if not e.seen:
                self.status("the retina does not see this target")
                return
            goal = np.asarray(reach.goal(e.retina_location))
            with_watch = Recorder(e, LIVE_STEPS, self.show)
            if stage == 2 and perturb is not None:
                pert = np.asarray(perturb.best(goal).perturbation)
                with with_watch:
                    r = e.reach_to_grasp(self.grasp_config, goal, pert)
                self.status(
                    f"Stage 2 trial: {r.outcome}; perturbation {np.round(pert, 3).tolist()} rad, removed at {r.removal_time:.2f} s"
                )
            else:
                with with_watch:
                    r1 = e.reach_to_touch(goal)
                self.status(f"Stage 1 trial: {r1.end.name}, best reward {r1.best_reward:.3f}")
            self.show(capture(e))

    def test_grasp(self) -> None:
        """The paper's stable-grasp test from this frame: release, lift, hold."""
        self.test_grasp_with(self.grasp_config.test, "stable-grasp test")

    def release(self) -> None:
        """Lets go of the target: a test with no lift, so the hand alone holds it."""
        with self.lock:
            cfg = g.touch.GraspTestConfig()
            cfg.lift_angle = 0.0
            self.test_grasp_with(cfg, "released")

    def test_grasp_with(self, cfg: Any, what: str) -> None:
        with self.lock:
            if self.episode.over:
                self.status("the episode is over: reset first")
                return
            with Recorder(self.episode, LIVE_STEPS, self.show):
                r = self.episode.test_grasp(cfg)
            held = "held: the target stayed in the hand" if r.stable else f"not held ({r.reason})"
            self.status(f"{what}: {held}")
            self.show(capture(self.episode))

    def replay_trial(self, number: int) -> Replay:
        """Re-simulates trial `number` of the run and shows its frames on the timeline."""
        if self.run is None:
            raise ViewerError("replay needs --run DIR")
        with self.lock:
            trial = self.run.trial(number)
            self.where = self.run.where(trial, self.backend)
            rep = self.run.replay(trial, every_steps=20, backend=self.backend)
            self.replay = rep
            self.episode = self.run.episode(trial, self.backend)
            self.parts = rep.parts
            self._draw_bodies()
            self.timeline.max = max(1, len(rep.frames) - 1)
            self.timeline.value = len(rep.frames) - 1
            same = (
                "the same as logged"
                if rep.matches
                else f"logged {trial.end} / {trial.state_hash:016x}"
            )
            self.status(
                f"replayed {trial.label}: {rep.outcome}, hash {rep.state_hash:016x} ({same}); "
                f"perturbation {np.round(trial.perturbation, 3).tolist()} rad removed at "
                f"{rep.removal_time:.2f} s"
            )
            self.show(rep.frames[-1])
            return rep

    # --- drawing -------------------------------------------------------------------------
    def _draw_bodies(self) -> None:
        scene = self.server.scene
        scene.reset()
        self.handles: dict[int, Any] = {}
        pads = [p for p in self.parts if p.kind == "pad"]
        self.pad_slots = [p.slot for p in pads]
        for p in self.parts:
            if p.kind == "pad":
                continue
            self.handles[p.slot] = scene.add_mesh_simple(
                f"/bodies/{p.name}",
                p.vertices.astype(np.float32),
                p.faces.astype(np.uint32),
                color=_rgb(p.colour),
            )
        self.pad_handle = None
        if pads:
            cube = pads[0]
            self.pad_handle = scene.add_batched_meshes_simple(
                "/bodies/pad_cubes",
                cube.vertices.astype(np.float32),
                cube.faces.astype(np.uint32),
                batched_wxyzs=np.tile([1.0, 0, 0, 0], (len(pads), 1)),
                batched_positions=np.zeros((len(pads), 3)),
                batched_colors=_rgb(cube.colour),
            )
        # The browser's first view: a three-quarter view of the arm and the target.
        positions = np.asarray(self.episode.body_states.position)
        slots = [p.slot for p in self.parts if p.kind in ("arm", "hand", "pad", "target")]
        lo, hi = positions[slots].min(axis=0), positions[slots].max(axis=0)
        centre = (lo + hi) / 2 + np.array([0.1, 0.0, 0.0])
        self.server.initial_camera.look_at = tuple(centre)
        self.server.initial_camera.position = tuple(centre + np.array([0.45, -0.85, 0.55]))
        self.server.initial_camera.up = (0.0, 0.0, 1.0)
        spec = self.setup.retina.spec
        self.frustum = scene.add_camera_frustum(
            "/retina",
            fov=float(spec.horizontal_fov) * spec.height / spec.width,
            aspect=spec.width / spec.height,
            scale=0.05,
            color=(80, 80, 80),
            wxyz=tuple(np.asarray(spec.orientation, float)),
            position=tuple(np.asarray(spec.position, float)),
        )
        # A reference grid (10 cm cells) 10 cm below the lowest body at rest.
        ground = float(lo[2]) - 0.1
        scene.add_grid(
            "/ground", width=1.2, height=1.2, cell_size=0.1, position=(centre[0], 0.0, ground)
        )

    def show(self, frame: Frame) -> None:
        """Puts a frame on the scene and the panels."""
        self.frame = frame
        with self.server.atomic():
            for slot, h in self.handles.items():
                h.position = frame.positions[slot]
                h.wxyz = frame.orientations[slot]
            if self.pad_handle is not None:
                pads = self.pad_slots
                self.pad_handle.batched_positions = frame.positions[pads].astype(np.float32)
                self.pad_handle.batched_wxyzs = frame.orientations[pads].astype(np.float32)
            if len(frame.contact_points):
                seg = np.stack(
                    [
                        frame.contact_points,
                        frame.contact_points + FORCE_SCALE * frame.contact_forces,
                    ],
                    axis=1,
                )
                self.server.scene.add_line_segments(
                    "/contacts", seg.astype(np.float32), colors=(210, 30, 30), thickness=3.0
                )
                self.server.scene.add_point_cloud(
                    "/contact_points",
                    frame.contact_points.astype(np.float32),
                    colors=(120, 0, 0),
                    point_size=0.004,
                )
            else:
                self.server.scene.add_line_segments(
                    "/contacts", np.zeros((0, 2, 3), np.float32), colors=(210, 30, 30)
                )
                self.server.scene.add_point_cloud(
                    "/contact_points", np.zeros((0, 3), np.float32), colors=(120, 0, 0)
                )
            self.tactile.image = heatmap(frame, self.channel, self.setup.config.pads)
            self.parts_md.content = parts_table(frame, list(self.episode.touch.part_names))
            self.reward_md.content = (
                f"**reward** {frame.reward:.3f} ({frame.grade}) · t = {frame.time:.2f} s"
            )
            self.joints_md.content = joints_table(frame)
            self._sync_sliders(frame.goal)
            image, _ = retina_image(self.setup, frame, self.parts)
            self.retina.image = image

    def status(self, text: str) -> None:
        self.status_md.content = text

    # --- the GUI -------------------------------------------------------------------------
    def _build_gui(self) -> None:
        gui = self.server.gui
        gui.configure_theme(control_width="large")
        self.status_md = gui.add_markdown("starting")
        ranges = self.setup.arm.spec.ranges
        with gui.add_folder("Manual controller"):
            self.sliders: list[Any] = []
            for k, label in enumerate(MOTOR_LABELS):
                lo, hi = float(ranges[k].lower), float(ranges[k].upper)
                if hi <= lo:
                    hi = lo + 1e-6
                s = gui.add_slider(label, min=lo, max=hi, step=0.001, initial_value=lo)
                s.on_update(self._slider_moved)
                self.sliders.append(s)
            self.pause_box = gui.add_checkbox("paused", initial_value=True)
            self.pause_box.on_update(lambda _: setattr(self, "paused", self.pause_box.value))
            gui.add_button("step 10 ms").on_click(lambda _: self.step(10))
            gui.add_button("reset").on_click(lambda _: self.reset())
            backend = gui.add_dropdown(
                "backend", tuple(g.physics.available_backends()), initial_value=self.backend
            )
            backend.on_update(lambda _: self.switch_backend(backend.value))
        with gui.add_folder("Target"):
            gui.add_button("new target (sampler)").on_click(
                lambda _: self.reset(self.sampler.draw(self.stream))
            )
            self.typed = gui.add_vector3(
                "position (m)", initial_value=tuple(np.asarray(self.where.position)), step=0.01
            )
            gui.add_button("present at position").on_click(
                lambda _: self.present_at(self.typed.value)
            )
            gui.add_button("release").on_click(lambda _: self.release())
            gui.add_button("stable-grasp test").on_click(lambda _: self.test_grasp())
        with gui.add_folder("Trials"):
            gui.add_button("Stage 1 trial").on_click(lambda _: self.run_trial(1))
            gui.add_button("Stage 2 trial").on_click(lambda _: self.run_trial(2))
            if self.run is not None:
                self.trial_number = gui.add_number(
                    "logged trial (row)",
                    initial_value=0,
                    min=0,
                    max=max(0, len(self.run.trials) - 1),
                    step=1,
                )
                gui.add_button("replay").on_click(lambda _: self._replay_clicked())
            self.timeline: Any = gui.add_slider(
                "timeline (frame)", min=0, max=1, step=1, initial_value=0
            )
            self.timeline.on_update(lambda _: self._scrub())
        with gui.add_folder("Touch"):
            ch = gui.add_dropdown("channel", CHANNELS, initial_value=self.channel)
            ch.on_update(lambda _: self._set_channel(ch.value))
            self.tactile = gui.add_image(np.zeros((8, 8, 3), np.uint8), label="per pad link")
            self.reward_md = gui.add_markdown("")
            self.parts_md = gui.add_markdown("")
        with gui.add_folder("Retina and joints"):
            self.retina = gui.add_image(np.zeros((8, 8, 3), np.uint8), label="retina")
            self.joints_md = gui.add_markdown("")

    def _slider_moved(self, event: Any) -> None:
        # A user's move (a programmatic one, from show(), has no client): the goal follows.
        if event.client is not None:
            self.set_goal([x.value for x in self.sliders])

    def _sync_sliders(self, goal: npt.NDArray[np.float64]) -> None:
        """The sliders show the goal the PID drives to, also when a trial or a test moves it."""
        for k, s in enumerate(self.sliders):
            if abs(float(s.value) - float(goal[k])) > SLIDER_SYNC:
                s.value = round(float(goal[k]), 3)

    def _set_channel(self, name: str) -> None:
        self.channel = name
        self.show(self.frame)

    def _scrub(self) -> None:
        if self.replay is not None and self.replay.frames:
            k = int(min(max(0, self.timeline.value), len(self.replay.frames) - 1))
            self.show(self.replay.frames[k])

    def _replay_clicked(self) -> None:
        try:
            self.replay_trial(int(self.trial_number.value))
        except RunError as e:
            self.status(str(e))

    def present_at(self, position: Any) -> None:
        from .cli import target_at

        try:
            self.reset(target_at(self.setup.arm, self.sampler, position))
        except RunError as e:
            self.status(str(e))

    def switch_backend(self, backend: str) -> None:
        with self.lock:
            self.backend = backend
            where = self.where  # the same target on the other engine
            self._build_world()
            self.reset(where)


def _rgb(colour: tuple[float, float, float]) -> tuple[int, int, int]:
    r, g_, b = (int(255 * c) for c in colour)
    return r, g_, b


def serve(viewer: Viewer) -> None:
    """Blocks until Ctrl-C, then stops the server."""
    print(f"graspling view: http://{viewer.host}:{viewer.port} ({viewer.backend}); Ctrl-C to stop")
    try:
        while True:
            time.sleep(1.0)
    except KeyboardInterrupt:
        pass
    finally:
        viewer.close()
