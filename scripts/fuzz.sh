#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ (clang, -fsanitize=fuzzer,address,undefined) in
# build/fuzz and runs each on its seed corpus (fuzz/README.md says what each fuzzes).
#
#   bash scripts/fuzz.sh                    # every target for 15 s
#   bash scripts/fuzz.sh --seconds 600      # every target for 10 min
#   bash scripts/fuzz.sh --runs 1000000 --targets config,mesh
#   bash scripts/fuzz.sh --seconds 60 -- -max_len=512   # flags after -- go to every fuzzer
#
# Options: --seconds S (time per target; default 15, or no limit with --runs), --runs N
# (executions per target; with --seconds, whichever comes first), --targets a,b (default:
# config,checkpoint,network,mesh), --no-build (run what build/fuzz holds), --jobs J (build
# jobs; default: the cores), and after -- any libFuzzer flags.
# New inputs that reach new code go to build/fuzz/corpus/<target> (the seeds in
# fuzz/corpus/<target> are only read); a crashing input goes to build/fuzz/artifacts/<target>/,
# the run's log to build/fuzz/logs/<target>.log. Exits 1 on any finding (a crash, sanitizer
# report, leak, timeout, out-of-memory, or a property check of fuzz/harness.hpp), naming the
# target and the input; a finding reproduces with build/fuzz/fuzz/fuzz_<target> <input>.
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=""
runs=""
targets="config,checkpoint,network,mesh"
build=1
jobs=$(nproc 2>/dev/null || echo 2)
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds="$2"; shift 2 ;;
    --runs) runs="$2"; shift 2 ;;
    --targets) targets="$2"; shift 2 ;;
    --no-build) build=0; shift ;;
    --jobs) jobs="$2"; shift 2 ;;
    --) shift; extra=("$@"); break ;;
    -h|--help) sed -n '2,19p' "$0"; exit 0 ;;
    *) echo "fuzz.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done

[ -z "$seconds" ] && { [ -n "$runs" ] && seconds=0 || seconds=15; }  # libFuzzer: 0 = no limit

B=build/fuzz
if [ "$build" = 1 ]; then
  command -v clang++ >/dev/null || { echo "fuzz.sh: clang++ not found (bash scripts/setup.sh installs it)" >&2; exit 2; }
  t0=$(date +%s)
  # Only the core library and the fuzzers: no backend, test, example or benchmark is needed.
  cmake -S . -B "$B" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
    -DGRASPLING_FUZZ=ON -DGRASPLING_SHARED_LIBS=OFF -DGRASPLING_WITH_BULLET=OFF \
    -DGRASPLING_WITH_ODE=OFF -DGRASPLING_BUILD_TESTS=OFF -DGRASPLING_BUILD_BENCHMARKS=OFF \
    -DGRASPLING_BUILD_EXAMPLES=OFF >"$B.configure.log" 2>&1 \
    || { cat "$B.configure.log" >&2; exit 2; }
  cmake --build "$B" --target fuzzers -j "$jobs"
  echo "fuzz.sh: built the fuzzers in $(( $(date +%s) - t0 )) s"
fi

symbolizer=$(command -v llvm-symbolizer || ls /usr/lib/llvm-*/bin/llvm-symbolizer 2>/dev/null | head -1 || true)
[ -n "$symbolizer" ] && export ASAN_SYMBOLIZER_PATH="$symbolizer"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:detect_stack_use_after_return=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"

mkdir -p "$B/logs"
failed=0
IFS=, read -r -a list <<<"$targets"
for t in "${list[@]}"; do
  exe="$B/fuzz/fuzz_$t"
  [ -x "$exe" ] || { echo "fuzz.sh: no fuzzer $exe (targets: config, checkpoint, network, mesh)" >&2; exit 2; }
  work="$B/corpus/$t"
  art="$B/artifacts/$t/"
  log="$B/logs/$t.log"
  mkdir -p "$work" "$art"
  args=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
        -print_funcs=0 -artifact_prefix="$art")
  [ -n "$runs" ] && args+=(-runs="$runs")
  [ -f "fuzz/$t.dict" ] && args+=(-dict="fuzz/$t.dict")
  args+=("${extra[@]}")
  t0=$(date +%s)
  set +e
  "$exe" "${args[@]}" "$work" "fuzz/corpus/$t" >"$log" 2>&1
  rc=$?
  set -e
  secs=$(( $(date +%s) - t0 ))
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  files=$(find "$work" -type f | wc -l)
  kb=$(du -sk "$work" | cut -f1)
  # The mesh loader's reader process is fuzz_mesh_reader, uninstrumented; reading in the
  # instrumented process instead is 5-30 times slower, so a run that fell back is refused.
  if [ "$rc" = 0 ] && grep -q "^mesh reader: cannot run" "$log"; then
    failed=1
    echo "fuzz.sh: $t: the uninstrumented mesh reader did not start (log $log):" >&2
    grep -m1 "^mesh reader: cannot run" "$log" >&2
  elif [ "$rc" = 0 ]; then
    echo "fuzz.sh: $t: ${execs:-?} executions in $secs s, corpus $files inputs ($kb KB), no finding"
  else
    failed=1
    input=$(sed -n 's/.*Test unit written to \(.*\)$/\1/p' "$log" | tail -1)
    seed=$(sed -n 's/^INFO: Seed: \([0-9]*\).*/\1/p' "$log" | head -1)
    echo "fuzz.sh: FINDING in $t (exit $rc): input ${input:-(none written)}; log $log;" \
      "libFuzzer seed ${seed:-?}" >&2
    grep -m1 -E "ERROR|FINDING|runtime error|Assertion|ai_assert" "$log" >&2 || true
    echo "fuzz.sh: reproduce with: $exe ${input:-<input>}" >&2
  fi
done
exit "$failed"
