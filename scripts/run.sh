#!/usr/bin/env bash
# Sets everything up and runs the main job on the default backend. Until the paper's
# experiment lands (issue 6), the main job is a reach demo: the hand/arm driven by its PID
# from rest to a goal motor state, with the result printed. Extra arguments go to it.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3}
bash scripts/setup.sh
bash scripts/install-python.sh
"$PY" -m graspling backends
"$PY" -m graspling reach "$@"
