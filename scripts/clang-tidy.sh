#!/usr/bin/env bash
# clang-tidy's checks (.clang-tidy, which says why each) over the library's and the backends'
# sources, with the compile commands of a configured build:
#   scripts/clang-tidy.sh [--jobs N] [BUILD_DIR]      (default: all cores, build/cmake)
# Any finding fails. Part of scripts/test.sh; docs/testing.md.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
if [ "${1:-}" = "--jobs" ]; then
  jobs=$2
  shift 2
fi
build=${1:-build/cmake}
if [ ! -f "$build/compile_commands.json" ]; then
  echo "clang-tidy.sh: no $build/compile_commands.json: configure the build first" >&2
  exit 2
fi
command -v clang-tidy > /dev/null || { echo "clang-tidy.sh: clang-tidy is not installed (scripts/setup.sh)" >&2; exit 2; }
git ls-files 'core/*.cpp' 'backends/*.cpp' |
  xargs -P "$jobs" -n 4 clang-tidy -p "$build" --quiet 2> /dev/null > "$build/clang-tidy.log" || {
    grep -E "warning:|error:" "$build/clang-tidy.log" >&2 || cat "$build/clang-tidy.log" >&2
    echo "clang-tidy.sh: findings above (.clang-tidy says what each check is for)" >&2
    exit 1
  }
echo "clang-tidy: $(git ls-files 'core/*.cpp' 'backends/*.cpp' | wc -l) files, no findings"
