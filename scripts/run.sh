#!/usr/bin/env bash
# Sets everything up and runs the main job: the paper's experiment (Stage 1 reach-to-touch,
# Stage 2 reach-to-grasp, their evaluations, figures and report) on the default backend,
# into runs/<backend>-seed1/. Extra arguments go to `graspling experiment` (e.g.
# --backend ode --seed 2). Run again without arguments, it continues an interrupted run
# (or shows the finished one) instead of refusing the folder.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3}
bash scripts/setup.sh
bash scripts/install-python.sh
"$PY" -m graspling backends
if [ "$#" -eq 0 ]; then
  out="runs/$("$PY" -c 'import graspling; print(graspling.default_backend())')-seed1"
  if [ -f "$out/checkpoint.bin" ]; then set -- --resume; fi
fi
"$PY" -m graspling experiment "$@"
