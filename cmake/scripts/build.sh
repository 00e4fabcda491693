#!/usr/bin/env bash
# Configures and builds into build/ (incremental; ccache when available).
# Usage: cmake/scripts/build.sh [cmake --build target ...]
set -euo pipefail
cd "$(dirname "$0")/../.."
bash cmake/scripts/setup-deps.sh
export CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
export CCACHE_DIR="${CCACHE_DIR:-$HOME/.cache/ccache}"
export CCACHE_BASEDIR="$(pwd)"  # relative paths: cache hits across clones
BUILD_DIR="${GW_BUILD_DIR:-build}"
if [ ! -f "$BUILD_DIR/build.ninja" ]; then
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
fi
jobs=$(nproc)
if [ $# -gt 0 ]; then
  cmake --build "$BUILD_DIR" -j "$jobs" --target "$@"
else
  cmake --build "$BUILD_DIR" -j "$jobs"
fi
