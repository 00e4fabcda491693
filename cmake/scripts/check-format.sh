#!/usr/bin/env bash
# Fails (exit 1) listing every C++ file of the project that .clang-format would change.
# Usage: cmake/scripts/check-format.sh [--fix]   (--fix rewrites the files in place)
set -euo pipefail
cd "$(dirname "$0")/../.."
CF=$(command -v clang-format || command -v clang-format-14 || true)
if [ -z "$CF" ]; then
  echo "check-format: clang-format is not installed (cmake/scripts/setup-deps.sh installs it): skipped" >&2
  exit 77  # CTest reports the check as skipped (SKIP_RETURN_CODE), not passed
fi
mapfile -t files < <(find app core widgets tests -name '*.cpp' -o -name '*.hpp' | sort)
if [ "${1:-}" = "--fix" ]; then
  "$CF" -i "${files[@]}"
  exit 0
fi
# One clang-format process for all files; each problem is reported as "FILE:LINE:COL: error: ...".
mapfile -t bad < <("$CF" --dry-run --Werror "${files[@]}" 2>&1 | sed -n 's/^\([^:]*\):[0-9]*:[0-9]*: error:.*/\1/p' | sort -u)
if [ ${#bad[@]} -gt 0 ]; then
  echo "check-format: ${#bad[@]} of ${#files[@]} files are not formatted (run cmake/scripts/check-format.sh --fix):" >&2
  printf '  %s\n' "${bad[@]}" >&2
  exit 1
fi
echo "check-format: ${#files[@]} files formatted"
