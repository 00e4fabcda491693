#!/usr/bin/env bash
# Fails (exit 1) listing every line of the project's files that carries development history:
# "session N", "issue N" or a line number of the thesis text file ("l. NNNN"). History lives
# in git; the product cites thesis sections, equations, algorithms, tables and figures.
# Usage: cmake/scripts/check-history.sh [DIR]   (default: the repository's tracked files)
set -euo pipefail
PATTERN='session [0-9]|issue [0-9]|l\. ?[0-9]{3,4}'
if [ $# -ge 1 ]; then
  cd "$1"
  mapfile -t files < <(find . -type f -not -path './.git/*' | sort)
else
  cd "$(dirname "$0")/../.."
  if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    mapfile -t files < <(git ls-files)
  else  # a source tree without git: the project's own folders
    mapfile -t files < <(find app core widgets tests cmake docs resources samples -type f; ls ./*.md CMakeLists.txt)
  fi
fi
[ ${#files[@]} -gt 0 ] || { echo "check-history: no files" >&2; exit 1; }
# -I: binary files (images) are skipped
hits=$(printf '%s\0' "${files[@]}" | xargs -0 grep -InHiE "$PATTERN" 2>/dev/null || true)
if [ -n "$hits" ]; then
  echo "check-history: $(printf '%s\n' "$hits" | wc -l) lines carry development history" \
    "(cite the thesis section, not a line of its text file; no session or issue numbers):" >&2
  printf '%s\n' "$hits" >&2
  exit 1
fi
echo "check-history: ${#files[@]} files without development history"
