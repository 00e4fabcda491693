#!/usr/bin/env bash
# Configures and builds the sanitizer build in build-asan/ (GW_ASAN_BUILD_DIR):
# AddressSanitizer + UndefinedBehaviorSanitizer, -O1 -g1 (line tables), no recovery, core +
# app/cli + the non-GUI tests (no GUI, no benchmarks, no Python module: an instrumented
# extension cannot be loaded into an uninstrumented interpreter). With clang (the default
# when installed) the same build also holds the libFuzzer targets, so CI
# compiles the core once for both (cmake/scripts/run-fuzz-smoke.sh).
# Usage: cmake/scripts/build-sanitized.sh [target ...]   (ccache when available)
set -euo pipefail
cd "$(dirname "$0")/../.."
bash cmake/scripts/setup-deps.sh
export CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
export CCACHE_DIR="${CCACHE_DIR:-$HOME/.cache/ccache}"
export CCACHE_BASEDIR="$(pwd)"
BUILD_DIR="${GW_ASAN_BUILD_DIR:-build-asan}"
# The sanitizer suite runs each test executable in this many shards (run-sanitizer-tests.sh).
SHARDS=4
if [ ! -f "$BUILD_DIR/build.ninja" ]; then
  extra=()
  if command -v clang++ >/dev/null; then
    extra=(-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DGW_BUILD_FUZZERS=ON)
  else
    echo "build-sanitized: clang++ not found: sanitizer build with g++, no fuzzers" >&2
  fi
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" \
    -DGW_SANITIZE=address,undefined -DGW_BUILD_GUI=OFF -DGW_BUILD_BENCHMARKS=OFF -DGW_BUILD_PYTHON=OFF \
    -DGW_TEST_SHARDS=$SHARDS "${extra[@]}"
fi
# A build folder configured with another shard count (or before shards) is switched over.
grep -q "^GW_TEST_SHARDS:STRING=$SHARDS\$" "$BUILD_DIR/CMakeCache.txt" || cmake -B "$BUILD_DIR" -DGW_TEST_SHARDS=$SHARDS >/dev/null
if [ $# -gt 0 ]; then
  cmake --build "$BUILD_DIR" -j "$(nproc)" --target "$@"
else
  cmake --build "$BUILD_DIR" -j "$(nproc)"
fi
