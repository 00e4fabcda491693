#!/usr/bin/env bash
# Size limits: no C++ file over 400 lines, no function over 80 lines.
# Usage: cmake/scripts/check-sizes.sh [--strict DIR...] [--report DIR...]
#   --strict DIRs: a violation there fails the check (exit 1)
#   --report DIRs: violations there are listed but do not fail
# Default: --strict app widgets core.
# Functions are found the way clang-format lays them out: a definition starts at a
# line's indentation (column 0 for a free function, the member indentation for a
# function defined inside a class body; its signature may span lines, up to the line
# ending in "{") and ends at the next "}" with that same indentation; namespaces,
# classes, structs, enums and control statements are not functions, and the body of
# a function is not searched for further functions (its lambdas count toward it).
set -euo pipefail
cd "$(dirname "$0")/../.."
MAX_FILE=400
MAX_FUNCTION=${GW_MAX_FUNCTION:-80}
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
      function reset() { pending = 0; infn = 0; indent = "" }
      function lead(s) { match(s, /^[ \t]*/); return substr(s, 1, RLENGTH) }
      BEGIN { reset() }
      /^[ \t]*(\/\/|\*|\/\*)/ { next }
      infn && substr($0, 1, length(indent) + 1) == indent "}" && lead($0) == indent {
        len = NR - start + 1
        if (len > max) printf "%s:%d: function of %d lines (max %d): %s\n", file, start, len, max, sig
        reset(); next
      }
      infn { next }
      /^[ \t]*(namespace|class|struct|enum|union|extern|template|#|using|typedef|static_assert|friend|return|if|for|while|switch|do|else|case|default)([^A-Za-z0-9_]|$)/ && !/\)/ { pending = 0; next }
      /^[ \t]*(if|for|while|switch|do|else|case|return|catch)([^A-Za-z0-9_]|$)/ { pending = 0; next }
      /^[ \t]*[A-Za-z_~].*\(/ && !pending { pending = 1; start = NR; sig = $0; indent = lead($0) }
      pending && lead($0) != indent && lead($0) == "" { pending = 0 }
      pending && /;[ \t]*(\/\/.*)?$/ { pending = 0; next }
      pending && /\{[ \t]*(\/\/.*)?$/ { infn = 1; pending = 0; next }
      pending && /\{.*\}[ \t]*;?[ \t]*$/ { pending = 0; next }
      pending && /^[ \t]*(public|protected|private|signals|public slots|private slots|protected slots)[ \t]*:/ { pending = 0; next }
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
