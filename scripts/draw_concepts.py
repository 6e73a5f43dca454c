"""Draws the pictures of docs/concepts.md into docs/images/ from short simulations with the
graspling Python API (the experiment's hand, pads, target and gains; a few seconds in all).

    python3 scripts/draw_concepts.py [OUT_DIR] [--backend B]

goal_motor_states.png  a reach: the network's goal, the goal carried on past it, the PID's
                       ramp to it and the joints that follow
perturbation.png       a Stage 2 reach: the perturbation added to the goal and removed near
                       the target; a population-coded bank and its winner
touch_channels.png     one pad pressed lightly and firmly (Meissner, Pacinian), dragged
                       (slip), and the touch per hand part with the hand closed on a target
tactile_reward.png     the graded tactile reward and the stable-grasp test's lift
"""

from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import graspling as g  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ARM_DOFS = ["shoulder yaw", "shoulder pitch", "elbow"]
COLOURS = ["tab:blue", "tab:orange", "tab:green"]
DPI = 100


def min_jerk(u: float) -> float:
    u = min(max(u, 0.0), 1.0)
    return 10 * u**3 - 15 * u**4 + 6 * u**5


def carried_on(rest: np.ndarray, goal: np.ndarray, extension: float) -> np.ndarray:
    """The PID's goal: `extension` rad past `goal` along the line from rest (yaw, pitch,
    elbow), as the trial computes it (before the clamp into the joint ranges)."""
    out = goal.copy()
    d = goal[:3] - rest[:3]
    n = np.linalg.norm(d)
    if n > 0:
        out[:3] = goal[:3] + extension * d / n
    return out


def rotate(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """v rotated by the unit quaternion q = (w, x, y, z)."""
    w, u = q[0], q[1:]
    return v + 2 * np.cross(u, np.cross(u, v) + w * v)


class Rig:
    """The experiment's hand/arm in a fresh world; optionally its pads, target and presenter."""

    def __init__(self, backend: str, sample, with_target: bool):
        self.c = g.experiment.Stage1Config()
        c = self.c
        self.world = g.physics.create_world(backend)
        self.arm = g.body.HandArm.build(self.world, c.arm)
        self.controller = g.control.ArmController(self.arm, g.control.tuned_gains(backend))
        self.joints, self.bodies = g.physics.JointStates(), g.physics.BodyStates()
        self.torques = np.zeros(self.world.joint_slot_count)
        self.pads = self.touch = self.presenter = None
        if with_target:
            self.pads = g.touch.FingerPads.build(self.world, self.arm, c.trial.pads)
            self.touch = g.touch.TouchSystem(self.arm, self.pads, c.trial.touch)
            target = g.scene.Target(c.target)
            self.presenter = g.scene.Presenter(c.trial.presenter)
            body = self.presenter.present(self.world, target, sample.pose)
            self.pads.watch(
                body, target.bounding_radius, target.capsule_half_length, target.capsule_radius
            )

    def step(self, goal: np.ndarray) -> np.ndarray:
        """One 1 ms step towards `goal`; returns the measured motor state."""
        self.controller.set_goal(goal)
        self.world.read_joint_states(self.joints)
        self.controller.update(self.joints, self.world.config.time_step, self.torques)
        self.world.set_joint_torques(self.torques)
        self.world.read_body_states(self.bodies)
        if self.presenter is not None:
            self.presenter.apply(self.world, self.bodies)
            status = self.touch.step(self.world, self.pads)
        else:
            status = self.world.step()
        if not status.ok:
            raise RuntimeError(f"step failed: {status.code}")
        self.world.read_joint_states(self.joints)
        return np.asarray(self.arm.motor_state(self.joints))

    def hand_point(self) -> np.ndarray:
        """The trial's hand point (palm frame) in the world frame."""
        self.world.read_body_states(self.bodies)
        i = self.arm.palm_body.index
        p, q = self.bodies.position[i], self.bodies.orientation[i]
        return p + rotate(np.asarray(q), np.asarray(self.c.trial.hand_point))


def draw_goal_motor_states(backend: str, sample, out: Path) -> None:
    rig = Rig(backend, sample, with_target=False)
    rest, goal = np.asarray(rig.c.arm.rest), np.asarray(sample.motor_state)
    extension, ramp = rig.c.trial.goal_extension, rig.c.trial.reach_time
    pid_goal = carried_on(rest, goal, extension)
    t, ramped, measured = [], [], []
    for step in range(1, 1601):
        q = rest + min_jerk(step * 1e-3 / ramp) * (pid_goal - rest)
        t.append(step * 1e-3)
        ramped.append(q)
        measured.append(rig.step(q))
    t, ramped, measured = np.array(t), np.array(ramped), np.array(measured)

    fig, (ax, bx) = plt.subplots(1, 2, figsize=(10, 3.8), gridspec_kw={"width_ratios": [1.5, 1]})
    for k, (name, col) in enumerate(zip(ARM_DOFS, COLOURS)):
        ax.plot(t, measured[:, k], "-", color=col, lw=2, label=f"{name}: joint")
        ax.plot(t, ramped[:, k], "-", color=col, lw=0.8, alpha=0.7)
        ax.axhline(goal[k], color=col, ls="--", lw=1)
        ax.axhline(pid_goal[k], color=col, ls=":", lw=1)
    ax.plot([], [], "k-", lw=0.8, label="the PID's goal (minimum-jerk ramp)")
    ax.plot([], [], "k--", lw=1, label="the network's goal")
    ax.plot([], [], "k:", lw=1, label=f"carried on {extension} rad")
    ax.axvline(ramp, color="grey", lw=0.5)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("angle (rad)")
    ax.set_title(f"a reach from rest ({backend}, no target)", fontsize=10)
    ax.legend(fontsize=7, loc="upper right")
    ax.grid(alpha=0.3)

    bx.plot(measured[:, 1], measured[:, 2], "-", color="k", lw=1.5, label="the arm's path")
    bx.plot(*rest[1:3], "s", color="grey", label="rest")
    bx.plot(*goal[1:3], "o", color="tab:red", label="the network's goal")
    bx.plot(*pid_goal[1:3], "x", color="tab:red", ms=9, label="the PID's goal")
    bx.plot([rest[1], pid_goal[1]], [rest[2], pid_goal[2]], ":", color="tab:red", lw=1)
    bx.set_xlabel("shoulder pitch (rad)")
    bx.set_ylabel("elbow (rad)")
    bx.set_title("the same reach in motor space", fontsize=10)
    bx.legend(fontsize=7)
    bx.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=DPI)
    plt.close(fig)


def draw_perturbation(backend: str, sample, out: Path) -> None:
    c2 = g.experiment.Stage2Config()
    perturbation = np.array([0.0, 0.0, 0.6, 0.0, 0.0])  # elbow +0.6 rad
    paths = {}
    removed_at = None
    for name, pert in (("plain", np.zeros(5)), ("perturbed", perturbation)):
        rig = Rig(backend, sample, with_target=False)
        rest, goal = np.asarray(rig.c.arm.rest), np.asarray(sample.motor_state)
        plain = carried_on(rest, goal, rig.c.trial.goal_extension)
        ramp = rig.c.trial.reach_time
        centre = np.asarray(sample.position)
        t, goals, measured = [], [], []
        removal, start = None, None
        q = rest
        for step in range(1, 2001):
            time = step * 1e-3
            if removal is None:
                q = rest + min_jerk(time / ramp) * (plain + pert - rest)
                near = np.linalg.norm(rig.hand_point() - centre) < c2.trial.removal_distance
                if pert.any() and (near or time >= c2.trial.removal_timeout):
                    removal, start = time, q.copy()
            else:  # removed: the goal ramps from where it is to the plain goal
                q = start + min_jerk((time - removal) / ramp) * (plain - start)
            t.append(time)
            goals.append(q)
            measured.append(rig.step(q))
        paths[name] = (np.array(t), np.array(goals), np.array(measured), plain)
        if pert.any():
            removed_at = removal

    code_cfg = g.learn.PopulationCodeConfig()
    net = c2.network
    code_cfg.size, code_cfg.min, code_cfg.max = (
        net.bank_size,
        net.perturbation_min[2],
        net.perturbation_max[2],
    )
    code_cfg.tuning_width = net.tuning_width
    code = g.learn.PopulationCode(code_cfg)
    units = np.array([code.preferred(i) for i in range(code_cfg.size)])
    # An illustration: a bank holding two alternatives (two half-height bumps, what training on
    # two rewarded perturbations drives it towards), plus exploration noise, then WTA.
    bank = 0.5 * np.asarray(code.encode_many([-0.4, 0.6])).ravel()
    rng = np.random.default_rng(3)
    noisy = bank + rng.normal(0, 0.05, bank.size)
    winner = code.winner(noisy)
    picked = code.decode(noisy)

    fig, axes = plt.subplots(1, 3, figsize=(12, 3.6), gridspec_kw={"width_ratios": [1.4, 1, 1.1]})
    ax, bx, cx = axes
    t, goals, measured, plain = paths["perturbed"]
    for k, col in ((1, COLOURS[1]), (2, COLOURS[2])):
        ax.plot(t, measured[:, k], "-", color=col, lw=2, label=f"{ARM_DOFS[k]}: joint")
        ax.plot(t, goals[:, k], "-", color=col, lw=0.8, alpha=0.7)
        ax.axhline(plain[k], color=col, ls="--", lw=1)
    if removed_at is not None:
        ax.axvline(removed_at, color="tab:red", lw=1)
        ax.text(removed_at + 0.02, ax.get_ylim()[0] + 0.05, "removed", color="tab:red", fontsize=8)
    ax.plot([], [], "k-", lw=0.8, label="the PID's goal")
    ax.plot([], [], "k--", lw=1, label="the plain goal")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("angle (rad)")
    ax.set_title("goal + perturbation (elbow +0.6 rad), removed near the target", fontsize=9)
    ax.legend(fontsize=7, loc="lower right")
    ax.grid(alpha=0.3)

    for name, style in (("plain", "k--"), ("perturbed", "k-")):
        _, _, m, _ = paths[name]
        bx.plot(m[:, 1], m[:, 2], style, lw=1.5, label=f"{name} reach")
    bx.plot(*np.asarray(g.experiment.Stage1Config().arm.rest)[1:3], "s", color="grey", label="rest")
    bx.plot(*paths["plain"][3][1:3], "x", color="tab:red", ms=9, label="the plain goal")
    bx.set_xlabel("shoulder pitch (rad)")
    bx.set_ylabel("elbow (rad)")
    bx.set_title(f"the two reaches in motor space ({backend})", fontsize=9)
    bx.legend(fontsize=7)
    bx.grid(alpha=0.3)

    cx.bar(
        units,
        noisy,
        width=0.8 * (units[1] - units[0]),
        color="lightgrey",
        label="bank activity + noise",
    )
    cx.plot(units, bank, "-", color="tab:blue", lw=1, label="two alternatives (encode_many)")
    cx.bar(
        [units[winner]],
        [noisy[winner]],
        width=0.8 * (units[1] - units[0]),
        color="tab:red",
        label="winner (WTA)",
    )
    cx.axvline(picked.value, color="tab:red", lw=0.8)
    cx.set_xlabel("elbow perturbation (rad)")
    cx.set_ylabel("unit activity")
    cx.set_title(f"the elbow's bank: {code_cfg.size} units over ±1 rad", fontsize=9)
    cx.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    fig.savefig(out, dpi=DPI)
    plt.close(fig)


def pad_map(ax, values: np.ndarray, title: str, unit: str, vmax: float, cmap: str) -> None:
    grid = np.asarray(values).reshape(3, 3)
    im = ax.imshow(grid, origin="lower", cmap=cmap, vmin=0, vmax=vmax)
    for i in range(3):
        for j in range(3):
            ax.text(
                j,
                i,
                f"{grid[i, j]:.2f}",
                ha="center",
                va="center",
                fontsize=7,
                color="white" if grid[i, j] > 0.6 * vmax else "black",
            )
    ax.set_xticks([])
    ax.set_yticks([])
    ax.set_title(title, fontsize=9)
    plt.colorbar(im, ax=ax, fraction=0.046, pad=0.04).set_label(unit, fontsize=8)


def part_touch_after_close(backend: str, sample) -> tuple[list[str], np.ndarray]:
    rig = Rig(backend, sample, with_target=True)
    rest, goal = np.asarray(rig.c.arm.rest), np.asarray(sample.motor_state)
    for step in range(1, 2001):
        q = rest + min_jerk(step / 1000) * (goal - rest)
        q[4] = min(max(step - 1000, 0) / 500, 1.0)
        rig.step(q)
    return list(rig.touch.part_names), np.array(rig.touch.part_touch)


def draw_touch_channels(backend: str, sample, out: Path) -> None:
    press = g.touch.PressScenario(backend)
    light, firm = press.press(0.0003), press.press(0.003)
    drag_scene = g.touch.PressScenario(backend)
    drag_scene.press(0.001)
    drag = drag_scene.drag(0.02, 0.5)
    names, parts = part_touch_after_close(backend, sample)

    fig, axes = plt.subplots(2, 3, figsize=(11, 6.4))
    fmax = max(max(firm["meissner_n"]), 1e-9)
    pmax = max(max(firm["pacinian_m"]), 1e-9) * 1e3
    pad_map(
        axes[0, 0],
        light["meissner_n"],
        f"Meissner, light press ({light['force_n']:.3f} N)",
        "N",
        fmax,
        "Blues",
    )
    pad_map(
        axes[0, 1],
        firm["meissner_n"],
        f"Meissner, firm press ({firm['force_n']:.2f} N)",
        "N",
        fmax,
        "Blues",
    )
    pad_map(
        axes[1, 0],
        np.asarray(light["pacinian_m"]) * 1e3,
        "Pacinian, light press",
        "mm",
        pmax,
        "Oranges",
    )
    pad_map(
        axes[1, 1],
        np.asarray(firm["pacinian_m"]) * 1e3,
        "Pacinian, firm press",
        "mm",
        pmax,
        "Oranges",
    )
    slip = np.asarray(drag["slip_m_s"]) * 100
    pad_map(
        axes[0, 2],
        slip,
        "slip, pressed 1 mm and dragged at 2 cm/s",
        "cm/s",
        max(slip.max(), 1e-9),
        "Greens",
    )
    bx = axes[1, 2]
    bx.barh(range(len(names)), parts, color="tab:purple")
    bx.set_yticks(range(len(names)))
    bx.set_yticklabels(names, fontsize=8)
    bx.invert_yaxis()
    bx.set_xlabel("touch (N)")
    bx.set_title("touch per hand part, hand closed on the target", fontsize=9)
    bx.grid(alpha=0.3, axis="x")
    fig.suptitle(
        f"one pad's 3 × 3 surface links (rows along the finger, tip up; {backend}), and the whole hand",
        fontsize=10,
    )
    fig.tight_layout()
    fig.savefig(out, dpi=DPI)
    plt.close(fig)


def draw_tactile_reward(out: Path) -> None:
    r = g.touch.TactileRewardConfig()
    test = g.touch.GraspTestConfig()
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(10, 3.6))
    force = np.linspace(0, 4, 400)
    ax.plot(
        force,
        force / (force + r.touch_scale),
        color="tab:blue",
        label=f"touch: T / (T + {r.touch_scale:g}); T = the whole hand's touch",
    )
    m = force[force > r.opposition_threshold]
    ax.plot(
        m,
        1 + m / (m + r.opposition_scale),
        color="tab:orange",
        label=f"opposition: 1 + m / (m + {r.opposition_scale:g}); m = the weaker side",
    )
    ax.axhline(r.stable_reward, color="tab:green", label=f"stable grasp: {r.stable_reward:g}")
    ax.set_xlabel("force (N)")
    ax.set_ylabel("reward")
    ax.set_ylim(-0.1, 3.3)
    ax.set_title("the graded tactile reward", fontsize=10)
    ax.legend(fontsize=7, loc="center right")
    ax.grid(alpha=0.3)

    t1 = test.settle_time
    t2 = t1 + test.lift_time
    t3 = t2 + test.hold_time
    ts = np.linspace(0, t3, 500)
    lift = np.where(ts < t1, 0, np.minimum((ts - t1) / test.lift_time, 1.0)) * test.lift_angle
    bx.plot(ts, lift, color="k")
    bx.axvspan(0, t1, color="lightgrey", alpha=0.6)
    bx.axvspan(t1, t1 + test.grace_time, color="tab:red", alpha=0.3)
    bx.text(0.02, test.lift_angle * 0.85, "released:\nsettle\n(not judged)", fontsize=8)
    bx.text(t1 + 0.05, test.lift_angle * 0.3, "lift", fontsize=8)
    bx.text(t2 + 0.05, test.lift_angle * 0.85, "hold", fontsize=8)
    bx.set_xlabel("time after the presenter lets go (s)")
    bx.set_ylabel("lift: start − shoulder-pitch goal (rad)")
    bx.set_title(
        "the stable-grasp test: thumb and finger pads in contact, filtered slip\n"
        f"≤ the threshold, drift < {test.max_drift * 100:g} cm, at every judged step",
        fontsize=9,
    )
    bx.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=DPI)
    plt.close(fig)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("out", nargs="?", default="docs/images")
    p.add_argument("--backend", default=g.physics.default_backend())
    a = p.parse_args()
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    c = g.experiment.Stage1Config()
    grid = g.scene.TargetSampler(g.body.ArmModel(c.arm), c.sampler).grid()
    # a grid point off the middle (yaw 0.26 rad) for the reaches; the middle one, as in
    # examples/python/meissner_during_reach.py, for the hand closed on the target
    draw_goal_motor_states(a.backend, grid[31], out / "goal_motor_states.png")
    draw_perturbation(a.backend, grid[31], out / "perturbation.png")
    draw_touch_channels(a.backend, grid[24], out / "touch_channels.png")
    draw_tactile_reward(out / "tactile_reward.png")
    for name in ("goal_motor_states", "perturbation", "touch_channels", "tactile_reward"):
        f = out / f"{name}.png"
        print(f"{f} ({f.stat().st_size // 1024} KB)")


if __name__ == "__main__":
    main()
