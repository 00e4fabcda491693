#!/usr/bin/env bash
# Builds everything and runs the whole test suite (GUI tests run offscreen).
set -euo pipefail
cd "$(dirname "$0")/../.."
bash cmake/scripts/build.sh
BUILD_DIR="${GW_BUILD_DIR:-build}"
export QT_QPA_PLATFORM=offscreen
cd "$BUILD_DIR"
ctest --output-on-failure -j "$(nproc)" --timeout 600
