#!/usr/bin/env bash
# Builds the sanitizer build (cmake/scripts/build-sanitized.sh: ASan + UBSan,
# -O1 -g) and runs every non-GUI test under it. Any sanitizer report (memory
# error, leak, undefined behaviour) aborts that test, so the script fails.
set -euo pipefail
cd "$(dirname "$0")/../.."
bash cmake/scripts/build-sanitized.sh
BUILD_DIR="${GW_ASAN_BUILD_DIR:-build-asan}"
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:abort_on_error=0:strict_init_order=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
export QT_QPA_PLATFORM=offscreen
cd "$BUILD_DIR"
# The format check is the same in every build: run once, by run-tests.sh.
ctest --output-on-failure -j "$(nproc)" --timeout 1200 -E '^Style\.'
