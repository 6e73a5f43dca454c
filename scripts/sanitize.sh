#!/usr/bin/env bash
# Builds the C++ library, both backends and the test suites under AddressSanitizer (with
# LeakSanitizer) and UndefinedBehaviorSanitizer in build/asan (CMake option
# GRASPLING_SANITIZE; RelWithDebInfo, asserts on, no Python module, benchmarks or examples)
# and runs the whole ctest suite there (docs/testing.md).
#
#   bash scripts/sanitize.sh                  # configure, build, run every suite
#   bash scripts/sanitize.sh -- -R backends   # flags after -- go to ctest
#   bash scripts/sanitize.sh --no-build       # run what build/asan holds
#   bash scripts/sanitize.sh --python         # the Python tests instead (below)
#   bash scripts/sanitize.sh --thread         # ThreadSanitizer instead, in build/tsan (below)
#
# Options: --jobs J (build and test jobs; default: the cores), --no-build, --build-dir DIR
# (default build/asan), and after -- any ctest flags.
# Every sanitizer report is fatal (the process aborts, so its test fails) and goes with its
# stack to DIR/sanitizer/<tool>.<pid>, which also catches reports from processes whose output
# no test shows (the mesh reader's child process); the script prints them after the tests.
# Reports from the engines' own code that are known and not graspling's are suppressed, each
# named with why, in scripts/sanitizer/ (lsan.supp, ubsan.supp; asan.supp, Ray's, for
# --python). Exits 1 if any test failed or any report was written, 2 on a configure or build
# error. install_consumer does not run here: it builds an outside project against the
# installed libraries without -fsanitize, which cannot link.
# --python builds the Python package the same way (its extension and backend plugins
# sanitized) into the venv DIR-venv and runs the Python tests (pytest tests/python, flags
# after -- go to pytest) with libasan and libubsan preloaded into the interpreter, which is not
# instrumented. Leak detection is off there: CPython keeps its objects to the end by design,
# and the C++ suites check leaks.
# --thread builds the C++ suites under ThreadSanitizer instead (GRASPLING_SANITIZE_THREAD, in
# build/tsan unless --build-dir says otherwise) and runs them with every race report fatal:
# the thread pools of the evaluations and the speculative training trials (Stage1::run_batch,
# Stage2::run_batch). The engines' libraries are not instrumented (docs/testing.md).
set -euo pipefail
cd "$(dirname "$0")/.."

B=
build=1
python=0
thread=0
jobs=$(nproc 2>/dev/null || echo 2)
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --jobs) jobs="$2"; shift 2 ;;
    --no-build) build=0; shift ;;
    --python) python=1; shift ;;
    --thread) thread=1; shift ;;
    --build-dir) B="$2"; shift 2 ;;
    --) shift; extra=("$@"); break ;;
    -h|--help) sed -n '2,31p' "$0"; exit 0 ;;
    *) echo "sanitize.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done

if [ "$thread" = 1 ] && [ "$python" = 1 ]; then
  echo "sanitize.sh: --thread runs the C++ suites only, not with --python" >&2
  exit 2
fi
[ -n "$B" ] || { [ "$thread" = 1 ] && B=build/tsan || B=build/asan; }
sanitizer=(-DGRASPLING_SANITIZE=ON)
[ "$thread" = 1 ] && sanitizer=(-DGRASPLING_SANITIZE_THREAD=ON)

t_start=$(date +%s)
reports="$(mkdir -p "$B" && cd "$B" && pwd)/sanitizer"
supp="$(pwd)/scripts/sanitizer"
symbolizer=$(command -v llvm-symbolizer || ls /usr/lib/llvm-*/bin/llvm-symbolizer 2>/dev/null | head -1 || true)
[ -n "$symbolizer" ] && export ASAN_SYMBOLIZER_PATH="$symbolizer"

# Prints every report file and exits 1 if there is any.
print_reports() {
  local found
  found=$(find "$reports" -type f | sort)
  if [ -n "$found" ]; then
    echo "sanitize.sh: sanitizer reports ($(echo "$found" | wc -l) files in $reports):" >&2
    for f in $found; do
      echo "---- $f" >&2
      cat "$f" >&2
    done
    exit 1
  fi
}

if [ "$python" = 1 ]; then
  V="$B-venv"
  [ -x "$V/bin/python" ] || python3 -m venv --system-site-packages "$V"
  if [ "$build" = 1 ]; then
    "$V/bin/python" -m pip install -q --disable-pip-version-check --no-build-isolation . \
      -C cmake.build-type=RelWithDebInfo -C cmake.define.GRASPLING_SANITIZE=ON \
      -C build-dir="$B-python" || exit 2
    echo "sanitize.sh: built the Python package in $(( $(date +%s) - t_start )) s"
  fi
  rm -rf "$reports"
  mkdir -p "$reports"
  preload="$(gcc -print-file-name=libasan.so) $(gcc -print-file-name=libubsan.so)"
  t_test=$(date +%s)
  set +e
  LD_PRELOAD="$preload" \
  ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=0:print_stacktrace=1:suppressions=$supp/asan.supp:log_path=$reports/asan${ASAN_OPTIONS:+:$ASAN_OPTIONS}" \
  UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:abort_on_error=1:suppressions=$supp/ubsan.supp:log_path=$reports/ubsan${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}" \
    "$V/bin/python" -m pytest -q -p no:cacheprovider tests/python "${extra[@]}"
  rc=$?
  set -e
  echo "sanitize.sh: pytest took $(( $(date +%s) - t_test )) s (exit $rc); all $(( $(date +%s) - t_start )) s"
  print_reports
  [ "$rc" = 0 ] || exit 1
  echo "sanitize.sh: every Python test passed, no sanitizer report"
  exit 0
fi

if [ "$build" = 1 ]; then
  generator=()
  command -v ninja >/dev/null && [ ! -f "$B/CMakeCache.txt" ] && generator=(-G Ninja)
  cmake -S . -B "$B" "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo "${sanitizer[@]}" \
    -DGRASPLING_BUILD_TESTS=ON -DGRASPLING_BUILD_PYTHON=OFF -DGRASPLING_BUILD_BENCHMARKS=OFF \
    -DGRASPLING_BUILD_EXAMPLES=OFF >"$B.configure.log" 2>&1 \
    || { cat "$B.configure.log" >&2; exit 2; }
  grep -E "graspling: (Bullet|ODE) backend" "$B.configure.log" || true
  cmake --build "$B" -j "$jobs" || exit 2
  echo "sanitize.sh: built in $(( $(date +%s) - t_start )) s"
fi
[ -f "$B/CTestTestfile.cmake" ] || { echo "sanitize.sh: no build in $B" >&2; exit 2; }

rm -rf "$reports"
mkdir -p "$reports"
# halt_on_error + abort_on_error: the first report ends the process with SIGABRT (a failed
# test, whatever the test's own exit handling); log_path: also into a file per process.
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=1:print_stacktrace=1:check_initialization_order=1:strict_init_order=1:log_path=$reports/asan${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:abort_on_error=1:suppressions=$supp/ubsan.supp:log_path=$reports/ubsan${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
# ThreadSanitizer: the first race (or lock-order inversion) ends the process, into a file too.
export TSAN_OPTIONS="halt_on_error=1:abort_on_error=1:second_deadlock_stack=1:suppressions=$supp/tsan.supp:log_path=$reports/tsan${TSAN_OPTIONS:+:$TSAN_OPTIONS}"

t_test=$(date +%s)
set +e
ctest --test-dir "$B" --output-on-failure -j "$jobs" --timeout 3600 -E '^install_consumer$' \
  "${extra[@]}"
rc=$?
set -e
echo "sanitize.sh: ctest took $(( $(date +%s) - t_test )) s (exit $rc); all $(( $(date +%s) - t_start )) s"

print_reports
[ "$rc" = 0 ] || exit 1
echo "sanitize.sh: every suite passed, no sanitizer report"
