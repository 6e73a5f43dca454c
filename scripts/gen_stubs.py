#!/usr/bin/env python3
"""Regenerates the type stubs of the C++ extension, graspling._graspling, from the installed
package: bindings/python/graspling/_graspling/*.pyi (kept in the repository and shipped in the
wheel, so an editor and mypy see every class, field and signature).

    python3 scripts/gen_stubs.py           # rewrite the stubs
    python3 scripts/gen_stubs.py --check   # exit 1, naming the files, when they are stale

Run it after changing a binding and reinstalling the package (bash scripts/install-python.sh);
tests/python/test_typing.py fails while the stubs are stale. pybind11-stubgen is pinned by
scripts/setup.sh: its output changes between releases.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
from pathlib import Path

STUBS = Path(__file__).resolve().parent.parent / "bindings" / "python" / "graspling" / "_graspling"

# Default arguments that are config objects print as "<... object at 0x...>": written as "...".
# NoiseBound's values print as "<NoiseBound.clamp: 0>": where the enum lives.
OPTIONS = [
    "--numpy-array-wrap-with-annotated",
    "--ignore-invalid-expressions",
    "<.*>",
    "--enum-class-locations",
    "NoiseBound:graspling._graspling.learn",
]


def generate(out: Path) -> dict[str, str]:
    """The stubs as {file name: text}, generated into `out`."""
    subprocess.run(
        [
            sys.executable,
            "-m",
            "pybind11_stubgen",
            "graspling._graspling",
            "-o",
            str(out),
            *OPTIONS,
        ],
        check=True,
        capture_output=True,
        text=True,
    )
    folder = out / "graspling" / "_graspling"
    return {p.name: p.read_text() for p in sorted(folder.glob("*.pyi"))}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--check", action="store_true", help="only check; exit 1 when stale")
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        fresh = generate(Path(tmp))
    kept = {p.name: p.read_text() for p in sorted(STUBS.glob("*.pyi"))}
    stale = sorted(n for n in fresh.keys() | kept.keys() if fresh.get(n) != kept.get(n))
    if args.check:
        if stale:
            print("stale stubs: " + ", ".join(stale) + " (python3 scripts/gen_stubs.py)")
            return 1
        return 0
    STUBS.mkdir(exist_ok=True)
    for name in kept.keys() - fresh.keys():
        (STUBS / name).unlink()
    for name, text in fresh.items():
        (STUBS / name).write_text(text)
    print(f"{len(fresh)} stub files in {STUBS} ({len(stale)} changed)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
