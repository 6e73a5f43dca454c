"""One version number: CMakeLists.txt's project() is where it is written; the C++ library
(graspling/version.hpp), the wheel's metadata and a run's report all carry that one."""

import importlib.metadata
import re
from pathlib import Path

import graspling

ROOT = Path(__file__).resolve().parents[2]


def project_version() -> str:
    text = (ROOT / "CMakeLists.txt").read_text()
    m = re.search(r"project\(graspling VERSION ([0-9]+\.[0-9]+\.[0-9]+)", text)
    assert m, "CMakeLists.txt has no project(graspling VERSION x.y.z)"
    return m.group(1)


def test_the_library_the_wheel_and_the_package_carry_the_project_version():
    v = project_version()
    assert graspling.__version__ == v
    assert graspling._graspling.VERSION == v
    assert importlib.metadata.version("graspling") == v


def test_no_other_file_writes_the_version_down():
    v = project_version()
    pattern = re.compile(r"""version\s*[=:(]\s*["']""" + re.escape(v) + r"""["']""", re.I)
    written = []
    for sub in ("core", "backends", "bindings", "cmake", "pyproject.toml"):
        path = ROOT / sub
        files = [path] if path.is_file() else [p for p in path.rglob("*") if p.is_file()]
        for f in files:
            if f.suffix in {".cpp", ".hpp", ".py", ".toml", ".in", ".txt", ".cmake"}:
                if pattern.search(f.read_text(errors="replace")) or f'return "{v}"' in f.read_text(
                    errors="replace"
                ):
                    written.append(str(f.relative_to(ROOT)))
    assert written == [], f"the version {v} is written down outside CMakeLists.txt in {written}"
