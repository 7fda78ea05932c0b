#!/usr/bin/env bash
# clang-format over every C++ file of the project: `check` fails on the first unformatted file,
# `fix` rewrites them in place.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-check}
mapfile -t files < <(git ls-files --cached --others --exclude-standard -- '*.cpp' '*.hpp' '*.h' | sort)
[ ${#files[@]} -gt 0 ] || exit 0
case "$mode" in
  check) clang-format --dry-run --Werror "${files[@]}" && echo "format-check: ${#files[@]} files clean" ;;
  fix) clang-format -i "${files[@]}" ;;
  *) echo "usage: $0 check|fix" >&2; exit 2 ;;
esac
