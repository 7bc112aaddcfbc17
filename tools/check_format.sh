#!/usr/bin/env bash
# Every C++ file of the repository is laid out as .clang-format says (Debian's clang-format 14,
# installed by tools/setup.sh test). Prints each file that drifts and what clang-format would
# change; exit 1 on any, 77 (skipped) where clang-format is not installed.
# To fix: git ls-files '*.h' '*.cc' | xargs clang-format -i
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang-format >/dev/null || { echo "format: clang-format is not installed (tools/setup.sh test)"; exit 77; }
mapfile -t files < <(git ls-files '*.h' '*.cc')
if clang-format --dry-run -Werror "${files[@]}"; then
  echo "format: ${#files[@]} files follow .clang-format"
else
  echo "format: files drift from .clang-format; run: git ls-files '*.h' '*.cc' | xargs clang-format -i"
  exit 1
fi
