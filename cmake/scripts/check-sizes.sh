#!/usr/bin/env bash
# Size limits: no C++ file over 400 lines, no function over 80 lines.
# Usage: cmake/scripts/check-sizes.sh [--strict DIR...] [--report DIR...]
#   --strict DIRs: a violation there fails the check (exit 1)
#   --report DIRs: violations there are listed but do not fail
# Default: --strict app widgets core.
# Functions are found the way clang-format lays them out: a definition starts at
# column 0 (its signature may span lines, up to the line ending in "{") and ends at
# the next "}" in column 0; namespaces, classes, structs and enums are not functions.
set -euo pipefail
cd "$(dirname "$0")/../.."
MAX_FILE=400
MAX_FUNCTION=80
strict=() report=() mode=strict
for a in "$@"; do
  case "$a" in
    --strict) mode=strict ;;
    --report) mode=report ;;
    *) if [ "$mode" = strict ]; then strict+=("$a"); else report+=("$a"); fi ;;
  esac
done
[ $# -eq 0 ] && strict=(app widgets core)

violations() {  # DIR...: one line per violation
  find "$@" \( -name '*.cpp' -o -name '*.hpp' \) | sort | while read -r f; do
    n=$(wc -l <"$f")
    [ "$n" -gt "$MAX_FILE" ] && echo "$f: $n lines (max $MAX_FILE)"
    awk -v max="$MAX_FUNCTION" -v file="$f" '
      function reset() { pending = 0; infn = 0 }
      BEGIN { reset() }
      /^[ \t]*(\/\/|\*|\/\*)/ { next }
      infn && /^}/ { len = NR - start + 1; if (len > max) printf "%s:%d: function of %d lines (max %d): %s\n", file, start, len, max, sig; reset(); next }
      infn { next }
      /^(namespace|class|struct|enum|union|extern|template|#|using|typedef|static_assert)/ && !/\)/ { pending = 0; next }
      /^[A-Za-z_~].*\(/ && !pending { pending = 1; start = NR; sig = $0 }
      pending && /;[ \t]*(\/\/.*)?$/ { pending = 0; next }
      pending && /\{[ \t]*(\/\/.*)?$/ { infn = 1; pending = 0; next }
      pending && /\{.*\}[ \t]*;?[ \t]*$/ { pending = 0; next }
    ' "$f"
  done
}

status=0
if [ ${#strict[@]} -gt 0 ]; then
  mapfile -t bad < <(violations "${strict[@]}")
  if [ ${#bad[@]} -gt 0 ]; then
    echo "check-sizes: ${#bad[@]} violations in ${strict[*]}:" >&2
    printf '  %s\n' "${bad[@]}" >&2
    status=1
  else
    echo "check-sizes: ${strict[*]}: no file over $MAX_FILE lines, no function over $MAX_FUNCTION lines"
  fi
fi
if [ ${#report[@]} -gt 0 ]; then
  mapfile -t rep < <(violations "${report[@]}")
  if [ ${#rep[@]} -gt 0 ]; then
    echo "check-sizes: ${#rep[@]} violations in ${report[*]} (reported, not failing):"
    printf '  %s\n' "${rep[@]}"
  else
    echo "check-sizes: ${report[*]}: clean"
  fi
fi
exit $status
