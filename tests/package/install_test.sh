#!/usr/bin/env bash
# Installs the build into a temporary prefix (cmake --install --strip: the debug line
# tables would hold the build's paths) and runs the programs from there, with none of the
# project's environment variables set: they must find their plugins and samples relative
# to themselves. Checks: --version of every program equals project(VERSION); grasp-cli
# search on an installed sample image finds a grasp and loads the installed codec plugin;
# grasp-workbench --screenshot offscreen writes a PNG; the Python module imports from the
# prefix and searches; no installed binary names the build or source folder (strings) or
# links anything outside the system (ldd, RUNPATH).
# Usage: install_test.sh BUILD_DIR SOURCE_DIR VERSION [PYTHON]
set -euo pipefail
build=$(cd "$1" && pwd) src=$(cd "$2" && pwd) version=$3 python=${4:-python3}
tmp=$(mktemp -d /tmp/gw-install-test.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
cmake --install "$build" --prefix "$tmp/usr" --strip >"$tmp/install.log" || { cat "$tmp/install.log"; fail "cmake --install"; }
p=$tmp/usr
run() { env -u GW_PLUGIN_DIR -u GW_DATA_DIR -u GW_SOURCE_DIR -u GW_SHARED_DATA -u PYTHONPATH \
  QT_QPA_PLATFORM=offscreen "$@"; }

for prog in grasp-cli grasp-workbench grasp-robot; do
  [ -x "$p/bin/$prog" ] || { [ "$prog" = grasp-robot ] && continue; fail "$prog not installed"; }
  out=$(run "$p/bin/$prog" --version)
  case "$out" in *"$version"*) echo "ok: $prog --version: $out" ;; *) fail "$prog --version printed '$out', not $version" ;; esac
done
for flag in --version --help; do  # no display: over ssh or in a script
  env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM "$p/bin/grasp-workbench" $flag >"$tmp/flag.out" 2>&1 ||
    { cat "$tmp/flag.out"; fail "grasp-workbench $flag without a display"; }
done
echo "ok: grasp-workbench --version and --help without a display"

img=$p/share/grasp-workbench/samples/images/horse.png
[ -f "$img" ] || fail "sample image not installed: $img"
(cd "$tmp" && run env LD_DEBUG=libs LD_DEBUG_OUTPUT="$tmp/ld" "$p/bin/grasp-cli" search "$img" --json "$tmp/horse.json")
grep -q '"status": "ok"' "$tmp/horse.json" || fail "grasp-cli search on $img: no grasp ($(head -c 300 "$tmp/horse.json"))"
grep -qh "init: $p/lib/grasp-workbench/plugins/libgw_imgcodecs_io.so" "$tmp"/ld.* ||
  fail "grasp-cli search did not load the installed codec plugin"
echo "ok: grasp-cli search on the installed sample, codec plugin from $p/lib/grasp-workbench/plugins"

(cd "$tmp" && run "$p/bin/grasp-workbench" --no-settings --screenshot "$tmp/shot.png" --quit-after-ms 1500)
[ "$(head -c 4 "$tmp/shot.png" | od -An -c | tr -d ' ')" = "211PNG" ] || fail "no screenshot PNG"
echo "ok: grasp-workbench --screenshot from the prefix ($(stat -c %s "$tmp/shot.png") bytes)"

py=$(ls "$p"/lib/python3/dist-packages/grasp_workbench/_native*.so 2>/dev/null | head -1 || true)
if [ -n "$py" ]; then
  (cd "$tmp" && run env PYTHONPATH="$p/lib/python3/dist-packages" "$python" -c "
import grasp_workbench as gw, sys
assert gw.__file__.startswith('$p'), gw.__file__
assert gw.__version__ == '$version', gw.__version__
r = gw.search(gw.read_image('$img'))
assert r.status == 'ok', r.status
print('ok: python module from', gw.__file__)")
fi

mapfile -t bins < <(find "$p" -type f \( -perm -u+x -o -name '*.so' \) -exec sh -c 'file -b "$1" | grep -q ^ELF' _ {} \; -print)
[ ${#bins[@]} -ge 3 ] || fail "found only ${#bins[@]} ELF files under $p"
for f in "${bins[@]}"; do
  # grep reads every line (grep -q would stop at the first match, the writer would die of
  # SIGPIPE and, under pipefail, a match would count as none); grep's 1 is "no line".
  hits=$(strings -a "$f" | { grep -F -e "$build" -e "$src" || [ $? -eq 1 ]; }) || fail "strings -a $f"
  [ -z "$hits" ] || fail "$f names the build or source folder:"$'\n'"$(head -5 <<<"$hits")"
  rpath=$(readelf -d "$f" | { grep -E 'R(UN)?PATH' || [ $? -eq 1 ]; }) || fail "readelf -d $f"
  [ -z "$rpath" ] || fail "$f has an RPATH/RUNPATH: $rpath"
  deps=$(ldd "$f")
  if grep -q "not found" <<<"$deps"; then fail "$f: $(grep 'not found' <<<"$deps")"; fi
  if grep -qF -e "$build" -e "$src" <<<"$deps"; then fail "$f links from the build tree"; fi
done
echo "ok: ${#bins[@]} installed ELF files, no build path in strings, no RUNPATH, every library from the system"
