#!/usr/bin/env bash
# Builds the project and starts the workbench on its built-in default scene.
# Extra arguments go to grasp-workbench (e.g. an image, a folder, a session).
set -euo pipefail
cd "$(dirname "$0")/../.."
bash cmake/scripts/build.sh grasp-workbench grasp-cli
BUILD_DIR="${GW_BUILD_DIR:-build}"
if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ] && [ -z "${QT_QPA_PLATFORM:-}" ]; then
  echo "No display found: starting under xvfb-run (set DISPLAY to see the window)."
  exec xvfb-run -a "$BUILD_DIR/app/workbench/grasp-workbench" "$@"
fi
exec "$BUILD_DIR/app/workbench/grasp-workbench" "$@"
