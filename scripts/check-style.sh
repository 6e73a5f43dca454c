#!/usr/bin/env bash
# The style checks of scripts/test.sh, on their own: every tracked C++ file formatted as
# .clang-format says (Debian's clang-format), and the Python code linted and formatted by ruff
# as pyproject.toml says. Fails naming the files; `clang-format -i FILE` and `ruff format`
# (and `ruff check --fix`) put them right.
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3}

if git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  mapfile -t cxx < <(git ls-files '*.cpp' '*.hpp' '*.h' '*.cc')
else  # a source tree without git: every C++ file outside the build folders
  mapfile -t cxx < <(find . \( -path ./build -o -path './build-*' -o -path ./studies \) -prune \
    -o -type f \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' -o -name '*.cc' \) -print | sort)
fi
if ! clang-format --dry-run -Werror "${cxx[@]}"; then
  echo "check-style: C++ files above are not formatted (clang-format -i FILE)" >&2
  exit 1
fi
echo "check-style: ${#cxx[@]} C++ files formatted"
"$PY" -m ruff check .
"$PY" -m ruff format --check .
