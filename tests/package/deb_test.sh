#!/usr/bin/env bash
# Builds the Debian package (cpack -G DEB, in a temporary folder) and checks it: the file
# name grasp-workbench_<version>_amd64.deb, the menu entry, its icon and the .gwsession MIME
# type among its files, the programs in /usr/bin, dependencies found by dpkg-shlibdeps
# (OpenCV and Qt packages) and a desktop entry that desktop-file-validate accepts.
# Usage: deb_test.sh BUILD_DIR VERSION
set -euo pipefail
build=$(cd "$1" && pwd) version=$2
command -v dpkg-deb >/dev/null && command -v dpkg-shlibdeps >/dev/null || {
  echo "dpkg-deb / dpkg-shlibdeps missing (dpkg-dev): skipped"; exit 77; }
tmp=$(mktemp -d /tmp/gw-deb-test.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
(cd "$tmp" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$tmp" >"$tmp/cpack.log" 2>&1) ||
  { cat "$tmp/cpack.log"; fail "cpack -G DEB"; }
deb=$tmp/grasp-workbench_${version}_amd64.deb
[ -f "$deb" ] || fail "no $deb: $(ls "$tmp")"
dpkg-deb -c "$deb" | awk '{print $6}' >"$tmp/files"
for f in ./usr/share/applications/grasp-workbench.desktop \
         ./usr/share/icons/hicolor/256x256/apps/grasp-workbench.png \
         ./usr/share/mime/packages/grasp-workbench.xml \
         ./usr/bin/grasp-workbench ./usr/bin/grasp-cli \
         ./usr/lib/grasp-workbench/plugins/libgw_imgcodecs_io.so \
         ./usr/share/grasp-workbench/samples/images/horse.png \
         ./usr/share/man/man1/grasp-cli.1.gz; do
  grep -qxF "$f" "$tmp/files" || fail "$f is not in the package"
done
echo "ok: $(basename "$deb") holds the desktop entry, the icon, the MIME type, the programs, plugins, samples, man pages"
depends=$(dpkg-deb -f "$deb" Depends)
for d in libopencv-core406 libopencv-imgcodecs406 libqt6widgets6; do
  grep -q "$d" <<<"$depends" || fail "Depends lacks $d (dpkg-shlibdeps): $depends"
done
echo "ok: Depends: $depends"
description=$(dpkg-deb -f "$deb" Description)
if grep -q ';' <<<"$description"; then fail "the Description holds a list separator: $description"; fi
mkdir "$tmp/x" && dpkg-deb -x "$deb" "$tmp/x"
if command -v desktop-file-validate >/dev/null; then
  desktop-file-validate "$tmp/x/usr/share/applications/grasp-workbench.desktop" || fail "desktop-file-validate"
fi
grep -q 'glob pattern="\*.gwsession"' "$tmp/x/usr/share/mime/packages/grasp-workbench.xml" || fail "MIME glob"
grep -q '^MimeType=application/x-grasp-workbench-session;' "$tmp/x/usr/share/applications/grasp-workbench.desktop" ||
  fail "the desktop entry does not open application/x-grasp-workbench-session"
echo "ok: desktop entry valid, .gwsession -> application/x-grasp-workbench-session -> grasp-workbench"
