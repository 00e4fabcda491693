#!/usr/bin/env bash
# Fails (exit 1) when a core module includes a header of a core module it does not
# depend on. The dependency graph is the one declared in core/*/CMakeLists.txt
# (gw_core_module(NAME DEPS a b ...)); a module may include its own headers and
# those of its transitive dependencies. A declared cycle is also an error.
# Usage: cmake/scripts/check-includes.sh [CORE_DIR]   (default: core/ of this checkout)
set -euo pipefail
cd "$(dirname "$0")/../.."
core="${1:-core}"
declare -A deps
for cm in "$core"/*/CMakeLists.txt; do
  # The gw_core_module(...) call, possibly spread over several lines.
  call=$(tr '\n' ' ' <"$cm" | grep -o 'gw_core_module([^)]*)' || true)
  [ -n "$call" ] || continue
  read -r -a words <<<"$(echo "$call" | sed 's/gw_core_module(//; s/)//')"
  name="${words[0]}"
  d=""
  for w in "${words[@]:1}"; do [ "$w" = DEPS ] || d+=" $w"; done
  deps[$name]="$d"
done
if [ ${#deps[@]} -eq 0 ]; then
  echo "check-includes: no gw_core_module() found under $core" >&2
  exit 1
fi

# Transitive closure of each module's dependencies (iterative depth-first search).
declare -A closure
for m in "${!deps[@]}"; do
  seen=" "
  stack=(${deps[$m]})
  while [ ${#stack[@]} -gt 0 ]; do
    x="${stack[-1]}"
    unset 'stack[-1]'
    case "$seen" in *" $x "*) continue ;; esac
    seen+="$x "
    if [ -z "${deps[$x]+set}" ]; then
      echo "check-includes: $m depends on '$x', which is not a core module" >&2
      exit 1
    fi
    stack+=(${deps[$x]})
  done
  closure[$m]="$seen"
done

status=0
for m in $(printf '%s\n' "${!deps[@]}" | sort); do
  case "${closure[$m]}" in *" $m "*)
    echo "check-includes: $m depends on itself (cycle through:${deps[$m]})" >&2
    status=1
    ;;
  esac
  while IFS= read -r hit; do
    file="${hit%%:*}"
    inc=$(echo "$hit" | sed -E 's/.*#include "([^"]+)".*/\1/')
    target="${inc%%/*}"
    [ "$target" = "$inc" ] && continue  # not "module/file.hpp"
    [ -n "${deps[$target]+set}" ] || continue  # not a core module (e.g. a third-party path)
    [ "$target" = "$m" ] && continue
    case "${closure[$m]}" in *" $target "*) continue ;; esac
    echo "check-includes: $file includes $inc but module '$m' does not depend on '$target'" \
      "(declared:${deps[$m]:- none})" >&2
    status=1
  done < <(grep -Hn '^[[:space:]]*#[[:space:]]*include[[:space:]]*"' "$core/$m"/*.hpp "$core/$m"/*.cpp 2>/dev/null || true)
done
if [ $status -eq 0 ]; then
  echo "check-includes: ${#deps[@]} core modules include only their declared dependencies"
fi
exit $status
