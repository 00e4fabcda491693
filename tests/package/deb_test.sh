#!/usr/bin/env bash
# Builds the Debian package (cpack -G DEB, in a temporary folder) and checks it: the file
# name grasp-workbench_<version>_amd64.deb; among its files (dpkg-deb -c) the menu entry, its
# icons and the .gwsession MIME type, every program the build made in /usr/bin with its man
# page, the plugins, the samples with the ROS 2 message package and the Python scripts, the
# Python module under /usr/lib/python3/dist-packages (when built); dependencies found by
# dpkg-shlibdeps (OpenCV and Qt packages); a desktop entry that desktop-file-validate accepts,
# whose command starts the packaged workbench (extracted, offscreen).
# The tools come with cmake/scripts/setup-deps.sh: a missing one fails the test (no skip).
# Usage: deb_test.sh BUILD_DIR VERSION PROGRAMS python|no-python
set -euo pipefail
build=$(cd "$1" && pwd) version=$2 programs=${3:-grasp-cli,grasp-workbench} with_python=${4:-no-python}
for tool in dpkg-deb dpkg-shlibdeps desktop-file-validate; do
  command -v "$tool" >/dev/null || { echo "FAIL: $tool missing (dpkg-dev, desktop-file-utils: cmake/scripts/setup-deps.sh)" >&2; exit 1; }
done
tmp=$(mktemp -d /tmp/gw-deb-test.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
(cd "$tmp" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$tmp" >"$tmp/cpack.log" 2>&1) ||
  { cat "$tmp/cpack.log"; fail "cpack -G DEB"; }
deb=$tmp/grasp-workbench_${version}_amd64.deb
[ -f "$deb" ] || fail "no $deb: $(ls "$tmp")"
dpkg-deb -c "$deb" | awk '{print $6}' >"$tmp/files"
want=(./usr/share/applications/grasp-workbench.desktop
      ./usr/share/icons/hicolor/256x256/apps/grasp-workbench.png
      ./usr/share/icons/hicolor/256x256/mimetypes/application-x-grasp-workbench-session.png
      ./usr/share/mime/packages/grasp-workbench.xml
      ./usr/lib/grasp-workbench/plugins/libgw_imgcodecs_io.so ./usr/lib/grasp-workbench/plugins/libgw_videoio_io.so
      ./usr/share/grasp-workbench/samples/images/horse.png ./usr/share/grasp-workbench/samples/scenes/default.json
      ./usr/share/grasp-workbench/samples/ros2/grasp_workbench_msgs/package.xml
      ./usr/share/grasp-workbench/samples/ros2/grasp_workbench_msgs/CMakeLists.txt
      ./usr/share/grasp-workbench/samples/ros2/grasp_workbench_msgs/msg/GraspPoints.msg
      ./usr/share/grasp-workbench/samples/python/tour.py ./usr/share/grasp-workbench/samples/python/distributed_sweep.py
      ./usr/share/grasp-workbench/samples/python/distributed_eval.py
      ./usr/share/grasp-workbench/resources/guided_demo.json)
IFS=, read -r -a progs <<<"$programs"
for prog in "${progs[@]}"; do want+=("./usr/bin/$prog" "./usr/share/man/man1/$prog.1.gz"); done
if [ "$with_python" = python ]; then
  want+=(./usr/lib/python3/dist-packages/grasp_workbench/__init__.py
         ./usr/lib/python3/dist-packages/grasp_workbench/results.py
         ./usr/lib/python3/dist-packages/grasp_workbench/distributed.py)
  grep -qE '^\./usr/lib/python3/dist-packages/grasp_workbench/_native[^/]*\.so$' "$tmp/files" ||
    fail "the Python module's _native*.so is not in the package"
fi
for f in "${want[@]}"; do
  grep -qxF "$f" "$tmp/files" || fail "$f is not in the package"
done
py_note=""
[ "$with_python" = python ] && py_note=", the Python module"
echo "ok: $(basename "$deb") holds the desktop entry, the icons, the MIME type, ${#progs[@]} programs with man pages, plugins, samples (ROS 2 messages, Python scripts)$py_note"
depends=$(dpkg-deb -f "$deb" Depends)
for d in libopencv-core406 libopencv-imgcodecs406 libqt6widgets6; do
  grep -q "$d" <<<"$depends" || fail "Depends lacks $d (dpkg-shlibdeps): $depends"
done
echo "ok: Depends: $depends"
description=$(dpkg-deb -f "$deb" Description)
if grep -q ';' <<<"$description"; then fail "the Description holds a list separator: $description"; fi
mkdir "$tmp/x" && dpkg-deb -x "$deb" "$tmp/x"
desktop-file-validate "$tmp/x/usr/share/applications/grasp-workbench.desktop" || fail "desktop-file-validate"
grep -q 'glob pattern="\*.gwsession"' "$tmp/x/usr/share/mime/packages/grasp-workbench.xml" || fail "MIME glob"
grep -q '^MimeType=application/x-grasp-workbench-session;' "$tmp/x/usr/share/applications/grasp-workbench.desktop" ||
  fail "the desktop entry does not open application/x-grasp-workbench-session"
echo "ok: desktop entry valid, .gwsession -> application/x-grasp-workbench-session -> grasp-workbench"
# The menu entry's command, from the package's own files (extracted, not installed: the
# programs find their files relative to themselves), offscreen: it starts the workbench on the
# packaged default scene.
exec_line=$(sed -n 's/^Exec=//p' "$tmp/x/usr/share/applications/grasp-workbench.desktop")
read -r -a cmd <<<"${exec_line//%f/}"
(cd "$tmp" && env -u GW_PLUGIN_DIR -u GW_DATA_DIR -u GW_SOURCE_DIR PATH="$tmp/x/usr/bin:$PATH" QT_QPA_PLATFORM=offscreen \
  "${cmd[@]}" --no-settings --screenshot "$tmp/menu.png" --quit-after-ms 1500 >"$tmp/menu.log" 2>&1) ||
  { cat "$tmp/menu.log"; fail "the menu entry's command '$exec_line'"; }
[ "$(head -c 4 "$tmp/menu.png" | od -An -c | tr -d ' ')" = "211PNG" ] || fail "the menu entry's command wrote no screenshot"
echo "ok: the menu entry's command ($exec_line) started the packaged workbench ($(stat -c %s "$tmp/menu.png") bytes)"
