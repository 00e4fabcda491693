#!/usr/bin/env bash
# Fails (exit 1) listing what of grasp-cli is not in its reference, docs/cli.md: every command
# (`grasp-cli --help`) needs a section "## grasp-cli CMD", every option of the command
# (`grasp-cli CMD --help`, the generated parameter options aside) a mention `--option` in that
# section, and every parameter (`grasp-cli CMD --help-params` and the parameter options) a row
# "| `name` |" in the section "## Parameters".
# Usage: cmake/scripts/check-cli-docs.sh GRASP_CLI [CLI_MD]
set -euo pipefail
cli="$1"
doc="${2:-$(dirname "$0")/../../docs/cli.md}"
[ -x "$cli" ] || { echo "check-cli-docs: $cli: not an executable" >&2; exit 1; }
[ -f "$doc" ] || { echo "check-cli-docs: $doc: no such file" >&2; exit 1; }
section() { awk -v h="$1" '$0 == h { on = 1; next } /^## / { on = 0 } on' "$doc"; }
mapfile -t commands < <("$cli" --help | sed -n '/^Subcommands:/,$p' | sed -n 's/^  \([a-z][a-z0-9-]*\) .*/\1/p')
[ ${#commands[@]} -gt 0 ] || { echo "check-cli-docs: $cli --help lists no command" >&2; exit 1; }
params_doc=$(section "## Parameters")
missing=()
declare -A seen_param=()
for c in "${commands[@]}"; do
  if ! grep -qxF "## grasp-cli $c" "$doc"; then
    missing+=("command '$c': no section '## grasp-cli $c'")
    continue
  fi
  text=$(section "## grasp-cli $c")
  help=$("$cli" "$c" --help)
  # the command's own options: those listed before the generated "Parameters (group):" blocks
  mapfile -t opts < <(printf '%s\n' "$help" | sed '/^Parameters (/,$d' |
    grep -oE '^ +(-[a-zA-Z],)?--[a-zA-Z0-9_-]+' | grep -oE -- '--[a-zA-Z0-9_-]+$' | grep -vx -- '--help')
  for o in "${opts[@]}"; do
    grep -qE -- "\`$o([ \`]|\$)" <<<"$text" || missing+=("command '$c': option $o")
  done
  mapfile -t params < <({ printf '%s\n' "$help" | sed -n '/^Parameters (/,$p' | grep -oE '^ +--[a-z0-9_]+' | tr -d ' -'
                          "$cli" "$c" --help-params | sed -n 's/^ *--param \([a-z0-9_]*\)=.*/\1/p'; } | sort -u)
  for p in "${params[@]}"; do
    [ -n "${seen_param[$p]:-}" ] && continue
    seen_param[$p]=1
    grep -qF -- "| \`$p\` |" <<<"$params_doc" || missing+=("parameter $p (grasp-cli $c): no row in '## Parameters'")
  done
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "check-cli-docs: ${#missing[@]} items of grasp-cli missing from $doc:" >&2
  printf '  %s\n' "${missing[@]}" >&2
  exit 1
fi
echo "check-cli-docs: ${#commands[@]} commands, their options and ${#seen_param[@]} parameters are in $doc"
