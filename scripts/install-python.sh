#!/usr/bin/env bash
# Builds and installs the graspling Python package (the same CMake, via scikit-build-core).
# The build tree is kept under build/python, so a second run only rebuilds what changed.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3}
"$PY" -m pip install -q --disable-pip-version-check --no-build-isolation .
