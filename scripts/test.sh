#!/usr/bin/env bash
# Sets everything up and runs every test: the C++ suites (ctest: core, the backend contract
# suite on each backend, the hand/arm, the install consumer), the Python package's tests, and
# a short run of each fuzzer (fuzz/README.md).
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3}

bash scripts/setup.sh

jobs=$(nproc 2>/dev/null || echo 2)

# Style first, in seconds: every C++ file as .clang-format has it, the Python linted (ruff's
# checks in pyproject.toml) and formatted (docs/testing.md, "Style checks").
bash scripts/check-style.sh
cmake -S . -B build/cmake -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
# clang-tidy's checks (.clang-tidy) at the lowest priority, beside the build and the tests
# below: it takes the cores when they leave them idle (linking, single-threaded tests), so it
# adds little to the whole; its result is read at the end. Its own process group (job
# control, not setsid: a new session is a new scheduler autogroup, which nice does not reach),
# so that an earlier failure stops it too.
set -m
nice -n 19 bash scripts/clang-tidy.sh --jobs "$jobs" build/cmake > build/cmake/clang-tidy.out 2>&1 &
tidy=$!
set +m
trap 'kill -- -$tidy 2> /dev/null || true' EXIT
cmake --build build/cmake -j "$jobs"
ctest --test-dir build/cmake --output-on-failure -j "$jobs"

bash scripts/install-python.sh
"$PY" -m pytest -q tests/python

# Each fuzzer for 15 s on its seed corpus, under ASan and UBSan (a clang build of the core in
# build/fuzz); scripts/fuzz.sh --seconds S or --runs N for longer runs.
bash scripts/fuzz.sh --seconds 15 --jobs "$jobs"

tidy_status=0
wait $tidy || tidy_status=$?
trap - EXIT
cat build/cmake/clang-tidy.out
[ "$tidy_status" -eq 0 ]
