"""Draws the default hand/arm at a few motor states from the core's forward kinematics
(side and top views) into docs/images/arm.png.  python scripts/draw_arm.py [OUT]"""

import sys

import matplotlib

matplotlib.use("Agg")
import graspling as g  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

out = sys.argv[1] if len(sys.argv) > 1 else "docs/images/arm.png"
model = g.body.ArmModel()
names = model.link_names
parent = {"shoulder": "base", "upper_arm": "shoulder", "forearm": "upper_arm", "palm": "forearm"}
for n in names:
    if n.endswith("_0"):
        parent[n] = "palm"
    elif n.endswith("_1"):
        parent[n] = n[:-2] + "_0"

poses = {
    "rest (0, 1.0, 1.6, 0, 0)": [0.0, 1.0, 1.6, 0.0, 0.0],
    "reach (0.3, 0.4, 0.9, 0.2, 0.3)": [0.3, 0.4, 0.9, 0.2, 0.3],
    "closed (0.0, 0.2, 0.6, 0.0, 1.0)": [0.0, 0.2, 0.6, 0.0, 1.0],
}
fig, axes = plt.subplots(1, 2, figsize=(10, 4.2))
for (label, q), colour in zip(poses.items(), ["tab:blue", "tab:orange", "tab:green"]):
    p = model.link_positions(q)
    idx = {n: i for i, n in enumerate(names)}
    for ax, (a, b) in zip(axes, [(0, 2), (0, 1)]):
        for n, par in parent.items():
            i, j = idx[n], idx[par]
            ax.plot(
                [p[j, a], p[i, a]],
                [p[j, b], p[i, b]],
                "-",
                color=colour,
                lw=3 if "_" not in n or n in ("upper_arm",) else 1.5,
            )
        ax.plot(p[:, a], p[:, b], "o", color=colour, ms=3)
        ax.plot([], [], "-", color=colour, label=label)
for ax, title, (xl, yl) in zip(
    axes, ["side view (x-z)", "top view (x-y)"], [("x (m)", "z (m)"), ("x (m)", "y (m)")]
):
    ax.set_title(title)
    ax.set_xlabel(xl)
    ax.set_ylabel(yl)
    ax.set_aspect("equal")
    ax.grid(alpha=0.3)
axes[1].legend(loc="upper left", fontsize=8)
fig.suptitle(
    "graspling's default hand/arm from the core's forward kinematics (motor states in rad; closure 0..1)",
    fontsize=10,
)
fig.tight_layout()
fig.savefig(out, dpi=110)
print(out)
