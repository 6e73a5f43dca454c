#!/usr/bin/env bash
# Installs everything graspling needs on a fresh Debian 12 machine. Idempotent: packages
# already present are left alone. Uses sudo only when not root.
set -euo pipefail

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

DEB_PACKAGES=(
  build-essential cmake ninja-build pkg-config clang-format clang-tidy
  libbullet-dev libbullet-extras-dev
  libode-dev
  libeigen3-dev
  catch2
  libassimp-dev
  libbenchmark-dev
  nlohmann-json3-dev
  clang libclang-rt-14-dev llvm-14
  chromium  # the viewer's browser test drives it headless (tests/python/test_viewer.py)
)

missing=()
for p in "${DEB_PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "setup: installing Debian packages: ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: Debian packages present"
fi

PY=${PYTHON:-python3}
PY_PACKAGES=(
  # pybind11 pinned: the type stubs (scripts/gen_stubs.py) are its signatures, checked by a test.
  "pybind11==3.1.0" "scikit-build-core>=0.8" "numpy>=1.24" "matplotlib>=3.6"
  "pytest>=7" "tqdm>=4.60" "hypothesis>=6.0"
  "ray>=2.9"  # graspling[cluster]: studies on a Ray cluster (tests/python/test_cluster.py)
  "gymnasium>=1.0"  # graspling.envs (a regular dependency of the package)
  # The viewer (graspling.viewer): the browser scene and GUI, drawing, MP4 encoding; and
  # Playwright, which drives Debian's chromium in its test.
  "viser>=1.0" "pillow>=9" "imageio-ffmpeg>=0.4" "playwright>=1.40"
  # The type stubs' generator and the type checker (tests/python/test_typing.py); pinned:
  # their output changes between releases.
  "pybind11-stubgen==3.0.0" "mypy==2.5.0"
  # The Python lint and format check (scripts/test.sh); pinned: formatting changes between
  # releases.
  "ruff==0.17.8"
)
if ! "$PY" -c 'import pybind11, scikit_build_core, numpy, matplotlib, pytest, tqdm, hypothesis, ray, gymnasium, pybind11_stubgen, viser, PIL, imageio_ffmpeg, playwright' \
    2>/dev/null || [ "$("$PY" -m ruff --version 2>/dev/null)" != "ruff 0.17.8" ] \
    || [ "$("$PY" -m mypy --version 2>/dev/null | cut -d' ' -f2)" != "2.5.0" ] \
    || [ "$("$PY" -c 'import pybind11; print(pybind11.__version__)' 2>/dev/null)" != "3.1.0" ]; then
  echo "setup: installing Python packages"
  "$PY" -m pip install -q --disable-pip-version-check "${PY_PACKAGES[@]}"
else
  echo "setup: Python packages present"
fi
