"""``graspling touch-demo``: the paper's Figure 2 — one pad pressed lightly, then firmly.

Each surface link of the pad is drawn as a circle whose shade is its contact force
(Meissner, N) on a square whose shade is its deformation (Pacinian, m); the numbers go to
``touch_demo.json`` next to the two PNGs.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

from . import _graspling as g
from ._util import atomic_write, nonempty

LIGHT_DEPTH = 0.0003  # m below the rest surface: a touch that hardly deforms the skin
FIRM_DEPTH = 0.003  # m: a firm press, about 1.5 N


def press_pad(backend: str, light: float = LIGHT_DEPTH, firm: float = FIRM_DEPTH) -> dict[str, Any]:
    """Presses one pad to the two depths on `backend`; returns the readings."""
    s = g.touch.PressScenario(backend)
    spec = s.pad_spec
    out: dict[str, Any] = {
        "backend": backend,
        "rows": spec.rows,
        "columns": spec.columns,
        "cube_size_m": spec.cube_size,
        "pitch_m": spec.pitch,
        "presser": "sphere r 0.02 m",
        "presses": {},
    }
    for name, depth in (("light", light), ("firm", firm)):
        out["presses"][name] = s.press(depth)
    return out


def draw(
    result: dict[str, Any], name: str, path: Path, force_max: float, deform_max: float
) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Circle, Rectangle

    r = result["presses"][name]
    rows, cols = result["rows"], result["columns"]
    fig, ax = plt.subplots(figsize=(3.6, 3.6), dpi=100)
    grey = plt.get_cmap("Greys")
    for i in range(rows):
        for j in range(cols):
            k = i * cols + j
            ax.add_patch(
                Rectangle(
                    (j, i),
                    1,
                    1,
                    facecolor=grey(0.85 * r["pacinian_m"][k] / deform_max),
                    edgecolor="k",
                    linewidth=0.5,
                )
            )
            ax.add_patch(
                Circle(
                    (j + 0.5, i + 0.5),
                    0.33,
                    facecolor=grey(r["meissner_n"][k] / force_max),
                    edgecolor="k",
                    linewidth=0.8,
                )
            )
    ax.set_xlim(0, cols)
    ax.set_ylim(0, rows)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    ax.set_title(
        f"{name} touch ({result['backend']}): {r['force_n']:.3f} N,\n"
        f"mean deformation {r['mean_pacinian_m'] * 1e3:.2f} mm",
        fontsize=9,
    )
    ax.set_xlabel("across the finger", fontsize=8)
    ax.set_ylabel("along the finger (tip up)", fontsize=8)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def run(backend: str, out_dir: str) -> dict[str, Any]:
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    result = press_pad(backend)
    presses = result["presses"].values()
    # One shading scale for both figures, so the light touch looks light next to the firm one.
    force_max = max(max(p["meissner_n"]) for p in presses) or 1.0
    deform_max = max(max(p["pacinian_m"]) for p in presses) or 1.0
    result["shading"] = {"force_max_n": force_max, "deformation_max_m": deform_max}
    files: dict[str, str] = {}
    for name in result["presses"]:
        path = out / f"touch_{name}.png"
        draw(result, name, path, force_max, deform_max)
        files[name] = str(path)
    result["figures"] = files
    atomic_write(out / "touch_demo.json", json.dumps(result, indent=2))
    return result


def _cmd(args: argparse.Namespace) -> int:
    backend = args.backend if args.backend is not None else g.physics.default_backend()
    r = run(backend, args.out)
    for name, p in r["presses"].items():
        print(
            f"{name} press on {backend}: {p['force_n']:.4f} N, mean Meissner {p['mean_meissner_n']:.4f} N, "
            f"mean Pacinian {p['mean_pacinian_m'] * 1e3:.3f} mm, {p['links_in_contact']} links in contact "
            f"-> {r['figures'][name]}"
        )
    print(f"numbers: {Path(args.out) / 'touch_demo.json'}")
    return 0 if all(p["ok"] for p in r["presses"].values()) else 1


def add_parser(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    p = sub.add_parser(
        "touch-demo", help="press one pad lightly and firmly; PNGs + JSON (paper Fig. 2)"
    )
    p.add_argument(
        "--backend",
        type=nonempty("a backend"),
        default=None,
        help="physics backend (default: %s)" % g.physics.default_backend(),
    )
    p.add_argument(
        "--out", type=nonempty("a folder"), default="touch-demo", help="output directory"
    )
    p.set_defaults(func=_cmd)
